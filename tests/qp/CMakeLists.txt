# tests for steepwalk::qp — solver and certificate (helper "solver"); each ctest lists the requirement IDs
# (spec/requirements.yaml) it is evidence for.
steepwalk_add_test(qp_solver_unit
  SOURCES test_solver_unit.cpp
  LIBS steepwalk::qp steepwalk_testing
  REQS SW-QP-001 SW-QP-002 SW-QP-003 SW-QP-004 SW-QP-005 SW-QP-006 SW-QP-007 SW-QP-010 SW-QP-013 SW-QP-014 SW-QP-015
       SW-QP-122 SW-QP-123
  LABELS qp unit
  TIMEOUT 120)

steepwalk_add_test(qp_solver_properties
  SOURCES test_solver_properties.cpp
  LIBS steepwalk::qp steepwalk_testing
  REQS SW-QP-002 SW-QP-003 SW-QP-007 SW-QP-010 SW-QP-011 SW-QP-130
  LABELS qp property
  ENV "RC_PARAMS=seed=20261214 max_success=1000"
  TIMEOUT 300)

steepwalk_add_test(qp_solver_bad_input
  SOURCES test_solver_bad_input.cpp
  LIBS steepwalk::qp steepwalk_testing
  REQS SW-QP-004 SW-QP-009
  LABELS qp unit
  TIMEOUT 120)

# ---- begin: qp_file_unit (owned by helper "cli"; .qp reader/writer, src/qp/qp_file.cpp) ----
steepwalk_add_test(qp_file_unit
  SOURCES test_qp_file.cpp
  LIBS steepwalk::qp steepwalk_testing
  REQS SW-QP-050 SW-QP-051 SW-QP-052
  LABELS qp unit
  ENV "RC_PARAMS=seed=20261214 max_success=1000"
  TIMEOUT 120)
# ---- end: qp_file_unit ----

steepwalk_add_test(qp_solver_no_alloc
  SOURCES test_solver_no_alloc.cpp
  LIBS steepwalk::qp steepwalk_testing
  REQS SW-QP-008 SW-QP-010
  LABELS qp unit realtime
  TIMEOUT 120)

steepwalk_add_test(qp_certificate_unit
  SOURCES test_certificate_unit.cpp
  LIBS steepwalk::qp steepwalk_testing
  REQS SW-QP-002 SW-QP-003 SW-QP-006 SW-QP-012 SW-QP-122 SW-QP-123
  LABELS qp unit
  TIMEOUT 60)

# ---- begin: qp_solver_fastpath (owned by helper "fastpath"; src/qp/fastpath.hpp) ----
steepwalk_add_test(qp_solver_fastpath
  SOURCES test_solver_fastpath.cpp
  LIBS steepwalk::qp steepwalk_testing
  REQS SW-QP-080 SW-QP-081 SW-QP-082 SW-QP-083 SW-QP-084 SW-QP-120 SW-QP-121
  LABELS qp unit property realtime
  ENV "RC_PARAMS=seed=20261214 max_success=300"
  TIMEOUT 300)
# The fast path's internal header, and the GRF problems for the whole-file comparison.
target_include_directories(qp_solver_fastpath PRIVATE ${PROJECT_SOURCE_DIR}/src/qp)
target_compile_definitions(qp_solver_fastpath PRIVATE STEEPWALK_GRF_FILE="${STEEPWALK_SHARED_DIR}/qp/grf-groove-dev.qp")
# ---- end: qp_solver_fastpath ----

# ---- begin: qp_solver_degenerate (owned by helper "qp3"; degenerate vertices and the iteration limit) ----
steepwalk_add_test(qp_solver_degenerate
  SOURCES test_solver_degenerate.cpp
  LIBS steepwalk::qp steepwalk_testing
  REQS SW-QP-100 SW-QP-101 SW-QP-102 SW-QP-130
  LABELS qp unit property
  ENV "RC_PARAMS=seed=20261214 max_success=2000"
  TIMEOUT 300)
target_compile_definitions(qp_solver_degenerate PRIVATE
  STEEPWALK_DEGENERATE_QP="${CMAKE_CURRENT_SOURCE_DIR}/data/grf_all_fmax_zero_degenerate.qp")
# ---- end: qp_solver_degenerate ----
