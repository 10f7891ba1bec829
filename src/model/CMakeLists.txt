# steepwalk::model — HyQ kinematic tree, kinematics, IK, inertias, gravity and torque limits (base and Eigen only).
steepwalk_add_module(model SOURCES hyq_model.cpp hyq_parameters.cpp rotation.cpp DEPS steepwalk::base Eigen3::Eigen)
