# steepwalk::sim — the multibody simulator core (SW-SIM-*): spatial algebra, ABA/RNEA/CRBA dynamics of a floating-base
# tree, integrators, and the MJCF writer for the MuJoCo cross-check. Depends on steepwalk::model (the HyQ numbers) and
# Eigen; never on the controller. Headers live in sim/include/steepwalk/sim/.
steepwalk_add_module(sim SOURCES src/dynamics.cpp src/integrator.cpp src/mjcf.cpp src/terrain.cpp src/contact.cpp src/simulator.cpp src/stand.cpp DEPS steepwalk::model Eigen3::Eigen)
target_include_directories(steepwalk_sim PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                $<INSTALL_INTERFACE:include>)
install(DIRECTORY include/steepwalk DESTINATION include)
add_subdirectory(harness)
