# tests for steepwalk::model
