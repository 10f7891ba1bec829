# bench/: Release benchmarks. Figures go into docs/performance.md with the command that produced them.
# Instruction counts come from callgrind (repeatable on these noisy 2-core machines): each benchmark brackets exactly
# its measured loop with CALLGRIND_START_INSTRUMENTATION + CALLGRIND_TOGGLE_COLLECT (and the reverse after it), so
# run it under  valgrind --tool=callgrind --collect-atstart=no  and divide the total by the number of solves it
# prints (scripts/callgrind-qp does this for `steepwalk qp bench`).
add_executable(bench_llt_floor llt_floor.cpp)
target_link_libraries(bench_llt_floor PRIVATE steepwalk::qp)
steepwalk_warnings(bench_llt_floor)

# ---- sim (helper "sim"): simulator speed standing in the 50° groove next to MuJoCo 2.2 --------------------------
# Debian's imported target mujoco::mujoco lists a non-existent include directory, so the library is found directly.
find_library(STEEPWALK_MUJOCO_LIBRARY NAMES mujoco)
find_path(STEEPWALK_MUJOCO_INCLUDE_DIR NAMES mujoco/mujoco.h)
if(STEEPWALK_MUJOCO_LIBRARY AND STEEPWALK_MUJOCO_INCLUDE_DIR)
  add_executable(bench_sim_groove sim_groove.cpp)
  target_link_libraries(bench_sim_groove PRIVATE steepwalk::sim ${STEEPWALK_MUJOCO_LIBRARY})
  target_include_directories(bench_sim_groove SYSTEM PRIVATE ${STEEPWALK_MUJOCO_INCLUDE_DIR})
  steepwalk_warnings(bench_sim_groove)
endif()
# ---- end sim ------------------------------------------------------------------------------------------------------

# ---- the whole tick through the C ABI (SW-PERF-001) ----------------------------------------------------------------
if(TARGET steepwalk_testing)
  add_executable(bench_abi_tick abi_tick.cpp)
  target_include_directories(bench_abi_tick PRIVATE ${PROJECT_SOURCE_DIR}/tests/control)
  target_link_libraries(bench_abi_tick PRIVATE steepwalk::steepwalk steepwalk::control steepwalk_testing)
  steepwalk_warnings(bench_abi_tick)
  # SW-PERF-001: the tick's instruction count (callgrind; exact, so asserted). Needs valgrind, not the sanitizers.
  find_program(STEEPWALK_VALGRIND valgrind)
  if(STEEPWALK_VALGRIND AND NOT STEEPWALK_SANITIZE)
    add_test(NAME perf_tick_instructions
             COMMAND ${STEEPWALK_PYTHON3} ${PROJECT_SOURCE_DIR}/tests/tick/check_tick_instructions.py
                     --script ${PROJECT_SOURCE_DIR}/scripts/callgrind-tick --bench $<TARGET_FILE:bench_abi_tick>)
    steepwalk_test_properties(perf_tick_instructions REQS SW-PERF-001 LABELS tick perf TIMEOUT 120)
  endif()
endif()
