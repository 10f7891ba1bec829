# steepwalk::tick — the 1 kHz tick (SW-TICK-001): TickModel (the configuration validated once and the robot model),
# TickData (every module's state) and step(); the configuration's YAML loader and writer. Composes the modules;
# the C ABI (src/abi) is marshalling over it.
find_package(yaml-cpp REQUIRED)
steepwalk_add_module(tick
  SOURCES tick.cpp config.cpp
  DEPS steepwalk::base steepwalk::model steepwalk::estimation steepwalk::safety steepwalk::control steepwalk::gait
  PRIVATE_DEPS yaml-cpp)
