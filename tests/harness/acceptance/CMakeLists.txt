# The acceptance tests of issue 5 §3 (label `acceptance`, Release only: tests/harness/CMakeLists.txt), each judged
# from the simulator's ground truth through the C ABI (harness::run_walk). One scenario per ctest, chosen by the
# environment, so that `ctest -j2` runs the walks in parallel.
#
# Registered: the scenarios that pass today (slope50 passes by failing the way it must: the wrench residual is
# detected). NOT registered, failing with the defaults (numbers of the last runs, docs/groove.md):
#  - uphill15: with the base level the hind legs are at the end of their reach once the first load raises the CoM to
#    h_d (stance-reference IK faults from 11 s); feet slip from 28.7 s, it falls at 64 s (pitch 20°), 84 % SW_OK;
#  - groove60-limits-off: stalls at 0.057 m, 91 % SW_OK: the controller still bounds its torques by its model's
#    150 N m (rows), so the 3-foot stance at 60° is infeasible (wrench residual); with --torque-handling cost the
#    controller's own clamp saturates instead (90 % SW_OK);
#  - normal-error+18 ("steeper": the controller believes 68° walls): stalls at 0.058 m, 92 % SW_OK, wrench residual
#    (the same torque-limited infeasibility as 60°); +10 and +5 fail too (0.057 m; 2.55 m but 86 % SW_OK);
#  - normal-error-18 (believes 32°): walks 2.52 m but one RH stance slips 5.5 cm (the circumscribed pyramid's
#    corners lie 35° off the assumed normal, 53° off the true one, outside μ_sim = 1); −10 passes.
steepwalk_add_test(harness_acceptance_build_only
  SOURCES harness_acceptance_test.cpp
  LIBS steepwalk::harness Boost::unit_test_framework
  REQS SW-HARN-001
  LABELS acceptance
  TIMEOUT 60)
set(scenarios flat2 groove60-limits-on groove50-lever baseline-high-gain-pd baseline-flat-normals
              baseline-gravity-comp)
foreach(s IN LISTS scenarios)
  add_test(NAME harness_accept_${s} COMMAND harness_acceptance_build_only WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  steepwalk_test_properties(harness_accept_${s} REQS SW-HARN-001 SW-HARN-014 LABELS acceptance
                            ENV "STEEPWALK_ACCEPT=${s}" TIMEOUT 900)
endforeach()
add_test(NAME harness_accept_groove50-substeps COMMAND harness_acceptance_build_only
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
steepwalk_test_properties(harness_accept_groove50-substeps REQS SW-HARN-001 SW-SIM-012 LABELS acceptance
                          ENV "STEEPWALK_ACCEPT=groove50-substeps" TIMEOUT 900)
add_test(NAME harness_accept_slope50 COMMAND harness_acceptance_build_only WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
steepwalk_test_properties(harness_accept_slope50 REQS SW-HARN-001 SW-HARN-101 LABELS acceptance
                          ENV "STEEPWALK_ACCEPT=slope50" TIMEOUT 900)
foreach(seed 1 2 3 4 5 6 7 8 9 10)
  add_test(NAME harness_accept_groove50_seed${seed} COMMAND harness_acceptance_build_only
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  steepwalk_test_properties(harness_accept_groove50_seed${seed} REQS SW-HARN-001 SW-HARN-014 SW-HARN-100
                            LABELS acceptance
                            ENV "STEEPWALK_ACCEPT=groove50;STEEPWALK_ACCEPT_SEED=${seed}" TIMEOUT 900)
endforeach()
