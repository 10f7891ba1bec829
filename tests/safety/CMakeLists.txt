# Tests for steepwalk::safety (helper "safety"); each ctest lists the requirement IDs of spec/requirements.yaml it
# is evidence for. All of them run in the sanitizer build too.
steepwalk_add_test(safety_monitor
  SOURCES safety_monitor_test.cpp
  LIBS steepwalk::safety steepwalk_testing
  REQS SW-SAFE-001 SW-SAFE-002 SW-SAFE-003 SW-SAFE-004 SW-SAFE-005 SW-SAFE-006 SW-SAFE-007 SW-SAFE-008
       SW-SAFE-009 SW-SAFE-010 SW-SAFE-011 SW-SAFE-012 SW-SAFE-013 SW-SAFE-014 SW-SAFE-015 SW-SAFE-018
  LABELS safety unit
  TIMEOUT 120)

steepwalk_add_test(safety_config
  SOURCES safety_config_test.cpp
  LIBS steepwalk::safety steepwalk_testing
  REQS SW-BASE-001 SW-SAFE-017
  LABELS safety unit
  TIMEOUT 60)

steepwalk_add_test(safety_allocation
  SOURCES safety_allocation_test.cpp
  LIBS steepwalk::safety steepwalk_testing
  REQS SW-SAFE-016
  LABELS safety unit realtime
  TIMEOUT 60)

steepwalk_add_test(safety_properties
  SOURCES safety_properties_test.cpp
  LIBS steepwalk::safety steepwalk_testing
  REQS SW-SAFE-001 SW-SAFE-004 SW-SAFE-005 SW-SAFE-007 SW-SAFE-012 SW-SAFE-013 SW-SAFE-014 SW-SAFE-019
  LABELS safety property
  ENV "RC_PARAMS=seed=31415 max_success=300"
  TIMEOUT 300)
