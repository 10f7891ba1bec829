# tests for steepwalk::tick (the tick core, SW-TICK-*)
steepwalk_add_test(tick_config
  SOURCES tick_config_test.cpp
  LIBS steepwalk::tick steepwalk_testing
  REQS SW-TICK-002 SW-TICK-010 SW-BASE-001 SW-BASE-002 SW-CTRL-001 SW-CTRL-002
  LABELS tick unit
  TIMEOUT 60)

# The 2.5 m walk through the C++ tick API: ~550 s of simulated time, Release only (as every acceptance walk).
steepwalk_add_test(tick_walk
  SOURCES tick_walk_test.cpp
  LIBS steepwalk::tick steepwalk::harness steepwalk_testing
  REQS SW-TICK-001 SW-TICK-003 SW-TICK-010
  LABELS tick acceptance
  TIMEOUT 600)
