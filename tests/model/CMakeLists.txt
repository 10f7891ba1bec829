# Tests for steepwalk::model (requirements SW-MODEL-0xx, in spec/requirements.yaml). The reference values
# come from shared/hyq/hyq_model.yaml, read at run time with yaml-cpp ($STEEPWALK_SHARED_DIR, set by ctest).
find_package(yaml-cpp REQUIRED)

steepwalk_add_test(model_reference
  SOURCES model_reference_test.cpp
  LIBS steepwalk::model steepwalk_testing yaml-cpp
  REQS SW-MODEL-001 SW-MODEL-004 SW-MODEL-005 SW-MODEL-006 SW-MODEL-015
  LABELS model)

steepwalk_add_test(model_kinematics
  SOURCES model_kinematics_test.cpp
  LIBS steepwalk::model steepwalk_testing yaml-cpp
  REQS SW-MODEL-001 SW-MODEL-002 SW-MODEL-003 SW-MODEL-004 SW-MODEL-012 SW-MODEL-020 SW-MODEL-030 SW-TICK-003
  LABELS model property
  ENV "RC_PARAMS=seed=20170101 max_success=2000")

steepwalk_add_test(model_dynamics
  SOURCES model_dynamics_test.cpp
  LIBS steepwalk::model steepwalk_testing yaml-cpp
  REQS SW-MODEL-007 SW-MODEL-008 SW-MODEL-009
  LABELS model property
  ENV "RC_PARAMS=seed=9573 max_success=1000")

steepwalk_add_test(model_torque_limits
  SOURCES model_torque_limits_test.cpp
  LIBS steepwalk::model steepwalk_testing yaml-cpp
  REQS SW-MODEL-010 SW-MODEL-011
  LABELS model)

steepwalk_add_test(model_parameters
  SOURCES model_parameters_test.cpp
  LIBS steepwalk::model steepwalk_testing
  REQS SW-BASE-001 SW-MODEL-013
  LABELS model)

steepwalk_add_test(model_allocation
  SOURCES model_allocation_test.cpp
  LIBS steepwalk::model steepwalk_testing
  REQS SW-MODEL-014
  LABELS model)
