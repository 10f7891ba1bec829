# tests for steepwalk::gait (helper "gait"); each ctest lists the requirement IDs of spec/requirements.yaml it is
# evidence for.
steepwalk_add_test(gait_unit
  SOURCES gait_unit_test.cpp
  LIBS steepwalk::gait steepwalk_testing
  REQS SW-GAIT-001 SW-GAIT-002 SW-GAIT-003 SW-GAIT-005 SW-GAIT-006 SW-GAIT-007 SW-GAIT-008 SW-GAIT-009 SW-GAIT-010 SW-GAIT-019
       SW-GAIT-011 SW-GAIT-012 SW-GAIT-013 SW-GAIT-014 SW-GAIT-015 SW-GAIT-016 SW-GAIT-022 SW-GAIT-030 SW-GAIT-101 SW-GAIT-120 SW-GAIT-121
  LABELS gait unit realtime
  TIMEOUT 180)

steepwalk_add_test(gait_support_region
  SOURCES gait_support_region_test.cpp
  LIBS steepwalk::gait steepwalk_testing
  REQS SW-GAIT-004 SW-GAIT-030
  LABELS gait property
  ENV "RC_PARAMS=seed=20261214 max_success=300"
  TIMEOUT 180)

# Closed loop in the simulator (about 200 s of simulated time): Release only.
steepwalk_add_test(gait_closed_loop
  SOURCES gait_closed_loop_test.cpp
  LIBS steepwalk::gait steepwalk::sim Boost::unit_test_framework
  REQS SW-GAIT-017 SW-GAIT-018
  LABELS gait sim release-only
  TIMEOUT 300)
