# steepwalk::gait — motion generation of the static walk (paper Sec. 3; SW-GAIT-001 …): the Fig. 4 state machine, the
# CoM spline, the support region (Bretl & Lall's iterative projection), unload/load ramps, the swing and its search.
# Depends on the controller (its config, the GRF QP for the target check), never the reverse.
steepwalk_add_module(gait
  SOURCES static_walk.cpp step_planner.cpp support_region.cpp
  DEPS steepwalk::base steepwalk::control)
