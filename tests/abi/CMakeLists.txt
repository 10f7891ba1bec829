# tests for the C ABI (src/abi/, include/steepwalk/steepwalk.h).

# The C consumer: HyQ standing in the 50° groove through the shared library, fed by the model's numbers.
add_executable(abi_groove_fixture abi_groove_fixture.cpp)
target_include_directories(abi_groove_fixture PRIVATE ${PROJECT_SOURCE_DIR}/tests/control)
target_link_libraries(abi_groove_fixture PRIVATE steepwalk::control steepwalk_testing)
steepwalk_warnings(abi_groove_fixture)
add_test(NAME abi_groove_fixture COMMAND abi_groove_fixture ${CMAKE_CURRENT_BINARY_DIR}/groove_fixture.txt)
steepwalk_test_properties(abi_groove_fixture REQS SW-ABI-020 LABELS abi)
set_tests_properties(abi_groove_fixture PROPERTIES FIXTURES_SETUP abi_groove)

add_executable(abi_c_consumer abi_c_consumer.c)
target_link_libraries(abi_c_consumer PRIVATE steepwalk::steepwalk m)
set_target_properties(abi_c_consumer PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(abi_c_consumer PRIVATE -Wall -Wextra -Wpedantic -Werror)
if(STEEPWALK_SANITIZE AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  # The C program links the sanitizer runtimes for the library (src/abi/CMakeLists.txt), which needs UBSan's C++
  # part (vptr checks): clang++ as the linker brings it; the source stays C11.
  set_target_properties(abi_c_consumer PROPERTIES LINKER_LANGUAGE CXX)
endif()
add_test(NAME abi_c_consumer COMMAND abi_c_consumer ${CMAKE_CURRENT_BINARY_DIR}/groove_fixture.txt)
steepwalk_test_properties(abi_c_consumer REQS SW-ABI-001 SW-ABI-002 SW-ABI-020 SW-ABI-030 SW-CTRL-033 LABELS abi TIMEOUT 300)
set_tests_properties(abi_c_consumer PROPERTIES FIXTURES_REQUIRED abi_groove)

add_test(NAME abi_c_consumer_inscribed
         COMMAND abi_c_consumer ${CMAKE_CURRENT_BINARY_DIR}/groove_fixture.txt ${CMAKE_CURRENT_SOURCE_DIR}/inscribed.yaml)
steepwalk_test_properties(abi_c_consumer_inscribed REQS SW-ABI-001 SW-ABI-020 SW-ABI-021 LABELS abi TIMEOUT 300)
set_tests_properties(abi_c_consumer_inscribed PROPERTIES FIXTURES_REQUIRED abi_groove)

steepwalk_add_test(abi_misuse
  SOURCES abi_misuse_test.cpp
  LIBS steepwalk::steepwalk steepwalk::control steepwalk_testing
  REQS SW-ABI-003 SW-ABI-004 SW-ABI-005 SW-ABI-006 SW-ABI-007 SW-ABI-008 SW-ABI-009 SW-ABI-010 SW-ABI-011 SW-ABI-120
       SW-ABI-031 SW-ABI-040 SW-ABI-041 SW-TICK-001 SW-TICK-002 SW-PERF-001
  LABELS abi unit realtime
  TIMEOUT 300)
target_include_directories(abi_misuse PRIVATE ${PROJECT_SOURCE_DIR}/tests/control)
