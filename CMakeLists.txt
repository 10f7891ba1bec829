# steepwalk: controller, simulator and verification harness for quasi-static walking of torque-controlled
# quadrupeds on steep terrain (Focchi et al., "High-slope Terrain Locomotion for Torque-Controlled Quadruped
# Robots"). Module graph and real-time rules: docs/architecture.md.
cmake_minimum_required(VERSION 3.25)
project(steepwalk VERSION 0.1.0 DESCRIPTION "Quasi-static walking on steep terrain for HyQ" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(STEEPWALK_BUILD_TESTS "Build the unit, property and conformance tests" ON)
option(STEEPWALK_BUILD_VERIFICATION "Build verification/ (links CGAL and FCL; slow to compile)" ON)
option(STEEPWALK_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(STEEPWALK_BUILD_RELEASE_ONLY_TESTS
       "Build the tests that only a Release build runs (labels acceptance, release-only, bench; the sanitizer and coverage presets exclude them)" ON)
option(STEEPWALK_BUILD_FUZZ "Build the libFuzzer targets in fuzz/ (clang only)" OFF)
option(STEEPWALK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(STEEPWALK_COVERAGE "Build with coverage instrumentation" OFF)
set(STEEPWALK_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH
    "Read-only reference material (paper, HyQ data, QP problem sets); tests read it")

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
# Installed programs find the installed libsteepwalk.so.1 next to them, wherever the prefix is moved.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
include(SteepwalkTargets)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# Every translation unit can then guard a scope with Eigen::internal::set_is_malloc_allowed(false); Eigen checks
# it with eigen_assert, so the guard bites in the Debug/sanitizer build and costs nothing under NDEBUG.
add_compile_definitions(EIGEN_RUNTIME_NO_MALLOC)

if(STEEPWALK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(STEEPWALK_COVERAGE)
  add_compile_options(--coverage -O0 -g)
  add_link_options(--coverage)
endif()

add_subdirectory(src)
add_subdirectory(sim)

if(STEEPWALK_BUILD_TESTS)
  enable_testing()
  # ctest keeps 1 KB of a passed test's output by default, also in its JUnit file; the certification report reads the
  # figures the verification and property tests print from there (SW-CERT-001), so keep all of it.
  file(WRITE ${PROJECT_BINARY_DIR}/CTestCustom.cmake
       "set(CTEST_CUSTOM_MAXIMUM_PASSED_TEST_OUTPUT_SIZE 1048576)\nset(CTEST_CUSTOM_MAXIMUM_FAILED_TEST_OUTPUT_SIZE 1048576)\n")
  add_subdirectory(tests)
  if(STEEPWALK_BUILD_VERIFICATION)
    add_subdirectory(verification)
  endif()
endif()
if(STEEPWALK_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(STEEPWALK_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()

include(SteepwalkInstall)
steepwalk_write_module_graph()
