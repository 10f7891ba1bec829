# tests for steepwalk::base (the contract idiom, SW-BASE-001)
steepwalk_add_test(base_contract
  SOURCES base_contract_test.cpp
  LIBS steepwalk::base Boost::unit_test_framework
  REQS SW-BASE-001
  LABELS base unit
  TIMEOUT 60)
