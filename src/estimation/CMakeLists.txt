# steepwalk::estimation — foot forces, contact, leg odometry fused with the IMU (docs/estimation.md). Model only.
steepwalk_add_module(estimation SOURCES state_estimator.cpp DEPS steepwalk::base steepwalk::model)
