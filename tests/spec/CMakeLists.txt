# Traceability: every requirement in spec/requirements.yaml names tests that exist and carry its ID as a label,
# and every SW-* label on a test names a requirement. Only meaningful where every test is configured (the full,
# Release-style build with verification/): the sanitizer build leaves verification/ out by design.
if(STEEPWALK_BUILD_VERIFICATION)
  add_test(NAME spec_traceability
           COMMAND ${STEEPWALK_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_traceability.py
                   --spec ${PROJECT_SOURCE_DIR}/spec/requirements.yaml --build-dir ${PROJECT_BINARY_DIR}
                   --ctest ${CMAKE_CTEST_COMMAND})
  steepwalk_test_properties(spec_traceability REQS SW-SPEC-001 LABELS spec)
endif()
# The verdict over a run's results (scripts/test runs it after both builds' ctest): the checker's own self-test on
# invented JUnit files (passed, failed in one build, did not run, skipped, no evidence).
add_test(NAME spec_traceability_results_selftest
         COMMAND ${STEEPWALK_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_traceability.py --self-test)
steepwalk_test_properties(spec_traceability_results_selftest REQS SW-SPEC-002 LABELS spec)

# The module graph of docs/architecture.md, on the link lines CMake configured and on every #include line of the
# modules' files: dependencies point one way; the core never links or includes CGAL, FCL, MuJoCo or the simulator;
# only the ABI, the simulator and the harness include the C ABI's header; the model has no mutable member.
add_test(NAME build_module_graph
         COMMAND ${STEEPWALK_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_module_graph.py ${PROJECT_BINARY_DIR}/module_graph.txt
                 --source-dir ${PROJECT_SOURCE_DIR})
steepwalk_test_properties(build_module_graph REQS SW-BUILD-003 SW-BUILD-004 SW-ABI-030 SW-MODEL-020 LABELS spec)
# The include checker finds each kind of violation it claims to (an invented tree with four).
add_test(NAME build_module_graph_selftest
         COMMAND ${STEEPWALK_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_module_graph.py --self-test)
steepwalk_test_properties(build_module_graph_selftest REQS SW-BUILD-004 LABELS spec)

# The certification report generator on an invented run, rendered in headless chromium (SW-CERT-001); once, in the
# full build (the sanitizer build has nothing to add to a Python script and a browser).
if(STEEPWALK_BUILD_VERIFICATION)
  add_test(NAME certification_report_renders
           COMMAND ${STEEPWALK_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_certification_report.py
                   --generator ${PROJECT_SOURCE_DIR}/scripts/report/make_certification.py)
  steepwalk_test_properties(certification_report_renders REQS SW-CERT-001 LABELS spec TIMEOUT 300)
endif()
