# Shared test utilities: the allocation guard (replaced global operator new/delete; malloc interposed in
# non-sanitizer builds) and RapidCheck helpers that print seed and case count.
add_library(steepwalk_testing STATIC alloc_guard.cpp property.cpp)
target_include_directories(steepwalk_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(steepwalk_testing PUBLIC Eigen3::Eigen rapidcheck rapidcheck_boost_test
                                               Boost::unit_test_framework)
if(NOT STEEPWALK_SANITIZE)
  target_compile_definitions(steepwalk_testing PRIVATE STEEPWALK_INTERPOSE_MALLOC=1)
endif()
steepwalk_warnings(steepwalk_testing)

# One precompiled header for every test executable of steepwalk_add_test (PRECOMPILE_HEADERS_REUSE_FROM): the
# third-party headers that nearly every test parses — Eigen, RapidCheck and the standard library — which are ≈ 40 %
# of a test's compile time. Boost.Test stays out: each test defines BOOST_TEST_MODULE before it includes
# <boost/test/unit_test.hpp>. The host is an executable linking what the tests link, so it is compiled with their
# flags; a test whose flags differ gets an "invalid PCH" warning (not an error) and parses the headers as text.
option(STEEPWALK_TEST_PCH "Share one precompiled header among the test executables" ON)
if(STEEPWALK_TEST_PCH)
  add_executable(steepwalk_test_pch pch_host.cpp)
  target_link_libraries(steepwalk_test_pch PRIVATE steepwalk_testing)
  steepwalk_warnings(steepwalk_test_pch)
  target_compile_options(steepwalk_test_pch PUBLIC -Wno-error=invalid-pch)
  target_precompile_headers(steepwalk_test_pch PRIVATE
    <Eigen/Dense> <Eigen/Geometry> <rapidcheck.h>
    <algorithm> <array> <cmath> <cstdint> <cstdio> <cstdlib> <filesystem> <fstream> <functional> <limits>
    <numbers> <random> <stdexcept> <string> <vector>)
endif()
