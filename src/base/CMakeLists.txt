# steepwalk::base — the contract idiom and number format of every module's configuration checks (SW-BASE-001).
# The C++ standard library only; every module may depend on it.
steepwalk_add_module(base SOURCES contract.cpp)
