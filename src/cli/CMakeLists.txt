# The `steepwalk` command-line program (target steepwalk_cli; the name steepwalk::steepwalk is kept for the C ABI
# library). A subcommand is one source file here plus one entry in the table of main.cpp.
add_executable(steepwalk_cli main.cpp qp_command.cpp sim_command.cpp groove_command.cpp)
set_target_properties(steepwalk_cli PROPERTIES OUTPUT_NAME steepwalk)
target_compile_definitions(steepwalk_cli PRIVATE STEEPWALK_VERSION="${PROJECT_VERSION}"
                                                  STEEPWALK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# `groove` runs the walk harness (sim/harness), which drives the controller through the C ABI library.
target_link_libraries(steepwalk_cli PRIVATE steepwalk::qp steepwalk::model steepwalk::sim steepwalk::harness)
# <valgrind/callgrind.h> (Debian package valgrind): client requests for `qp bench`, no-ops outside valgrind.
find_path(STEEPWALK_VALGRIND_INCLUDE_DIR valgrind/callgrind.h REQUIRED)
target_include_directories(steepwalk_cli SYSTEM PRIVATE ${STEEPWALK_VALGRIND_INCLUDE_DIR})
steepwalk_warnings(steepwalk_cli)
# A program, not a library to link against: installed next to the exported package, not part of its targets.
include(GNUInstallDirs)
install(TARGETS steepwalk_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
