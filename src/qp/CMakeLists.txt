# steepwalk::qp — depends on Eigen alone.
steepwalk_add_module(qp
  SOURCES solver.cpp workspace.cpp certificate.cpp qp_file.cpp
  DEPS Eigen3::Eigen)
