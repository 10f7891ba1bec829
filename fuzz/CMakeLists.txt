# fuzz/: libFuzzer targets (preset "fuzz": clang 14, RelWithDebInfo, ASan + UBSan). docs/fuzzing.md says how to
# run them (scripts/fuzz); the invariant code is also compiled with g++ by tests/fuzz/ to replay the seed corpus.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "STEEPWALK_BUILD_FUZZ needs clang (libFuzzer); use the preset 'fuzz' (clang++-14)")
endif()

# Coverage feedback for libFuzzer inside the code under test: every steepwalk library gets the fuzzer's edge
# instrumentation (-fsanitize=fuzzer-no-link); the fuzz executables link libFuzzer's main (-fsanitize=fuzzer).
# Comparison tracing is left out of the libraries: in the solver's index loops it took half the run time (perf,
# __sanitizer_cov_trace_const_cmp8) and it finds magic constants in parsers, of which the numeric code has none.
get_property(steepwalk_module_targets GLOBAL PROPERTY STEEPWALK_EXPORTED_TARGETS)
foreach(t IN LISTS steepwalk_module_targets ITEMS steepwalk)
  if(TARGET ${t})
    target_compile_options(${t} PRIVATE -fsanitize=fuzzer-no-link -fno-sanitize-coverage=trace-cmp)
  endif()
endforeach()

function(steepwalk_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  steepwalk_warnings(${name})
endfunction()

steepwalk_add_fuzzer(fuzz_qp SOURCES fuzz_qp.cpp LIBS steepwalk::qp)

# The C ABI (src/abi/, shared library target `steepwalk`).
if(TARGET steepwalk)
  # (src/abi/CMakeLists.txt drops --no-undefined under clang's sanitizers: the executable provides the runtimes.)
  steepwalk_add_fuzzer(fuzz_abi SOURCES fuzz_abi.cpp LIBS steepwalk steepwalk::model)
else()
  message(STATUS "fuzz: no target 'steepwalk' (the C ABI) yet; fuzz_abi is not built")
endif()
