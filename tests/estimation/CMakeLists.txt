# Tests for steepwalk::estimation (requirements SW-EST-0xx, in spec/requirements.yaml). The truth
# comes from the model alone: sensor frames are synthesised from known forces and base motion.
steepwalk_add_test(estimation_forces
  SOURCES estimation_forces_test.cpp
  ARGS --log_level=message
  LIBS steepwalk::estimation steepwalk_testing
  REQS SW-EST-001 SW-EST-002 SW-EST-003
  LABELS estimation property
  ENV "RC_PARAMS=seed=41017 max_success=1000")

steepwalk_add_test(estimation_contact
  SOURCES estimation_contact_test.cpp
  LIBS steepwalk::estimation steepwalk_testing
  REQS SW-BASE-001 SW-EST-004 SW-EST-005
  LABELS estimation property
  ENV "RC_PARAMS=seed=60025 max_success=300")

steepwalk_add_test(estimation_odometry
  SOURCES estimation_odometry_test.cpp
  ARGS --log_level=message --run_test=!slow_walk_of_2p5_m_at_1_kHz
  LIBS steepwalk::estimation steepwalk_testing
  REQS SW-EST-006 SW-EST-007 SW-EST-008 SW-EST-009 SW-EST-010 SW-EST-012 SW-EST-016
  LABELS estimation)
# The groove's 2.5 m at 1 cm/s and 1 kHz (250 000 ticks) as its own ctest, so that each stays short in the
# sanitizer build (about a minute of CPU there).
add_test(NAME estimation_odometry_groove_length
         COMMAND estimation_odometry --log_level=message --run_test=slow_walk_of_2p5_m_at_1_kHz
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
steepwalk_test_properties(estimation_odometry_groove_length
  REQS SW-EST-007 SW-EST-008 SW-EST-012 SW-EST-016
  LABELS estimation)

steepwalk_add_test(estimation_standing
  SOURCES estimation_standing_test.cpp
  ARGS --log_level=message
  LIBS steepwalk::estimation steepwalk_testing
  REQS SW-EST-006 SW-EST-009 SW-EST-010 SW-EST-011 SW-EST-012
  LABELS estimation property
  ENV "RC_PARAMS=seed=31415 max_success=500")

steepwalk_add_test(estimation_robustness
  SOURCES estimation_robustness_test.cpp
  LIBS steepwalk::estimation steepwalk_testing
  REQS SW-EST-013 SW-EST-014 SW-EST-015
  LABELS estimation property
  ENV "RC_PARAMS=seed=271828 max_success=500")

# Closed loop in the simulator: the estimator against the simulator's ground truth (links steepwalk::sim).
steepwalk_add_test(estimation_sim_stand
  SOURCES estimation_sim_stand_test.cpp
  ARGS --log_level=message
  LIBS steepwalk::estimation steepwalk::sim steepwalk_testing
  REQS SW-EST-001 SW-EST-004 SW-EST-007 SW-EST-008
  LABELS estimation sim)
