# steepwalk::harness — the groove-walk harness (SW-HARN-*): the simulator and the controller closed in a loop
# through the controller's C ABI only, the ground-truth judge, the CSV logs and summary.json. Links exactly
# steepwalk::sim, steepwalk::model and the C ABI library steepwalk::steepwalk (tests/spec/check_module_graph.py).
# Headers in sim/harness/include/steepwalk/harness/. run.cpp is the only source that calls sw_* functions.
steepwalk_add_module(harness SOURCES src/judge.cpp src/summary.cpp src/options.cpp src/run.cpp src/certificate_log.cpp
                     DEPS steepwalk::sim steepwalk::model steepwalk::steepwalk)
target_include_directories(steepwalk_harness PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                    $<INSTALL_INTERFACE:include>)
install(DIRECTORY include/steepwalk DESTINATION include)
