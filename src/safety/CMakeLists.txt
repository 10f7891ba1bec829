# steepwalk::safety — the per-tick safety monitor (SW-SAFE-*; docs/safety.md). Depends on model for joint limits.
steepwalk_add_module(safety SOURCES safety_monitor.cpp DEPS steepwalk::base steepwalk::model)
