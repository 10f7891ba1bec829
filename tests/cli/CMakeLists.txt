# Conformance suite and command-line contract of the `steepwalk` program (src/cli). The checkers are stdlib-only
# Python run by ${STEEPWALK_PYTHON3}; they run the built program themselves.
set(qp_shared "${STEEPWALK_SHARED_DIR}/qp")
set(steepwalk_exe "$<TARGET_FILE:steepwalk_cli>")

# Every problem of ../shared/qp solved within the tolerances (status solved, kkt <= 1e-9, obj_err <= 1e-7,
# x_err <= 1e-6), cold and warm. maros-meszaros/README.md: x* is not proven unique for DUALC8, QAFIRO, QADLITTL,
# so only their objective is compared.
foreach(mode cold warm)
  set(warm_flag "")
  if(mode STREQUAL "warm")
    set(warm_flag "--warm")
  endif()
  add_test(NAME qp_conformance_grf_${mode}
           COMMAND ${STEEPWALK_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_qp_solve.py --steepwalk ${steepwalk_exe}
                   ${warm_flag} --expect-problems 2500 --expect-files 1 ${qp_shared}/grf-groove-dev.qp)
  steepwalk_test_properties(qp_conformance_grf_${mode} REQS SW-QP-053 SW-QP-054 SW-QP-058 SW-QP-123 LABELS conformance
                            TIMEOUT 300)
  add_test(NAME qp_conformance_maros_meszaros_${mode}
           COMMAND ${STEEPWALK_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_qp_solve.py --steepwalk ${steepwalk_exe}
                   ${warm_flag} --expect-problems 28 --expect-files 28 --x-not-unique DUALC8,QAFIRO,QADLITTL
                   ${qp_shared}/maros-meszaros)
  steepwalk_test_properties(qp_conformance_maros_meszaros_${mode} REQS SW-QP-053 SW-QP-054 SW-QP-059
                            LABELS conformance TIMEOUT 300)
endforeach()
# The fixed-size GRF solvers (Solver<12, 20>, Solver<9, 15>) on the GRF set, warm.
add_test(NAME qp_conformance_grf_fixed_warm
         COMMAND ${STEEPWALK_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_qp_solve.py --steepwalk ${steepwalk_exe}
                 --warm --solver fixed --expect-problems 2500 --expect-files 1 ${qp_shared}/grf-groove-dev.qp)
steepwalk_test_properties(qp_conformance_grf_fixed_warm REQS SW-QP-054 SW-QP-058 LABELS conformance TIMEOUT 300)

add_test(NAME cli_usage
         COMMAND ${STEEPWALK_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_usage.py --steepwalk ${steepwalk_exe}
                 --work-dir ${CMAKE_CURRENT_BINARY_DIR}/cli_usage --good-file ${qp_shared}/maros-meszaros/HS21.qp)
steepwalk_test_properties(cli_usage REQS SW-QP-055 LABELS cli TIMEOUT 120)

# An unbounded answer prints its ray ("direction"), checked independently as a certificate.
add_test(NAME cli_qp_ray
         COMMAND ${STEEPWALK_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_qp_ray.py --steepwalk ${steepwalk_exe}
                 --work-dir ${CMAKE_CURRENT_BINARY_DIR}/cli_qp_ray)
steepwalk_test_properties(cli_qp_ray REQS SW-QP-124 LABELS cli TIMEOUT 60)

add_test(NAME cli_bench
         COMMAND ${STEEPWALK_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_bench.py --steepwalk ${steepwalk_exe}
                 --file ${qp_shared}/grf-groove-dev.qp)
steepwalk_test_properties(cli_bench REQS SW-QP-056 LABELS cli TIMEOUT 300)

# Callgrind counts only the sweep loop. Needs valgrind; pointless under the sanitizers.
find_program(STEEPWALK_VALGRIND valgrind)
if(STEEPWALK_VALGRIND AND NOT STEEPWALK_SANITIZE)
  add_test(NAME cli_callgrind
           COMMAND ${STEEPWALK_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_callgrind.py
                   --script ${PROJECT_SOURCE_DIR}/scripts/callgrind-qp --steepwalk ${steepwalk_exe}
                   --file ${qp_shared}/grf-groove-dev.qp --filter-n 9)
  steepwalk_test_properties(cli_callgrind REQS SW-QP-057 LABELS cli perf TIMEOUT 300)
endif()

# `steepwalk sim`: the stiff-PD stand holds in the 50° groove and slides on a single 50° plane (mu = 1).
add_test(NAME cli_sim_stand
         COMMAND ${STEEPWALK_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_sim_stand.py --steepwalk ${steepwalk_exe})
steepwalk_test_properties(cli_sim_stand REQS SW-SIM-050 LABELS cli sim TIMEOUT 300)
