# tests for the groove-walk harness (sim/harness, `steepwalk groove`, scripts/report); requirement IDs SW-HARN-*
# (spec/requirements.yaml). The acceptance walks are in acceptance/ (Release only).
steepwalk_add_test(harness_unit
  SOURCES harness_unit_test.cpp
  LIBS steepwalk::harness Boost::unit_test_framework
  REQS SW-HARN-002 SW-HARN-003 SW-HARN-004 SW-HARN-005 SW-HARN-006 SW-HARN-007 SW-HARN-013 SW-HARN-016
  LABELS harness unit
  TIMEOUT 120)

steepwalk_add_test(harness_stand
  SOURCES harness_stand_test.cpp
  LIBS steepwalk::harness Boost::unit_test_framework
  REQS SW-HARN-001 SW-HARN-012 SW-HARN-016 SW-HARN-130 SW-TICK-010 SW-ABI-041 SW-GAIT-031
  LABELS harness closed-loop
  TIMEOUT 300)

set(steepwalk_exe "$<TARGET_FILE:steepwalk_cli>")
foreach(mode usage schema report)
  add_test(NAME harness_cli_${mode}
           COMMAND ${STEEPWALK_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_groove_cli.py ${mode}
                   --steepwalk ${steepwalk_exe} --work-dir ${CMAKE_CURRENT_BINARY_DIR}/cli --python ${STEEPWALK_PYTHON3})
endforeach()
steepwalk_test_properties(harness_cli_usage REQS SW-HARN-010 LABELS harness cli TIMEOUT 300)
steepwalk_test_properties(harness_cli_schema REQS SW-HARN-008 LABELS harness cli TIMEOUT 300)
# matplotlib renders four figures: a few seconds in Release, and it does not exercise our sanitised code.
steepwalk_test_properties(harness_cli_report REQS SW-HARN-009 LABELS harness cli release-only TIMEOUT 300)
add_test(NAME harness_run_groove_script
         COMMAND ${STEEPWALK_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_groove_cli.py script
                 --source-dir ${PROJECT_SOURCE_DIR} --work-dir ${CMAKE_CURRENT_BINARY_DIR}/cli)
steepwalk_test_properties(harness_run_groove_script REQS SW-HARN-011 LABELS harness cli TIMEOUT 60)
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  add_subdirectory(acceptance)
endif()
