# The acceptance walks (SW-HARN-014; label `acceptance`, Release only: tests/harness/CMakeLists.txt), each judged
# from the simulator's ground truth through the C ABI (harness::run_walk). One scenario per ctest, chosen by the
# environment, so that `ctest -j2` runs the walks in parallel.
#
# Registered: the scenarios that pass today (slope50 passes by failing the way it must: the wrench residual is
# detected; groove60-limits-on and groove50-lever report without asserting a verdict). uphill15 passes since the
# walk keeps every stance leg a reach margin and measures stepLoff from below the hip (docs/gait.md, "Height on a
# slope"); groove60-limits-off since the controller's model knows the run's torque limits (sw_create
# model.torque_limit_model, docs/configuration.md); normal-error-18 (believes 32°) since the controller's
# walk_tangent_weight (default 0.005) keeps the commanded forces off the circumscribed pyramid's corners. NOT
# registered, failing with the defaults (numbers of the last runs, docs/groove.md):
#  - normal-error+18 ("steeper": the controller believes 68° walls): impossible under HyQ's limits. Static analysis
#    (control_normal_error): the best CoM anywhere in a 3-foot support triangle needs 1.045 of τ_max (157 N m) for
#    forces in the believed cones; the walk stalls at 0.056 m, 91.5 % SW_OK (wrench residual). +5 (2.54 m but
#    86 % SW_OK) and +10 (0.057 m, 91 %) fail the same way although feasible at the best CoM (0.51, 0.70 of τ_max;
#    0.73, 1.03 at the stand pose's geometric CoM target): the gait's 3-foot check before unloading ignores the
#    torque limits, so it keeps targets whose forces exceed the rows;
#  - normal-error−20 and beyond: falls (slip 24 cm at −20): past the tolerance atan 1 − atan 0.5 = 18.4°.
steepwalk_add_test(harness_acceptance_build_only
  SOURCES harness_acceptance_test.cpp
  LIBS steepwalk::harness Boost::unit_test_framework
  REQS SW-HARN-001
  LABELS acceptance
  TIMEOUT 60)
target_include_directories(harness_acceptance_build_only PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)  # draw.hpp
set(scenarios flat2 groove60-limits-on baseline-high-gain-pd baseline-flat-normals baseline-gravity-comp)
foreach(s IN LISTS scenarios)
  add_test(NAME harness_accept_${s} COMMAND harness_acceptance_build_only WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  steepwalk_test_properties(harness_accept_${s} REQS SW-HARN-001 SW-HARN-014 LABELS acceptance
                            ENV "STEEPWALK_ACCEPT=${s}" TIMEOUT 900)
endforeach()
add_test(NAME harness_accept_groove50-lever COMMAND harness_acceptance_build_only
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
steepwalk_test_properties(harness_accept_groove50-lever REQS SW-HARN-001 SW-HARN-014 SW-HARN-130 LABELS acceptance
                          ENV "STEEPWALK_ACCEPT=groove50-lever" TIMEOUT 900)
add_test(NAME harness_accept_groove60-limits-off COMMAND harness_acceptance_build_only
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
steepwalk_test_properties(harness_accept_groove60-limits-off REQS SW-HARN-001 SW-HARN-130 SW-HARN-131
                          LABELS acceptance ENV "STEEPWALK_ACCEPT=groove60-limits-off" TIMEOUT 900)
add_test(NAME harness_accept_uphill15 COMMAND harness_acceptance_build_only
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
steepwalk_test_properties(harness_accept_uphill15 REQS SW-HARN-001 SW-HARN-132 SW-GAIT-120 SW-GAIT-121
                          LABELS acceptance ENV "STEEPWALK_ACCEPT=uphill15" TIMEOUT 900)
add_test(NAME harness_accept_groove50-substeps COMMAND harness_acceptance_build_only
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
steepwalk_test_properties(harness_accept_groove50-substeps REQS SW-HARN-001 SW-SIM-012 LABELS acceptance
                          ENV "STEEPWALK_ACCEPT=groove50-substeps" TIMEOUT 900)
add_test(NAME harness_accept_slope50 COMMAND harness_acceptance_build_only WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
steepwalk_test_properties(harness_accept_slope50 REQS SW-HARN-001 SW-HARN-101 LABELS acceptance
                          ENV "STEEPWALK_ACCEPT=slope50" TIMEOUT 900)
# Slope-estimate error (SW-HARN-120): normals turned 18° towards the vertical (the controller believes 32° walls),
# the default controller (walk_tangent_weight 0.005 keeps the forces off the circumscribed pyramid's corners,
# SW-CTRL-121).
add_test(NAME harness_accept_normal-error-18 COMMAND harness_acceptance_build_only
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
steepwalk_test_properties(harness_accept_normal-error-18 REQS SW-HARN-001 SW-HARN-120 SW-CTRL-121
                          LABELS acceptance ENV "STEEPWALK_ACCEPT=normal-error-18" TIMEOUT 900)
# The paper's configuration (preset: paper): a registered known failure, asserted with its cause (SW-TICK-010).
add_test(NAME harness_accept_groove50-paper COMMAND harness_acceptance_build_only
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
steepwalk_test_properties(harness_accept_groove50-paper REQS SW-HARN-001 SW-TICK-010 LABELS acceptance
                          ENV "STEEPWALK_ACCEPT=groove50-paper" TIMEOUT 900)
foreach(seed 1 2 3 4 5 6 7 8 9 10)
  add_test(NAME harness_accept_groove50_seed${seed} COMMAND harness_acceptance_build_only
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  steepwalk_test_properties(harness_accept_groove50_seed${seed} REQS SW-HARN-001 SW-HARN-014 SW-HARN-100 SW-TICK-010
                            LABELS acceptance
                            ENV "STEEPWALK_ACCEPT=groove50;STEEPWALK_ACCEPT_SEED=${seed}" TIMEOUT 900)
endforeach()
