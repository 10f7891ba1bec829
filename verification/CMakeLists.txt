# verification/: exact-arithmetic (CGAL) cross-checks and the FCL swing collision checks; the only place CGAL and FCL
# may be linked.
find_package(CGAL REQUIRED COMPONENTS Core)

# SW-VER-001..003: the QP solver against CGAL's exact rational QP solver — random small integer problems (cold and
# warm starts) and the Maros–Mészáros problems with m <= 600. All CGAL code lives in this one translation unit
# (its headers are slow to compile). ~1 s for the 2000 random cases, ~5-10 s for Maros–Mészáros (Release).
steepwalk_add_test(verification_qp_cgal_exact
  SOURCES qp/qp_cgal_exact_test.cpp
  LIBS steepwalk::qp steepwalk_testing CGAL::CGAL
  REQS SW-VER-001 SW-VER-002 SW-VER-003
  LABELS verification
  ENV "RC_PARAMS=seed=20261214 max_success=2000")

# SW-VER-010/011: the support geometry (include/steepwalk/gait/support_geometry.hpp) on CGAL's exact number types
# (rationals for the predicates, exact algebraic numbers via CGAL_Core for the margins and the CoM target) against
# the same text on double and the core's compiled SupportRegion::inside_margin.
steepwalk_add_test(verification_support_geometry_exact
  SOURCES geometry/support_geometry_exact_test.cpp
  LIBS steepwalk::gait steepwalk_testing CGAL::CGAL CGAL::CGAL_Core
  REQS SW-VER-010 SW-VER-011 SW-GAIT-030
  LABELS verification
  ENV "RC_PARAMS=seed=20261222 max_success=3000")

# SW-VER-012/013: every move-CoM target and every certified force of the acceptance walks, rechecked exactly from
# their logs (plans.csv, grf.bin in tests/harness/acceptance's acceptance-out/), after the walks (fixture).
if(STEEPWALK_BUILD_RELEASE_ONLY_TESTS AND TARGET steepwalk_harness)
  steepwalk_add_test(verification_acceptance_exact
    SOURCES acceptance/acceptance_exact_test.cpp
    LIBS steepwalk::gait steepwalk::harness steepwalk_testing CGAL::CGAL
    ARGS -- ${PROJECT_BINARY_DIR}/tests/harness/acceptance/acceptance-out
    REQS SW-VER-012 SW-VER-013 SW-ABI-040 SW-GAIT-031
    LABELS verification acceptance
    TIMEOUT 900)
  set_tests_properties(verification_acceptance_exact PROPERTIES FIXTURES_REQUIRED acceptance_logs)
endif()

# SW-VER-020/021: the acceptance walks' planned swings (their swings.csv) and short walks over random grooves,
# checked with FCL's continuous collision against the terrain, and every logged configuration for interference.
find_package(fcl 0.7 REQUIRED)
if(STEEPWALK_BUILD_RELEASE_ONLY_TESTS AND TARGET steepwalk_harness)
  steepwalk_add_test(verification_swing_collision
    SOURCES collision/swing_collision_test.cpp
    LIBS steepwalk::harness steepwalk::sim steepwalk::gait steepwalk::model steepwalk_testing fcl
    ARGS -- ${PROJECT_BINARY_DIR}/tests/harness/acceptance/acceptance-out
    REQS SW-VER-020 SW-VER-021 SW-VER-022 SW-VER-023 SW-HARN-017
    LABELS verification acceptance
    ENV "RC_PARAMS=seed=20261222 max_success=24"
    TIMEOUT 900)
  set_tests_properties(verification_swing_collision PROPERTIES FIXTURES_REQUIRED acceptance_logs)
endif()
