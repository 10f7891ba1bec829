# tests for steepwalk::control (helper "control"); each ctest lists the requirement IDs of spec/requirements.yaml
# it is evidence for.
find_package(yaml-cpp REQUIRED)

steepwalk_add_test(control_grf_properties
  SOURCES control_grf_properties_test.cpp
  LIBS steepwalk::control steepwalk_testing
  REQS SW-CTRL-004 SW-CTRL-005 SW-CTRL-006 SW-CTRL-007 SW-CTRL-008 SW-CTRL-010 SW-CTRL-018 SW-CTRL-120 SW-CTRL-034
  LABELS control property
  ENV "RC_PARAMS=seed=20261214 max_success=1000"
  TIMEOUT 300)

steepwalk_add_test(control_wbc
  SOURCES control_wbc_test.cpp
  LIBS steepwalk::control steepwalk_testing
  REQS SW-CTRL-003 SW-CTRL-004 SW-CTRL-011 SW-CTRL-012 SW-CTRL-013 SW-CTRL-014 SW-CTRL-015 SW-CTRL-016
       SW-CTRL-017 SW-CTRL-018 SW-CTRL-019 SW-CTRL-021 SW-CTRL-033 SW-GAIT-104 SW-MODEL-030
  LABELS control unit realtime
  TIMEOUT 120)

steepwalk_add_test(control_config
  SOURCES control_config_test.cpp
  LIBS steepwalk::control steepwalk_testing
  REQS SW-BASE-001 SW-CTRL-001 SW-CTRL-002 SW-CTRL-120 SW-CTRL-121
  LABELS control unit
  TIMEOUT 60)

steepwalk_add_test(control_groove
  SOURCES control_groove_test.cpp
  LIBS steepwalk::control steepwalk_testing
  REQS SW-CTRL-005 SW-CTRL-009 SW-CTRL-010 SW-CTRL-020 SW-CTRL-120
  LABELS control unit
  TIMEOUT 120)

steepwalk_add_test(control_baselines
  SOURCES control_baselines_test.cpp
  LIBS steepwalk::control steepwalk_testing
  REQS SW-CTRL-030 SW-CTRL-031 SW-CTRL-032
  LABELS control unit realtime
  TIMEOUT 120)

steepwalk_add_test(control_swing
  SOURCES control_swing_test.cpp
  LIBS steepwalk::control steepwalk::sim steepwalk_testing
  REQS SW-GAIT-100 SW-GAIT-101 SW-GAIT-102 SW-GAIT-103
  LABELS control unit
  TIMEOUT 60)

# Slope-estimate error (SW-CTRL-120 … 122): the diamond pyramid against a believed normal 18° off, and the
# static analysis of the 3-foot stances at a believed 68° (spec/requirements.yaml).
steepwalk_add_test(control_normal_error
  SOURCES control_normal_error_test.cpp
  LIBS steepwalk::control steepwalk::gait steepwalk_testing
  REQS SW-CTRL-120 SW-CTRL-121 SW-CTRL-122
  LABELS control unit
  TIMEOUT 120)
