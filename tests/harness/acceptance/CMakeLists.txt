# The acceptance walks (SW-HARN-014; label `acceptance`, Release only: tests/harness/CMakeLists.txt), each judged
# from the simulator's ground truth through the C ABI (harness::run_walk). One Boost test case per ctest
# (`--run_test=<case>`), so that `ctest -j2` runs the walks in parallel; every case asserts its verdict (a pass or a
# registered known failure with its cause). `--log_level=message` with FAIL_REGULAR_EXPRESSION makes a case that
# checked no assertion a failed ctest.
#
# uphill15 passes since the walk keeps every stance leg a reach margin and measures stepLoff from below the hip
# (docs/gait.md, "Height on a slope"); groove60-limits-off since the controller's model knows the run's torque
# limits (sw_create model.torque_limit_model, docs/configuration.md); normal-error-18 (believes 32°) since the
# controller's walk_tangent_weight (default 0.005) keeps the commanded forces off the circumscribed pyramid's corners.
# Registered known failures (asserted with their numbers and causes): groove60-limits-on (stalls at 0.056 m, both
# torque handlings), groove50-lever (≈ 93 % SW_OK), groove50-paper (RH_HAA saturates). NOT registered (numbers of the
# last runs, docs/groove.md):
#  - normal-error+18 ("steeper": the controller believes 68° walls): impossible under HyQ's limits (1.045 of τ_max
#    at the best CoM, control_normal_error); the walk stalls at 0.056 m;
#  - normal-error−20 and beyond: falls (slip 24 cm at −20): past the tolerance atan 1 − atan 0.5 = 18.4°.
add_executable(harness_acceptance harness_acceptance_test.cpp)
target_link_libraries(harness_acceptance PRIVATE steepwalk::harness Boost::unit_test_framework)
target_include_directories(harness_acceptance PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)  # draw.hpp
steepwalk_warnings(harness_acceptance)

# steepwalk_accept(<scenario> <test case> REQS ... [ENV ...]): ctest harness_accept_<scenario>.
function(steepwalk_accept scenario test_case)
  cmake_parse_arguments(ARG "" "" "REQS;ENV" ${ARGN})
  add_test(NAME harness_accept_${scenario}
           COMMAND harness_acceptance --run_test=${test_case} --log_level=message
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  steepwalk_test_properties(harness_accept_${scenario} REQS SW-HARN-001 ${ARG_REQS} LABELS acceptance
                            ENV "${ARG_ENV}" TIMEOUT 900)
  # Each walk leaves plans.csv and grf.bin in acceptance-out/<run>/ for verification_acceptance_exact.
  set_tests_properties(harness_accept_${scenario} PROPERTIES FAIL_REGULAR_EXPRESSION "did not check any assertions"
                       FIXTURES_SETUP acceptance_logs)
endfunction()

steepwalk_accept(flat2 flat_2_m REQS SW-HARN-014)
steepwalk_accept(baseline-high-gain-pd baseline_high_gain_pd REQS SW-HARN-014)
steepwalk_accept(baseline-flat-normals baseline_flat_normals REQS SW-HARN-014)
steepwalk_accept(baseline-gravity-comp baseline_gravity_comp REQS SW-HARN-014)
steepwalk_accept(groove60-limits-on groove_60_limits_on_known_failure REQS SW-HARN-015)
steepwalk_accept(groove50-lever groove_50_lever_known_failure REQS SW-HARN-015)
steepwalk_accept(groove60-limits-off groove_60_limits_off REQS SW-HARN-130 SW-HARN-131)
steepwalk_accept(uphill15 uphill_15_deg_2_m REQS SW-HARN-132 SW-GAIT-120 SW-GAIT-121)
steepwalk_accept(groove50-substeps groove_50_at_1_and_2_substeps REQS SW-SIM-012)
steepwalk_accept(slope50 single_slope_50_is_detected REQS SW-HARN-101)
# Slope-estimate error (SW-HARN-120): normals turned 18° towards the vertical (the controller believes 32° walls),
# the default controller (walk_tangent_weight 0.005 keeps the forces off the circumscribed pyramid's corners,
# SW-CTRL-121).
steepwalk_accept(normal-error-18 normal_error_minus_18_degrees REQS SW-HARN-120 SW-CTRL-121)
# The paper's configuration (preset: paper): a registered known failure, asserted with its cause (SW-TICK-010).
steepwalk_accept(groove50-paper paper_preset_saturates_the_hind_haa REQS SW-TICK-010)
foreach(seed 1 2 3 4 5 6 7 8 9 10)
  steepwalk_accept(groove50_seed${seed} groove_50_seeded_truth_perturbations
                   REQS SW-HARN-014 SW-HARN-100 SW-TICK-010 ENV "STEEPWALK_ACCEPT_SEED=${seed}")
endforeach()
