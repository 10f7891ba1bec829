# Helpers shared by every module: warnings-as-errors for our own code, SYSTEM includes for third parties,
# and the test registration that ties tests to requirement IDs (spec/requirements.yaml).

# Warnings are errors for steepwalk code only; Eigen, Boost and CGAL come in as SYSTEM includes so their
# known g++ 12 false positives do not block the build.
function(steepwalk_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
                                             -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual -Werror)
  endif()
endfunction()

# steepwalk_add_module(<module> SOURCES ... [DEPS ...])
# One library target per module: steepwalk_<module>, alias steepwalk::<module>, exported as steepwalk::<module>.
function(steepwalk_add_module module)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  set(target steepwalk_${module})
  add_library(${target} STATIC ${ARG_SOURCES})
  add_library(steepwalk::${module} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${module} OUTPUT_NAME steepwalk_${module})
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:include>)
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_link_libraries(${target} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  steepwalk_warnings(${target})
  set_property(GLOBAL APPEND PROPERTY STEEPWALK_EXPORTED_TARGETS ${target})
endfunction()

# steepwalk_add_test(<name> SOURCES ... [LIBS ...] REQS SW-... [LABELS ...] [ARGS ...] [ENV K=V ...] [TIMEOUT s])
# Tests labelled acceptance, release-only or bench are not built when STEEPWALK_BUILD_RELEASE_ONLY_TESTS is OFF.
# Property tests pass ENV "RC_PARAMS=seed=<s> max_success=<n>" so that every run states and reuses its seed.
# Registers a Boost.Test executable as one ctest. Each requirement ID in REQS becomes a ctest label, which is how
# the traceability check (tests/spec) finds the evidence for a requirement.
function(steepwalk_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT;WORKING_DIRECTORY" "SOURCES;LIBS;REQS;LABELS;ARGS;ENV" ${ARGN})
  # A build whose test preset excludes these labels (sanitizer, coverage) does not compile them either.
  if(NOT STEEPWALK_BUILD_RELEASE_ONLY_TESTS AND ARG_LABELS MATCHES "(^|;)(acceptance|release-only|bench)(;|$)")
    return()
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  steepwalk_warnings(${name})
  if(TARGET steepwalk_test_pch)  # tests/support/CMakeLists.txt: the shared precompiled header
    set_target_properties(${name} PROPERTIES PRECOMPILE_HEADERS_REUSE_FROM steepwalk_test_pch)
    target_compile_options(${name} PRIVATE -Wno-error=invalid-pch)
  endif()
  set(wd "${CMAKE_CURRENT_BINARY_DIR}")
  if(ARG_WORKING_DIRECTORY)
    set(wd "${ARG_WORKING_DIRECTORY}")
  endif()
  add_test(NAME ${name} COMMAND ${name} ${ARG_ARGS} WORKING_DIRECTORY ${wd})
  steepwalk_test_properties(${name} REQS ${ARG_REQS} LABELS ${ARG_LABELS} TIMEOUT ${ARG_TIMEOUT} ENV ${ARG_ENV})
endfunction()

# Labels and environment for a ctest that already exists (also used for tests that run a command).
function(steepwalk_test_properties name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "REQS;LABELS;ENV" ${ARGN})
  if(NOT ARG_REQS)
    message(FATAL_ERROR "test ${name}: REQS is required (the requirement IDs it is evidence for)")
  endif()
  set(timeout 600)
  if(ARG_TIMEOUT)
    set(timeout ${ARG_TIMEOUT})
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${ARG_REQS};${ARG_LABELS}" TIMEOUT ${timeout}
                       ENVIRONMENT "STEEPWALK_SHARED_DIR=${STEEPWALK_SHARED_DIR};STEEPWALK_SOURCE_DIR=${PROJECT_SOURCE_DIR};${ARG_ENV}")
endfunction()

# Writes <build>/module_graph.txt: one line per module library, "target|LINK_LIBRARIES|INTERFACE_LINK_LIBRARIES",
# read by tests/spec/check_module_graph.py (the dependency rules of docs/architecture.md). Call once, at the end of
# the top-level CMakeLists.txt, when every module exists.
function(steepwalk_write_module_graph)
  get_property(targets GLOBAL PROPERTY STEEPWALK_EXPORTED_TARGETS)
  set(content "")
  foreach(t IN LISTS targets)
    string(APPEND content "${t}|$<TARGET_PROPERTY:${t},LINK_LIBRARIES>|$<TARGET_PROPERTY:${t},INTERFACE_LINK_LIBRARIES>\n")
  endforeach()
  file(GENERATE OUTPUT ${PROJECT_BINARY_DIR}/module_graph.txt CONTENT "${content}")
endfunction()
