# cmake -DSTEEPWALK_BUILD_DIR=... -DWORK_DIR=... -DCONSUMER_SOURCE_DIR=... [-DCXX_COMPILER=...] [-DGENERATOR=...]
#       -P run_install_test.cmake
# 1. install the build tree into WORK_DIR/prefix;
# 2. configure, build and run the consumer against it;
# 3. copy the prefix to WORK_DIR/moved/prefix, delete the original, and repeat step 2 against the copy: nothing
#    in the package may point back at where it was installed (or at the build tree);
# 4. run the installed `steepwalk` program from the moved prefix.
foreach(var STEEPWALK_BUILD_DIR WORK_DIR CONSUMER_SOURCE_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_install_test.cmake: -D${var}=... is required")
  endif()
endforeach()

function(run_checked)
  execute_process(COMMAND ${ARGV} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " cmd "${ARGV}")
    message(FATAL_ERROR "command failed (${rc}): ${cmd}\n--- stdout\n${out}\n--- stderr\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
run_checked(${CMAKE_COMMAND} --install "${STEEPWALK_BUILD_DIR}" --prefix "${prefix}")
message(STATUS "installed into ${prefix}")

set(generator_args "")
if(GENERATOR)
  set(generator_args -G "${GENERATOR}")
endif()
set(compiler_args "")
if(CXX_COMPILER)
  set(compiler_args "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}")
endif()

function(build_and_run_consumer prefix_dir build_dir)
  run_checked(${CMAKE_COMMAND} -S "${CONSUMER_SOURCE_DIR}" -B "${build_dir}" ${generator_args} ${compiler_args}
              -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${prefix_dir}" -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON
              "-DEXPECTED_STEEPWALK_DIR=${prefix_dir}")
  run_checked(${CMAKE_COMMAND} --build "${build_dir}")
  run_checked("${build_dir}/steepwalk_consumer")
  message(STATUS "consumer against ${prefix_dir}: ${last_output}")
  run_checked("${build_dir}/steepwalk_c_consumer")
  message(STATUS "C consumer against ${prefix_dir}: ${last_output}")
endfunction()

build_and_run_consumer("${prefix}" "${WORK_DIR}/consumer-build")

# Relocate: copy, then remove the original so that a stale absolute path cannot be found.
file(MAKE_DIRECTORY "${WORK_DIR}/moved")
file(COPY "${prefix}" DESTINATION "${WORK_DIR}/moved")
file(REMOVE_RECURSE "${prefix}")
set(moved "${WORK_DIR}/moved/prefix")
file(GLOB_RECURSE package_files "${moved}/lib*/cmake/steepwalk/*.cmake")
foreach(f IN LISTS package_files)
  file(READ "${f}" text)
  string(FIND "${text}" "${prefix}/" at)
  string(FIND "${text}" "${STEEPWALK_BUILD_DIR}" at_build)
  if(NOT at EQUAL -1 OR NOT at_build EQUAL -1)
    message(FATAL_ERROR "${f} names the install prefix or the build tree: the package is not relocatable")
  endif()
endforeach()
build_and_run_consumer("${moved}" "${WORK_DIR}/consumer-build-moved")

run_checked("${moved}/bin/steepwalk" --version)
message(STATUS "installed program: ${last_output}")
run_checked("${moved}/bin/steepwalk" qp solve "${CONSUMER_SOURCE_DIR}/two_variables.qp")
if(NOT last_output MATCHES "\"status\":\"solved\"")
  message(FATAL_ERROR "installed steepwalk qp solve did not solve two_variables.qp:\n${last_output}")
endif()
message(STATUS "install-tree consumer test passed")
