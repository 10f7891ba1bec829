# Install-tree consumer test: `cmake --install` this build into a prefix, build tests/install/consumer against it
# with find_package(steepwalk CONFIG REQUIRED), run it; then move the prefix and do it again (relocatable package).
# Release only: the consumer is built in Release and the check needs the complete, optimised install tree.
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  add_test(NAME install_consumer
           COMMAND ${CMAKE_COMMAND}
                   -DSTEEPWALK_BUILD_DIR=${PROJECT_BINARY_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install-test
                   -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                   -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                   "-DGENERATOR=${CMAKE_GENERATOR}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_install_test.cmake)
  steepwalk_test_properties(install_consumer REQS SW-BUILD-001 SW-BUILD-002 SW-ABI-001 SW-ABI-002 LABELS install TIMEOUT 300)
endif()
