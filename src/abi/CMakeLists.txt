# steepwalk::steepwalk — the C ABI (include/steepwalk/steepwalk.h): a shared library with SONAME libsteepwalk.so.1
# that marshals the plain C types over steepwalk::tick and exports only sw_*: the version script exports.map makes
# every other symbol (our C++, the static modules linked in) local.
add_library(steepwalk SHARED steepwalk_abi.cpp)
add_library(steepwalk::steepwalk ALIAS steepwalk)
set_target_properties(steepwalk PROPERTIES
  EXPORT_NAME steepwalk OUTPUT_NAME steepwalk
  VERSION ${PROJECT_VERSION} SOVERSION 1
  VISIBILITY_INLINES_HIDDEN ON
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exports.map)
target_include_directories(steepwalk PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                            $<INSTALL_INTERFACE:include>)
target_link_libraries(steepwalk PRIVATE steepwalk::tick)
target_link_options(steepwalk PRIVATE "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map")
# Every symbol resolved at link time, except under clang's sanitizers: clang links the ASan/UBSan runtimes into
# executables only, so a sanitized shared library leaves them undefined for the executable to provide.
if(NOT (STEEPWALK_SANITIZE AND CMAKE_CXX_COMPILER_ID MATCHES "Clang"))
  target_link_options(steepwalk PRIVATE "LINKER:--no-undefined")
endif()
steepwalk_warnings(steepwalk)
set_property(GLOBAL APPEND PROPERTY STEEPWALK_EXPORTED_TARGETS steepwalk)
