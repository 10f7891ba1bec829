# One library target per module; dependencies point one way (docs/architecture.md):
#   base (the contract idiom; every module may use it)
#   qp (Eigen only)   model   estimation -> model   control -> model, qp   safety -> model   gait -> control
#   tick -> base, model, estimation, safety, control, gait (composes the 1 kHz tick)
#   the C ABI (steepwalk::steepwalk) -> tick: marshalling only. sim/ and the adapter use the core, never the reverse.
add_subdirectory(base)
add_subdirectory(qp)
add_subdirectory(model)
add_subdirectory(estimation)
add_subdirectory(safety)
add_subdirectory(control)
add_subdirectory(gait)
add_subdirectory(tick)
add_subdirectory(abi)
add_subdirectory(cli)
