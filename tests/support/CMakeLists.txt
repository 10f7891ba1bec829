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
