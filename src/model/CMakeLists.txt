# steepwalk::model — HyQ kinematics, inertias, torque limits (being implemented)
