# A project outside steepwalk that uses the installed package, as a user would.
cmake_minimum_required(VERSION 3.25)
project(steepwalk_consumer LANGUAGES C CXX)
find_package(steepwalk CONFIG REQUIRED)
# The package found must be the one under test, not some other installation.
if(DEFINED EXPECTED_STEEPWALK_DIR)
  cmake_path(IS_PREFIX EXPECTED_STEEPWALK_DIR "${steepwalk_DIR}" NORMALIZE found_under_prefix)
  if(NOT found_under_prefix)
    message(FATAL_ERROR "found steepwalk in ${steepwalk_DIR}, expected under ${EXPECTED_STEEPWALK_DIR}")
  endif()
endif()
message(STATUS "steepwalk ${steepwalk_VERSION} from ${steepwalk_DIR}")
add_executable(steepwalk_consumer main.cpp)
target_link_libraries(steepwalk_consumer PRIVATE steepwalk::qp)
# The C ABI: a C program linking the shared library.
add_executable(steepwalk_c_consumer c_consumer.c)
target_link_libraries(steepwalk_c_consumer PRIVATE steepwalk::steepwalk)
