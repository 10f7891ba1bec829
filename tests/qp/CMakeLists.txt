# tests for steepwalk::qp
