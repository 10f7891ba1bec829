# bench/: Release benchmarks. Figures go into docs/performance.md with the command that produced them.
# Instruction counts come from callgrind (repeatable on these noisy 2-core machines): each benchmark brackets exactly
# its measured loop with CALLGRIND_START_INSTRUMENTATION + CALLGRIND_TOGGLE_COLLECT (and the reverse after it), so
# run it under  valgrind --tool=callgrind --collect-atstart=no  and divide the total by the number of solves it
# prints (scripts/callgrind-qp does this for `steepwalk qp bench`).
add_executable(bench_llt_floor llt_floor.cpp)
target_link_libraries(bench_llt_floor PRIVATE steepwalk::qp)
steepwalk_warnings(bench_llt_floor)
