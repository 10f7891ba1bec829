# Replay of the fuzz seed corpus (fuzz/corpus/<target>/) through the fuzz targets' invariant code compiled with the
# project's compiler (g++), label fuzz-regression: the invariants of docs/fuzzing.md are checked by ctest too, in the
# Release and the sanitizer builds. libFuzzer itself runs from scripts/fuzz (clang preset "fuzz").
set(fuzz_dir ${PROJECT_SOURCE_DIR}/fuzz)

function(steepwalk_add_fuzz_replay name target)
  cmake_parse_arguments(ARG "" "" "LIBS;REQS" ${ARGN})
  add_executable(${name} replay_main.cpp ${fuzz_dir}/${target}.cpp)
  target_include_directories(${name} PRIVATE ${fuzz_dir})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  steepwalk_warnings(${name})
  add_test(NAME ${name} COMMAND ${name} ${fuzz_dir}/corpus/${target} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  steepwalk_test_properties(${name} REQS ${ARG_REQS} LABELS fuzz-regression TIMEOUT 300)
endfunction()

steepwalk_add_fuzz_replay(fuzz_qp_regression fuzz_qp
  LIBS steepwalk::qp
  REQS SW-FUZZ-001 SW-FUZZ-002 SW-FUZZ-003 SW-FUZZ-004 SW-FUZZ-005 SW-FUZZ-006 SW-FUZZ-007 SW-FUZZ-008 SW-FUZZ-009
       SW-QP-100 SW-QP-102 SW-QP-103 SW-QP-122 SW-QP-123)

if(TARGET steepwalk AND EXISTS ${fuzz_dir}/fuzz_abi.cpp)
  steepwalk_add_fuzz_replay(fuzz_abi_regression fuzz_abi
    LIBS steepwalk steepwalk::model
    REQS SW-FUZZ-020 SW-FUZZ-021 SW-FUZZ-022 SW-FUZZ-023 SW-FUZZ-024 SW-FUZZ-025 SW-FUZZ-026 SW-FUZZ-027 SW-FUZZ-028)
endif()
