# tests for steepwalk::sim (helper "sim"); each ctest lists the requirement IDs (spec/requirements.yaml) it is evidence
# for.
steepwalk_add_test(sim_dynamics_unit
  SOURCES sim_dynamics_unit.cpp
  LIBS steepwalk::sim steepwalk_testing
  REQS SW-SIM-001 SW-SIM-004 SW-SIM-005 SW-SIM-006
  LABELS sim unit
  TIMEOUT 120)

steepwalk_add_test(sim_dynamics_properties
  SOURCES sim_dynamics_properties.cpp
  LIBS steepwalk::sim steepwalk_testing
  REQS SW-SIM-001 SW-SIM-002 SW-SIM-003
  LABELS sim property
  ENV "RC_PARAMS=seed=20261214 max_success=200"
  TIMEOUT 300)


steepwalk_add_test(sim_integrator
  SOURCES sim_integrator_test.cpp
  LIBS steepwalk::sim steepwalk_testing
  REQS SW-SIM-003 SW-SIM-010 SW-SIM-011
  LABELS sim physics
  TIMEOUT 300)

# Against MuJoCo 2.2 (Debian libmujoco-dev). Release-only: the sanitizer presets exclude the label, and a build
# without MuJoCo skips the test with a message. The library is found directly: Debian's imported target
# mujoco::mujoco lists a non-existent include directory (/usr/include/libqhull_r/), which CMake rejects.
find_library(STEEPWALK_MUJOCO_LIBRARY NAMES mujoco)
find_path(STEEPWALK_MUJOCO_INCLUDE_DIR NAMES mujoco/mujoco.h)
if(STEEPWALK_MUJOCO_LIBRARY AND STEEPWALK_MUJOCO_INCLUDE_DIR)
  steepwalk_add_test(sim_mujoco_crosscheck
    SOURCES sim_mujoco_test.cpp
    LIBS steepwalk::sim steepwalk_testing ${STEEPWALK_MUJOCO_LIBRARY}
    REQS SW-SIM-020 SW-SIM-021
    LABELS sim physics release-only
    ENV "RC_PARAMS=seed=20261214 max_success=300"
    TIMEOUT 300)
  if(TARGET sim_mujoco_crosscheck)  # not in a build without the Release-only tests
    target_include_directories(sim_mujoco_crosscheck SYSTEM PRIVATE ${STEEPWALK_MUJOCO_INCLUDE_DIR})
  endif()
else()
  message(STATUS "steepwalk: MuJoCo not found; sim_mujoco_crosscheck (the independent-engine cross-check) is not built")
endif()

steepwalk_add_test(sim_contact
  SOURCES sim_contact_test.cpp
  LIBS steepwalk::sim steepwalk_testing
  REQS SW-SIM-030 SW-SIM-031 SW-SIM-032 SW-SIM-033 SW-SIM-005 SW-SIM-006 SW-SIM-012
  LABELS sim physics
  TIMEOUT 300)

steepwalk_add_test(sim_stand
  SOURCES sim_stand_test.cpp
  LIBS steepwalk::sim Boost::unit_test_framework
  REQS SW-SIM-040 SW-SIM-041 SW-SIM-042 SW-SIM-012
  LABELS sim physics
  TIMEOUT 300)

steepwalk_add_test(sim_simulator
  SOURCES sim_simulator_test.cpp
  LIBS steepwalk::sim steepwalk_testing
  REQS SW-SIM-005 SW-SIM-006 SW-SIM-043 SW-SIM-044 SW-SIM-045 SW-SIM-046
  LABELS sim unit
  TIMEOUT 120)
