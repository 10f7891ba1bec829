# steepwalk::control — the whole-body controller (paper Sec. 2, 3.1, 5.3, 5.4): config, GRF QP, tick.
steepwalk_add_module(control
  SOURCES config.cpp centroidal.cpp grf_optimizer.cpp whole_body_controller.cpp baselines.cpp swing_leg.cpp
  DEPS steepwalk::base steepwalk::model steepwalk::qp
)
