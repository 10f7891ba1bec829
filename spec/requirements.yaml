# steepwalk requirements. Each entry: a stable ID, the statement, its source (paper section/equation or rationale),
# the verification method, and the ctests that are its evidence. Each of those tests carries the ID as a ctest label
# (steepwalk_add_test(... REQS ...)); tests/spec/check_traceability.py (ctest `spec_traceability`) fails when a
# requirement has no evidence, names a test that does not exist, or a test names an ID defined nowhere.
# The certification report (later issue) is generated from this file.
requirements:
  - id: SW-SPEC-001
    statement: >-
      Every requirement in spec/requirements.yaml has an ID, a statement, a source, a verification method and at least
      one test; every test it names exists and carries its ID; every requirement ID a test carries is defined here.
    source: "issue 2 §1 (traceability)"
    verification: "test: tests/spec/check_traceability.py over `ctest --show-only=json-v1`"
    tests: [spec_traceability]
  - id: SW-CERT-001
    statement: >-
      scripts/certify writes out/certification/report.html (self-contained: inline style and figures, no script, no
      network) and report.md from one run: the configuration (commit, compilers and flags, dependency versions), the
      requirements matrix in both directions with each verdict from this run's results, the ctest results, every
      property test's seed and case count, the fuzz statistics and findings, the coverage of the core by module, the
      static analysis (clang-tidy, cppcheck), the exact-geometry and collision checks, the worst-case tick, the
      acceptance walks with a figure, the statistical claim of the randomized trials and the known limitations
      (requirements marked limitation: true). It exits 1 when a requirement is unverified or a section's input is
      missing, naming each.
    source: "issue 14 §5 (the certification report)"
    verification: >-
      test: certification_report_renders (an invented complete run certifies and renders in headless chromium with
      every section and no console message; a failed evidence test and a missing coverage summary each fail it)
    tests: [certification_report_renders]
  - id: SW-SPEC-002
    statement: >-
      A requirement is verified by a run only when every test that is its evidence ran and passed in that run: the
      traceability check reads the run's ctest JUnit results (every build of scripts/test), counts a test passed
      only when it appears and passed in every build it appears in, lists each unverified requirement with its
      test and outcome (failed, not run, did not run), and fails the test command when any requirement is
      unverified; the verdicts are written to build/traceability.json.
    source: "issue 14 §1 (the traceability check reads the results, not only the labels)"
    verification: >-
      test: spec_traceability_results_selftest (invented release/debug JUnit files: exactly the expected verdicts);
      scripts/test runs the check over its own results after both builds
    tests: [spec_traceability_results_selftest]

  # Requirements for the dense QP solver and its certificates (helper "solver"; IDs SW-QP-001 … SW-QP-049).
  # The lead merges this draft into spec/requirements.yaml.
  - id: SW-QP-001
    statement: >-
      steepwalk::qp::Solver solves minimise ½xᵀHx + gᵀx subject to lo ≤ Cx ≤ hi and xlo ≤ x ≤ xhi (row i an
      equality when lo_i = hi_i; a bound with |b| ≥ Settings::infinity is absent) and reports exactly one Status of
      solved, solved-inaccurate, primal-infeasible, unbounded, non-convex, max-iterations, invalid-input, each with a
      NUL-terminated message; status_name() gives the fixed spelling of each.
    source: issue 2 §3 (QP form and status set); paper eq. 6-8 (the GRF problem is an instance)
    verification: test — qp_solver_unit checks hand-solved problems of every constraint kind and every status name
    tests: [qp_solver_unit]
  - id: SW-QP-002
    statement: >-
      Every solve ends with kkt_residuals(problem, x, y, z) computed from the problem and the answer only (never from
      solver state), stored in Result::kkt; the status is solved only when KktResiduals::max() ≤
      Settings::kkt_tolerance (1e-9), otherwise solved-inaccurate. The residuals are the scaled stationarity, primal
      violation, wrong-sign multiplier and complementarity measures defined in certificate.hpp.
    source: issue 2 §3 (honest certificate on every solve); ANCHORS.md (residual stopping rules report wrong answers)
    verification: >-
      test — qp_solver_unit compares Result::kkt with an outside kkt_residuals call; qp_solver_properties requires
      KKT ≤ 1e-9 on random problems; qp_certificate_unit shows the residuals reject perturbed answers
    tests: [qp_solver_unit, qp_solver_properties, qp_certificate_unit]
  - id: SW-QP-003
    statement: >-
      When the constraints are inconsistent the solver returns primal-infeasible with a Farkas certificate (y, z) in
      y()/z() that check_farkas() accepts (Cᵀy + z = 0, negative bound sum, no multiplier on an absent bound); a
      feasible problem is never reported infeasible.
    source: issue 2 §3; Goldfarb & Idnani 1983 (a constraint that can be neither added nor made room for)
    verification: >-
      test — qp_solver_unit (x ≥ 1 with x ≤ 0; contradictory dependent equalities); qp_solver_properties builds
      infeasible problems from positive row combinations and feasible ones around a known point
    tests: [qp_solver_unit, qp_solver_properties, qp_certificate_unit]
  - id: SW-QP-004
    statement: >-
      When H has an eigenvalue below −nonconvex_tolerance·‖H‖₂ the solver returns non-convex with that smallest
      eigenvalue in Result::min_eigenvalue and in the message; round-off-sized negative eigenvalues are tolerated.
    source: issue 2 §3 (non-convex detection with the offending value)
    verification: test — qp_solver_unit and qp_solver_bad_input check status, the eigenvalue to 1e-12 and the message
    tests: [qp_solver_unit, qp_solver_bad_input]
  - id: SW-QP-005
    statement: >-
      Positive semidefinite H (no Cholesky factor) is solved by proximal-point outer iterations on H + ρI with a
      polish on the settled active set using the true H; Result::outer_iterations reports the outer iterations.
    source: issue 2 §3; Maros–Mészáros README (many problems only semidefinite, e.g. QAFIRO rank 3 of 32)
    verification: >-
      test — qp_solver_unit (semidefinite problem, an LP with H = 0) checks the hand-computed optimum and KKT ≤ 1e-9;
      analysis — all 28 Maros–Mészáros problems solved to KKT ≤ 1e-9 by the conformance run
    tests: [qp_solver_unit]
  - id: SW-QP-006
    statement: >-
      An objective unbounded below (semidefinite H only) gives status unbounded with a ray d in direction() that
      check_unbounded_ray() accepts (H d = 0, gᵀd < 0, d in the recession cone of the constraints).
    source: issue 2 §3
    verification: test — qp_solver_unit checks the ray with check_unbounded_ray; qp_certificate_unit checks the check
    tests: [qp_solver_unit, qp_certificate_unit]
  - id: SW-QP-007
    statement: >-
      solve(p, true) starts from the previous solve's active set (or the one given to set_active_set(), entries out
      of range ignored) and returns the same answer as a cold start, still certified: on strictly convex problems the
      same x up to round-off (≤ 1e-9 relative on the random property problems; 3.4e-9 on the GRF set, whose H has
      condition ≈ 1e7).
    source: issue 2 §3 (warm start along 1 kHz GRF sequences); ANCHORS.md (active set changes on 0.26 % of ticks)
    verification: >-
      test — qp_solver_properties solves sequences of perturbed problems warm and cold and compares x;
      qp_solver_unit seeds a right and a wrong active set
    tests: [qp_solver_properties, qp_solver_unit]
  - id: SW-QP-008
    statement: >-
      Solver::solve() is noexcept and performs no heap allocation on any path (cold, warm, semidefinite, infeasible,
      unbounded, non-convex, invalid input) for every instantiation: all buffers are sized in the constructor.
    source: issue 2 §3; real-time rule of the control tick (common rules — never allocate on a real-time path)
    verification: >-
      test — qp_solver_no_alloc wraps each solve in AllocationGuard (operator new everywhere, malloc where interposed,
      Eigen's no-malloc check) and requires zero counts; inspection — solve() is declared noexcept
    tests: [qp_solver_no_alloc]
  - id: SW-QP-009
    statement: >-
      Invalid input returns invalid-input with a message naming the offending value and a finite x: NaN/Inf in H, g
      or C; NaN bounds or an infinite bound on the wrong side; lo > hi; xlo > xhi; n = 0, n > max_n, m > max_m or
      inconsistent sizes; an entry (or finite bound) above max_magnitude (1e100); H asymmetric beyond
      symmetry_tolerance·(1 + max|H|).
    source: issue 2 §3 (invalid input list and message examples)
    verification: test — qp_solver_bad_input checks status, message (regex) and finite x for each case
    tests: [qp_solver_bad_input]
  - id: SW-QP-010
    statement: >-
      Solver<12,20> (GrfSolver4, 4 feet in stance) and Solver<9,15> (GrfSolver3) use fixed-capacity Eigen storage
      and give the dynamic solver's answers; all three instantiations are compiled in solver.cpp.
    source: paper eq. 7-8 (3c forces, 5c rows for c stance feet); issue 2 §3
    verification: >-
      test — qp_solver_properties compares fixed-size and dynamic answers; qp_solver_unit and qp_solver_no_alloc
      exercise each instantiation
    tests: [qp_solver_properties, qp_solver_unit, qp_solver_no_alloc]
  - id: SW-QP-011
    statement: >-
      The answer is invariant under positive scaling of a row with its bounds (x unchanged; the scaled-back
      multipliers certify the original problem) and under permutation of rows and of variables (x permutes alike).
    source: rationale — the most-violated choice is normalised by the row norm and constraints are handled by index
    verification: test — qp_solver_properties (random problems, scale factors 1e-3 … 1e3, random permutations)
    tests: [qp_solver_properties]
  - id: SW-QP-012
    statement: >-
      kkt_residuals, check_farkas and check_unbounded_ray judge any candidate from the problem data alone, reject
      wrong answers (perturbed optimum, wrong-sign multipliers, non-certificates) and return +inf, never NaN, for
      non-finite input or wrong sizes; they neither allocate nor throw.
    source: issue 2 §3; jrl-qp kkt test (an independent certificate)
    verification: test — qp_certificate_unit with hand-computed values
    tests: [qp_certificate_unit]
  - id: SW-QP-013
    statement: >-
      A two-sided row is one constraint whose active side follows the violated bound, bounds on x are handled by
      index (never as dense rows), equalities enter first and are never dropped; active_set() reports each active
      constraint with its side (index k ≥ m for the bound on x[k − m]).
    source: issue 2 §3 (no splitting of two-sided rows; no dense unit rows)
    verification: >-
      test — qp_solver_unit checks the active side of a two-sided row at each side and of a bound; inspection of
      src/qp/active_set.hpp
    tests: [qp_solver_unit]
  - id: SW-QP-014
    statement: >-
      The Solver constructor validates max_n ≥ 1, 0 ≤ max_m, the compile-time capacities of fixed instantiations and
      the settings, throwing std::invalid_argument whose message names the offending value.
    source: common rules (configuration-time code validates and throws)
    verification: test — qp_solver_unit
    tests: [qp_solver_unit]
  - id: SW-QP-015
    statement: >-
      The active-set iterations per solve are limited by Settings::max_iterations, or automatically by
      50·(n + m) + 1000 when it is 0; reaching the limit gives max-iterations with a finite last iterate.
    source: issue 2 §3 (max iterations, generous automatic limit)
    verification: test — qp_solver_unit (limit 1 on a problem needing 3 additions; the automatic limit solves it)
    tests: [qp_solver_unit]

  # Requirements drafted by helper "cli": the .qp file I/O, the `steepwalk` program (qp solve / qp bench), the QP
  # conformance suite and the install package. IDs SW-QP-050..079 and SW-BUILD-001..009.
  - id: SW-QP-050
    statement: >-
      read_qp_file/read_qp_stream read the `.qp` format of shared/qp/FORMAT.md (white-space separated tokens, `#`
      comments to end of line, keys in the documented order, C/lo/hi omitted when m = 0, optional c0, fstar, xstar
      and `seq K step T`, inf/-inf bounds) and reject every malformed input (unknown, missing or out-of-order key,
      wrong count of numbers, non-number, NaN, inf outside lo/hi/xlo/xhi, n <= 0, m < 0, missing `end`, empty file)
      with a ParseError whose what() is "FILE:LINE: expected <what>, got '<token>'" (or "got end of file"); a
      corrupt size cannot make the reader allocate more than the input could fill.
    source: >-
      shared/qp/FORMAT.md; configuration-time input validation rule (docs/architecture.md, STYLE.md "Contracts that speak")
    verification: >-
      test — qp_file_unit checks the exact message, file and line of 36 malformed inputs, comments, inf bounds, m = 0 and seq lines
    tests: [qp_file_unit]
  - id: SW-QP-051
    statement: >-
      write_qp_stream writes every number with %.17g, so that reading back what it wrote reproduces every problem
      bit for bit (including -0.0, subnormals, ±inf bounds, the largest doubles, fstar, xstar and seq/step); it throws
      std::invalid_argument for a problem it cannot represent (empty name or one with white space or '#', inconsistent
      sizes, seq without step).
    source: >-
      FORMAT.md ("Numbers are written with 17 significant digits"); exact round trip needed for reproducible test data
    verification: >-
      test — qp_file_unit: hand-made awkward problems, a RapidCheck property over random problems (fixed seed), and a full rewrite of the GRF and Maros–Mészáros files compared bit for bit
    tests: [qp_file_unit]
  - id: SW-QP-052
    statement: >-
      Reading the shared problem sets gives their documented contents: grf-groove-dev.qp holds 2 500 problems
      (1 674 with n = 12, m = 20 and 826 with n = 9, m = 15), all with fstar and xstar, 2 000 of them in 40 sequences in
      tick order; maros-meszaros/ holds 28 files of one problem each with the n and m of its README. Reading the
      11 MB GRF file takes under 1 s in a Release build.
    source: >-
      shared/qp/ANCHORS.md, shared/qp/maros-meszaros/README.md; brief (parse speed)
    verification: >-
      test — qp_file_unit counts problems, sizes and sequences and times the GRF read (Release only; about 0.1 s measured)
    tests: [qp_file_unit]
  - id: SW-QP-053
    statement: >-
      `steepwalk qp solve FILE.qp` prints, for each problem in file order, one JSON object per line with name,
      status (status_name), objective (½xᵀHx + gᵀx + c0), kkt (Result::kkt.max()), stationarity, primal, dual_sign,
      complementarity, iterations, outer_iterations, active, warm_started, solve_ns (steady_clock around the solve
      call), n, m, and, when the file gives references, obj_err = |f − f(xstar)|/(1 + |f(xstar)|) (f(xstar) by the
      same objective function), x_err = ‖x − xstar‖∞/(1 + ‖xstar‖∞) and fstar_err = |f − fstar|/(1 + |fstar|), and the
      answer x (%.17g); only this checking step reads fstar/xstar. A summary (counts by status, worst kkt/obj_err/fstar_err/x_err) goes to
      stderr.
    source: >-
      brief for the CLI (issue 2 evidence); ANCHORS.md accuracy measures
    verification: >-
      test — the conformance checker requires every field with its JSON type, the problem count and order of the file, and n/m as the file states them; it re-reads each file with its own parser and recomputes objective and x_err from the printed x, which must agree with the printed figures
    tests: [qp_conformance_grf_cold, qp_conformance_grf_warm, qp_conformance_maros_meszaros_cold, qp_conformance_maros_meszaros_warm]
  - id: SW-QP-054
    statement: >-
      With --warm, `qp solve` reuses one solver for the whole file (DenseSolver sized for the largest n and m in the
      file by default; with --solver fixed, Solver<9, 15> or Solver<12, 20>, whichever is the smallest that holds the
      problem) and starts each problem from the previous problem's active set (solve(view, true)); every problem
      after the first that a solver sees reports warm_started, none does in cold mode, and the warm answers meet the
      same tolerances as the cold ones.
    source: >-
      brief (warm mode); ANCHORS.md (warm starts along the 1 kHz sequences)
    verification: >-
      test — the warm conformance runs (dense and fixed) check warm_started and the tolerances of SW-QP-058/059
    tests: [qp_conformance_grf_warm, qp_conformance_maros_meszaros_warm, qp_conformance_grf_fixed_warm, qp_conformance_grf_cold, qp_conformance_maros_meszaros_cold]
  - id: SW-QP-055
    statement: >-
      A bad command line (no or unknown command or subcommand, missing or extra FILE, unknown option, option without
      its value, --reps/--filter-n not a positive integer, bad --solver) prints the usage on stderr, nothing on
      stdout, and exits 2; a malformed .qp file prints the ParseError message (FILE:LINE: ...) and exits 1, as does an
      unreadable file (message names the path); --help and --version exit 0.
    source: >-
      brief (CLI exit codes)
    verification: >-
      test — cli_usage runs 16 bad command lines, --help/--version, a malformed file for solve and bench, a missing file and an empty --filter-n selection
    tests: [cli_usage]
  - id: SW-QP-056
    statement: >-
      `steepwalk qp bench FILE.qp [--warm] [--reps R] [--filter-n N] [--solver dense|fixed] [--no-timing]` parses
      once, sweeps the selected problems R times (default 100) in file order with one solver (warm: active set
      carried from problem to problem), times each solve with steady_clock into a preallocated array, and prints
      one JSON line with solves (= R × problems), failures (solves not solved), median_ns and p99_ns (nearest rank),
      mean/min/max, and the same per class (n, m, group), group being cold, warm (a tick continuing the previous
      problem's sequence: same seq, step + 1) or warm-other.
    source: >-
      brief (bench); ANCHORS.md (per size class, cold/warm figures)
    verification: >-
      test — cli_bench checks counts against the file read independently, class partition and sums, median ≤ p99, zero failures, for cold, warm+filter, warm+fixed and untimed runs
    tests: [cli_bench]
  - id: SW-QP-057
    statement: >-
      The bench sweep loop, and nothing else, is bracketed for callgrind (CALLGRIND_START_INSTRUMENTATION +
      CALLGRIND_TOGGLE_COLLECT, and the reverse), so that scripts/callgrind-qp (valgrind --tool=callgrind
      --collect-atstart=no --instr-atstart=no, bench run with --no-timing) reports instructions per solve =
      total ÷ (R × problems), independent of R.
    source: >-
      brief (instruction counts for docs/performance.md); ANCHORS.md measures instructions per solve
    verification: >-
      test — cli_callgrind runs the script with R = 1 and R = 3 on the 9×15 GRF problems and requires the per-solve counts to agree within 1 % (measured 1.6e-5) and to exceed 3 000 (collection on)
    tests: [cli_callgrind]
  - id: SW-QP-058
    statement: >-
      Every one of the 2 500 problems of shared/qp/grf-groove-dev.qp is solved by `steepwalk qp solve`, cold and warm:
      status solved, kkt ≤ 1e-9, obj_err ≤ 1e-7 and x_err ≤ 1e-6 against the file's reference (unique for every GRF
      problem).
    source: >-
      issue 2 accuracy requirement; ANCHORS.md (references checked to KKT ≤ 1e-9; objective comparable to ~1e-9 relative because c0 ≈ 7e6 cancels)
    verification: >-
      test — conformance checker over the JSON of the CLI, one failure line per problem naming it; it also recomputes obj_err, x_err and the primal violation (≤ 1e-9) in Python from the file and the printed x (independent of the C++ certificate)
    tests: [qp_conformance_grf_cold, qp_conformance_grf_warm, qp_conformance_grf_fixed_warm]
  - id: SW-QP-059
    statement: >-
      Each of the 28 Maros–Mészáros problems of shared/qp/maros-meszaros/ is solved by `steepwalk qp solve`, cold and
      warm: status solved, kkt ≤ 1e-9, obj_err ≤ 1e-7, and x_err ≤ 1e-6 except for DUALC8, QAFIRO and QADLITTL, whose
      optimal point is not proven unique (README), where only the objective is compared.
    source: >-
      issue 2 accuracy requirement; shared/qp/maros-meszaros/README.md
    verification: >-
      test — conformance checker over the 28 files, one failure line per problem naming file and problem, with the same independent recomputation as SW-QP-058
    tests: [qp_conformance_maros_meszaros_cold, qp_conformance_maros_meszaros_warm]
  - id: SW-BUILD-001
    statement: >-
      `cmake --install` produces a relocatable CMake package: a separate project configured with
      -DCMAKE_PREFIX_PATH=<prefix> finds it with find_package(steepwalk CONFIG REQUIRED), links steepwalk::qp, builds
      and solves a QP correctly, and does so again after the prefix has been copied elsewhere and the original
      deleted; no installed package file names the install prefix or the build tree.
    source: >-
      brief (install-tree consumer test); cmake/SteepwalkInstall.cmake
    verification: >-
      test — install_consumer (Release builds only) runs tests/install/run_install_test.cmake
    tests: [install_consumer]
  - id: SW-BUILD-002
    statement: >-
      The install tree contains the `steepwalk` program (bin/steepwalk, CMake target steepwalk_cli; the name
      steepwalk::steepwalk stays free for the C ABI library), which runs from a moved prefix.
    source: >-
      brief (CLI install)
    verification: >-
      test — install_consumer runs the moved bin/steepwalk --version and qp solve on a small file
    tests: [install_consumer]

  # Requirements of steepwalk::model (HyQ model), drafted by helper "model" for the merge into spec/requirements.yaml.
  # Reference data: shared/hyq/hyq_model.yaml (source keys S1, S2, D: PROVENANCE.md). Tests read it at run time.
  - id: SW-MODEL-030
    statement: >-
      model::rotation_vector(R) is the log map of a rotation (axis·angle, angle in [0, π]; the e(·) of eq. 4, shared
      by the controller's orientation error and the estimator's rolling feet): within 1e-12 rad of Eigen::AngleAxisd
      at every angle below π − 1e-6 and the same rotation beyond; the identity gives exactly zero.
    source: "paper eq. 4; issue 12 §3 (four AngleAxis conversions per tick in the estimator)"
    verification: "test: model_kinematics rotation_vector_is_the_log_map_at_every_angle (RapidCheck, angles dense near 0, 0.05 rad, π/2 and π), rotation_vector_of_the_identity_is_zero; control_wbc rotation_vector_is_the_inverse_of_angle_axis"
    tests: [model_kinematics, control_wbc]
  - id: SW-MODEL-020
    statement: >-
      HyqModel is immutable: no query changes it (no memo, no mutable member), so one instance is shared by const
      reference between modules and threads. HyqModel::leg_kinematics() / kinematics() compute a leg's (the
      robot's) frames, foot centre and Jacobian, gravity torques and CoM once; the queries on a LegKinematics
      (contact point, contact Jacobian, gravity torques, CoM) and the q-based queries return the same numbers bit for
      bit. sigma_min_at_least(J, s) decides σ_min(J) ≥ s with a 3×3 Cholesky test instead of an eigen-solve, in
      agreement with jacobian_sigma_min away from the boundary.
    source: >-
      STYLE.md "immutable model, preallocated workspace"; the memo of the last leg frames made the model unsafe to
      share and every module copied it
    verification: >-
      test — model_kinematics shared_kinematics_equal_the_q_based_queries_bit_for_bit (random q and orientation;
      the CoM also against an independent sum over body_poses) and sigma_min_at_least_agrees_with_the_smallest_
      singular_value (random configurations and thresholds, NaN, a rank-deficient J)
    tests: [model_kinematics]
  - id: SW-MODEL-001
    statement: >-
      HyqModel computes the pose in the base frame B of every body (trunk, and per leg hipassembly, upperleg,
      lowerleg), the foot sphere centre and the contact point (centre − r·n for a unit surface normal n) by composing
      the URDF joint transforms (origin xyz, rpy with R = Rz(yaw) Ry(pitch) Rx(roll), rotation about the joint's local
      axis), with the URDF leg order, joint signs and zeros.
    source: >-
      S1 hyq-description URDF (leg.urdf.xacro, hyq.urdf.xacro); hyq_model.yaml kinematics.urdf_joints; paper Sec. 2
      (contact points of eq. 9) and Sec. 3.3 (foot placement).
    verification: >-
      test: feet at q = 0 match foot_in_base_at_q0 (1e-12 m) and at standing.default_pose match foot_centres_in_base
      to the printed digits (5e-6 m); body poses agree with the leg functions and are proper rotations over random q;
      left/right and front/hind mirror identities; rpy convention against Eigen's AngleAxis.
    tests: [model_reference, model_kinematics]
  - id: SW-MODEL-002
    statement: >-
      foot_jacobian returns ∂(foot centre in B)/∂q_leg (3×3) of each leg, exact to the finite-difference error.
    source: Paper Sec. 4.1 (f_i ≈ −J_i⁻ᵀ τ_leg), Sec. 5.3 (τ = −S J_cᵀ f).
    verification: >-
      test (property): over random legs and q within the joint limits the Jacobian equals central differences
      (h = 1e-6) to 1e-7 m/rad.
    tests: [model_kinematics]
  - id: SW-MODEL-003
    statement: >-
      inverse_kinematics solves the foot centre position in B in closed form with the URDF knee configuration (HAA
      and KFE branches nearest the middle of their ranges: front knees backward, hind knees forward, "><"); it returns
      kOk within the joint limits, kOutsideJointLimits (solution still written) when the closed-form solution violates
      a limit, kUnreachable (output untouched) outside the workspace, kInvalidInput (output untouched) for a
      non-finite target.
    source: >-
      hyq_model.yaml kinematics.base_aligned_at_zero (HAA axis ∓x of B, HFE ∥ KFE); S2 p.4 joint-angle
      definitions; paper Sec. 3.3 (swing foot trajectory tracked in joint space).
    verification: >-
      test (property): IK∘FK = identity to 1e-8 rad within the limits; FK∘IK reaches every target generated by FK
      over the full HFE/KFE circle to 1e-9 m with the status matching within_joint_limits; targets beyond
      |upper|+|lower| or closer than ||upper|−|lower|| to the HFE origin are kUnreachable; NaN/inf → kInvalidInput;
      default-pose feet give the default pose with the "><" knees.
    tests: [model_kinematics]
  - id: SW-MODEL-004
    statement: >-
      The joint position limits are the URDF's (HAA [−70°, 25°] on every leg; HFE [−50°, 70°] front, [−70°, 50°]
      hind; KFE [−140°, −20°] front, [20°, 140°] hind); within_joint_limits is inclusive and false for NaN.
    source: S1 common.xacro (sign reference RH leg) with leg.urdf.xacro's knee_bent_backward mirror; S2 p.4.
    verification: >-
      test: limits equal hyq_model.yaml joint_limits.position; boundaries inclusive, one ulp outside and NaN
      rejected per joint.
    tests: [model_reference, model_kinematics]
  - id: SW-MODEL-005
    statement: >-
      The model carries the URDF inertial parameters of the 13 bodies (mass, CoM and inertia about the CoM in the
      URDF link frame, with the leg reflections applied); total mass 84.756 kg.
    source: S1 common.xacro inertial values with leg.urdf.xacro reflections; hyq_model.yaml inertia_urdf_link_frames,
      robot.mass_total_model; cross-check inertia_base_aligned_frames (D).
    verification: >-
      test: every mass, CoM and inertia equals the reference (1e-15); rotated into B axes at q = 0 they equal the
      base-aligned block; total mass equals mass_total_model.
    tests: [model_reference]
  - id: SW-MODEL-006
    statement: >-
      com(q) returns the whole-robot centre of mass in B and composite_inertia(q) the locked rotational inertia about
      it in B axes (body inertias rotated plus the parallel-axis terms).
    source: Paper eq. 1-2 (x_com, centroidal inertia I_G); hyq_model.yaml whole_body_derived (D, MuJoCo 2.2.2).
    verification: >-
      test: at the default pose and at q = 0 the CoM matches to 5e-6 m and the inertia to 5e-5 kg m² (the printed
      digits of whole_body_derived).
    tests: [model_reference]
  - id: SW-MODEL-007
    statement: >-
      leg_gravity_torques(leg, q_leg, g_B) returns ∂V_leg/∂q_leg, the joint torques that hold the leg's three links
      still against gravity g_B, for any gravity direction in B.
    source: Paper Sec. 4.1 (foot force estimate f_i ≈ −J_i⁻ᵀ τ_leg, refined by removing the leg's own weight).
    verification: >-
      test (property): equals central differences of the leg potential energy computed independently from the body
      poses, random q and random gravity direction, to 1e-7 N m.
    tests: [model_dynamics]
  - id: SW-MODEL-008
    statement: >-
      contact_jacobian(leg, q, R_WB, n_W) returns the 3×18 floating-base Jacobian, for ν = [v_B (W); ω (W); q̇], of the
      lower-leg point at the foot contact (foot centre − r·n_W): J ν is that point's world velocity and Jᵀ f maps a
      ground force to generalised forces.
    source: Paper eq. 9 (τ_ff = −S J_cᵀ f), eq. 13 (N_c from J_c = [J_B J_q]), Sec. 5.3.
    verification: >-
      test (property): every column equals central differences of the world position of that material point under
      base translation, base rotation about world axes and each joint, random poses/normals, to 1e-7.
    tests: [model_dynamics]
  - id: SW-MODEL-009
    statement: >-
      generalized_gravity(q, R_WB, g_W) returns the 18-vector g of M ν̇ + c + g = Sᵀτ + J_cᵀ f: the gradient of the
      potential energy with respect to base translation (W), base rotation (W) and the 12 joints (S = [0 I]).
    source: Paper eq. 13 (floating-base gravity compensation).
    verification: >-
      test (property): equals central differences of the whole-robot potential energy (computed independently) to
      1e-6 for random joints, base orientation and gravity; base rows equal −M g.
    tests: [model_dynamics]
  - id: SW-MODEL-010
    statement: >-
      torque_limits returns symmetric positive joint torque bounds; the default model (kUrdfConstant) is the URDF
      effort, 150 N m on every joint.
    source: S1 common.xacro haa_limit = hfe_limit = kfe_limit = 150.
    verification: >-
      test: default parameters give 150 N m everywhere in the joint range, also via the explicit overload.
    tests: [model_torque_limits]
  - id: SW-MODEL-011
    statement: >-
      The lever model (kLeverArm) bounds HFE and KFE by F_max·l(θ) with the S2 lever arm l (θ = q on hind legs, −q on
      front legs) and keeps HAA at the URDF effort; F_max = cylinder_force_max_N = 3333 N is an ASSUMPTION
      (150 N m / 0.045 m), not a source value.
    source: S2 p.7 lever geometry and formulas; paper Sec. 4.2.3 and 5.3 (angle-dependent HFE/KFE limit); hyq_model.yaml
      actuation.torque_limit_model (cylinder_force_limit not found).
    verification: >-
      test: lever arms match lever_arm_table and at_default_pose to the printed 5 digits; maximum b = 0.045 at
      θ1 = −14.3°, θ2 = 84.0°; selection by parameter and overload; front/hind and left/right mirror; range ≈ 75..150 N m.
    tests: [model_torque_limits]
  - id: SW-MODEL-012
    statement: >-
      jacobian_sigma_min returns the smallest singular value of the foot Jacobian, which vanishes at a stretched knee
      and is positive at the stand, for the swing-leg singularity guard.
    source: Paper Sec. 3.3 ("the lowest singular value of the foot Jacobian matrix is monitored").
    verification: >-
      test: ≤ 1e-8 at a straight knee, > 0.05 m/rad at the default pose, decreasing as the knee straightens; property:
      ‖J v‖ ≥ σ_min for unit v, σ_min³ ≤ |det J|, attained by the smallest eigenvector of JᵀJ.
    tests: [model_kinematics]
  - id: SW-MODEL-013
    statement: >-
      HyqModel's constructor validates ModelParameters (finite numbers; positive masses; symmetric positive definite
      inertias satisfying the triangle inequality; unit axes; lower < upper limits within [−π, π]; default pose within
      the limits; positive efforts, velocities, lever geometry and F_max; known torque model; the planar leg structure
      the closed-form IK needs) and throws std::invalid_argument whose message names the key and the value.
    source: >-
      Rationale: configuration-time contracts that speak (shared/STYLE.md); the controller and simulator trust a
      constructed model.
    verification: >-
      test: 29 corrupted parameter sets are each rejected with a message containing the key and value.
    tests: [model_parameters]
  - id: SW-MODEL-014
    statement: >-
      Every HyqModel query (poses, FK, contact point, Jacobians, σ_min, IK, limits, CoM, composite inertia, gravity
      vectors, torque limits, lever arms) is noexcept and allocates no memory.
    source: >-
      Rationale: they run in the 1 kHz control tick (paper Sec. 4.2.1: low-level loop at 1 kHz).
    verification: >-
      test: static_assert(noexcept) on each; AllocationGuard counts zero new/delete (and malloc/free where interposed)
      over calls of all of them, with Eigen's no-malloc check on; the guard itself is shown to count an allocation.
    tests: [model_allocation]
  - id: SW-MODEL-015
    statement: >-
      ModelParameters::hyq() holds the sourced HyQ numbers (S1 URDF joint frames, inertias, limits, damping, foot
      radius 0.02175 m, S1 yarf default pose, S2 lever geometry), each block commented with its source key; the module
      reads no files at run time.
    source: hyq_model.yaml and PROVENANCE.md (S1 @ f95d651, S2 V4.0).
    verification: >-
      test: joint origins, axes, foot joints, hip positions, inertias, limits, efforts, damping, friction, foot radius
      and default pose equal the expanded values of hyq_model.yaml; inspection: source comments in
      src/model/hyq_parameters.cpp.
    tests: [model_reference]

  # Requirements drafted by helper "cgal": exact-arithmetic cross-check of the QP solver against CGAL's exact
  # rational QP solver (verification/qp/). IDs SW-VER-001..019.
  - id: SW-VER-001
    statement: >-
      On random strictly convex problems with small integer or dyadic data (n = 2..6, m = 0..8; H = MᵀM + D with
      integer M and positive integer diagonal D; integer C rows, some scaled by 2^-k; one-sided, two-sided, equality
      and unconstrained rows; variable bounds sometimes; built around an integer feasible point, with some problems
      infeasible by construction and some rows not anchored at that point), DenseSolver agrees with CGAL's exact QP
      solver (CGAL::Gmpq): CGAL optimal ⇔ kSolved with |f − f*| ≤ 1e-9·max(1, |f*|) and ‖x − x*‖∞ ≤ 1e-9·(1 + ‖x*‖∞);
      CGAL infeasible ⇔ kPrimalInfeasible with a Farkas certificate (y, z) that check_farkas accepts. Where the exact
      solution shows the active set is unique (every tight inequality has a nonzero exact multiplier and the active
      normals are linearly independent, decided in exact arithmetic), active_set() equals the exact active set
      (indices and sides), active_count equals its size, and (y, z) agree with the exact multipliers to
      1e-6·(1 + ‖(y*, z*)‖∞). As a check of the checker, check_farkas accepts CGAL's exact Farkas certificate of
      every infeasible problem.
    source: >-
      issue 2 §3 (independent exact oracle for the QP solver); STYLE.md "Oracles beat examples" (CGAL's exact QP
      as a second oracle)
    verification: >-
      test — verification_qp_cgal_exact, RapidCheck property qp_cgal/agrees_with_exact_rational_solver (seed
      20261214, 2000 cases); the case qp_cgal/coverage_summary prints how many cases were optimal/infeasible and on
      how many the active set was compared, and fails if no problem was infeasible by construction or the active
      set was compared on fewer than half of the optimal ones
    tests: [verification_qp_cgal_exact]
  - id: SW-VER-002
    statement: >-
      Warm starts give the cold-start answer: on every problem of SW-VER-001, a second solve warm-started from the
      cold solve's own active set, and a third warm-started from a random seed set through set_active_set()
      (random constraints with existing sides, some of them inconsistent with the optimum or dependent, plus
      indices beyond m + n), meet the same agreement with CGAL's exact answer as the cold solve.
    source: >-
      solver.hpp (Solver::solve: "With warm_start, start from the active set of the previous solve (or the one
      given to set_active_set()); the answer equals a cold start's"; set_active_set: out-of-range entries are
      ignored)
    verification: >-
      test — verification_qp_cgal_exact, same property as SW-VER-001 (three solves per generated problem)
    tests: [verification_qp_cgal_exact]
  - id: SW-VER-003
    statement: >-
      On every Maros–Mészáros problem of shared/qp/maros-meszaros with n ≤ 100 and m ≤ 600 (27 of the 28; KSIP is
      left out for CGAL's run time), DenseSolver returns kSolved with an objective (without c0) within
      1e-7·max(1, |f*|) of CGAL's exact optimum of the same double data.
    source: >-
      issue 2 §3; brief of helper "cgal" (Maros–Mészáros data are decimal, not rational-exact, so only the
      objective is compared, at 1e-7); shared/qp/maros-meszaros/README.md
    verification: >-
      test — verification_qp_cgal_exact, case qp_cgal/maros_meszaros_small_objective (prints each problem's exact
      and computed objective; fails if fewer than 20 problems were compared)
    tests: [verification_qp_cgal_exact]
  - id: SW-VER-010
    statement: >-
      The support geometry the walk decides with (include/steepwalk/gait/support_geometry.hpp: projection on the plane
      orthogonal to gravity, orientation, the largest edge, strict point-in-polygon, the signed distance to the nearest
      edge, margin ≥ d) is one text compiled on double in the core and on CGAL's exact number types in verification/.
      On random and near-degenerate stances (nearly collinear feet, coordinates up to 1e8 m and triangles down to
      1e-8 m, feet at different heights on 30–65° groove walls) the double margin is within ε(p) = γ₁₀·max_i |p − v_i|
      of the exact one (so inside/outside agree whenever the exact margin exceeds ε), the exact sqrt-free predicates
      agree with the exact margin, the largest edge is the exact one unless the candidates are within γ₄ relative,
      and the core's SupportRegion::inside_margin on projected regions obeys the same bound.
    source: "issue 14 §2 (exact geometry with CGAL, written once, templated on the scalar); paper Sec. 3.1"
    verification: >-
      test: verification_support_geometry_exact (RapidCheck, seed and case count printed; the bound's derivation in
      the test's header; the largest observed error as a fraction of the bound printed and ≤ 1)
    tests: [verification_support_geometry_exact]
  - id: SW-VER-011
    statement: >-
      The CoM target of Fig. 10 (distance d from the midpoint of the support triangle's largest edge, towards the
      opposite foot) computed on double is within ε_t = γ₁₀·(‖a‖ + ‖b‖ + d) per coordinate of the exact target (exact
      real algebraic arithmetic), and its exact distance from the largest edge's line is d within 2ε_t.
    source: "issue 14 §2; paper Sec. 3.1, Fig. 10"
    verification: "test: verification_support_geometry_exact the_com_target_is_the_exact_one_within_the_rounding_bound"
    tests: [verification_support_geometry_exact]
  - id: SW-VER-012
    statement: >-
      Every move-CoM target of the acceptance walks (their plans.csv) is rechecked with exact arithmetic: the projected
      stance triangle is not degenerate, the target is strictly inside it and inside its support region, each with at
      least the margin the planner claims up to the double margin's rounding bound ε (SW-VER-010).
    source: "issue 14 §2"
    verification: >-
      test: verification_acceptance_exact every_move_com_target_is_inside_with_its_claimed_margin (runs after the
      acceptance walks, ctest fixture acceptance_logs; prints per walk the targets and the smallest claimed margins)
    tests: [verification_acceptance_exact]
  - id: SW-VER-013
    statement: >-
      Every certified force of the acceptance walks (their grf.bin) is rechecked exactly on the logged numbers: each
      friction-pyramid and normal-force row holds within its certificate's tolerance (violation ≤ kkt_tolerance ·
      (1 + max(‖f‖∞, (|C||f|)_k))), and the forces that hold every row with no tolerance are counted. Each comparison
      is decided by a double evaluation with a rigorous rounding bound, or in rationals (CGAL::Gmpq) when that bound
      does not decide it.
    source: "issue 14 §2"
    verification: >-
      test: verification_acceptance_exact every_certified_force_is_inside_its_pyramid_and_bounds (prints per walk the
      forces checked, strictly inside, within the tolerance only, the worst violation as a fraction of the tolerance,
      and the comparisons decided in rationals)
    tests: [verification_acceptance_exact]
  - id: SW-VER-020
    statement: >-
      Every planned swing of the acceptance walks (swings.csv: the swing leg's joint references at the true base pose
      every 5 ms) is checked with FCL's continuous collision against the terrain (the union of fcl::Halfspace solids):
      thigh and shin capsules never touch it until the planned foot reaches the terrain in the touchdown phase, the
      foot sphere not between the lift-off and pre-touchdown knots (0.2 … 0.8 t_sw); and in every logged configuration
      no leg's thigh or shin touches another leg's, and no shin the trunk box (the simulator's collision shapes). The
      baselines' falls and the single slope are reported, not judged. The checker finds a swing sunk 25 cm into the
      wall and a leg rolled under the trunk.
    source: "issue 14 §3 (FCL collision checks of the swing trajectories)"
    verification: >-
      test: verification_swing_collision acceptance_walk_swings_are_collision_free (after the walks: ctest fixture),
      the_checker_finds_planted_collisions
    tests: [verification_swing_collision]
  - id: SW-VER-021
    statement: >-
      Short walks (0.3 m, up to 55 s, torque limits off) over random grooves of 30–65° plan swings that satisfy the
      rules of SW-VER-020 (RapidCheck, the seed and case count printed).
    source: "issue 14 §3 (property-generated stances over random terrains)"
    verification: "test: verification_swing_collision swings_over_random_grooves_are_collision_free"
    tests: [verification_swing_collision]
  - id: SW-VER-022
    statement: >-
      A walk of 1.2 m over flat ground with a 5 cm box step across the path (harness TerrainKind::kBoxStep,
      `steepwalk groove --terrain box-step`), with the swing's approach height set to clear it (gait
      approach_height_m 0.08), plans swings that satisfy the rules of SW-VER-020 (the box an fcl::Box on the ground's
      half-space) and passes every criterion of the judge.
    source: "issue 14 §3 (a box step)"
    verification: "test: verification_swing_collision a_box_step_within_the_approach_height_is_collision_free"
    tests: [verification_swing_collision]
  - id: SW-VER-023
    limitation: true
    statement: >-
      Known limitation: the swing planner does not see obstacles. It plans the target at the lift-off height and keeps
      approach_height_m (default 3 cm) above it until the touchdown phase, so with the defaults the planned foot of a
      swing onto a 5 cm box step enters the step before the touchdown phase and the walk fails (a stance slips 7 cm,
      a shin touches the step's edge). Clearance adapted from a terrain estimate is future work; until then the
      configuration must give the clearance (SW-VER-022).
    source: "issue 14 §3 (if the planner can produce a colliding swing, fix the planner)"
    verification: >-
      test: verification_swing_collision a_box_step_higher_than_the_approach_height_is_hit_before_touchdown (the FCL
      finding and the failed walk asserted)
    tests: [verification_swing_collision]

  # Build structure (lead)
  - id: SW-BUILD-003
    statement: >-
      Module dependencies point one way: base (the contract idiom) depends on nothing of steepwalk and every module
      may use it; qp and model depend on nothing else of steepwalk; estimation and safety on model; control on model
      and qp; gait on control; the tick module composes them and the C ABI is marshalling over the tick; the simulator
      uses model only. No core module links CGAL, FCL, MuJoCo or the simulator; CGAL and FCL may be linked in
      verification/ alone.
    source: "issue 2 §1 (module graph); docs/architecture.md"
    verification: "test: tests/spec/check_module_graph.py over the link properties CMake configured (module_graph.txt)"
    tests: [build_module_graph]

  - id: SW-BASE-002
    statement: >-
      Every configuration section describes its keys once, by a visit_fields() function next to its struct
      (steepwalk/base/fields.hpp), with the YAML spelling of each key and of each enum value; the tick's loader, its
      writer and the documentation tables read that one description, so a key cannot be loadable and unwritten or
      written under another name.
    source: >-
      STYLE.md "one folder, one idea"; before, the controller's keys were a table of lambdas in control and the other
      sections a second table in the ABI, each section with its own error texts
    verification: >-
      test — tick_config loads a document with a key of every kind in every section, and checks that to_yaml()
      prints every key of every section and reads back to the same configuration, bit for bit
    tests: [tick_config]

  - id: SW-TICK-001
    statement: >-
      The 1 kHz tick is the core module steepwalk::tick (include/steepwalk/tick/tick.hpp), split as Pinocchio splits
      Model and Data: a TickModel holds the configuration validated once and the one HyqModel of the robot; a
      TickData built for it holds every module's state (the modules refer to the TickModel's configuration and
      model, none holds a copy); Status step(const TickModel&, const Sensors&, TickData&, Command&) noexcept runs
      safety, estimation, the static walk and the whole-body controller without allocating, throwing or reading a
      clock, and refuses a TickData of another TickModel (kInvalidArgument). A C++ host drives a walk through it
      directly; the C ABI is marshalling over it.
    source: >-
      STYLE.md "immutable model, preallocated workspace" (Pinocchio Model/Data, MuJoCo mjModel/mjData); the tick had
      lived inside the ABI's private class, so a C++ host had to go through a YAML file and the C types
    verification: >-
      test — tick_walk walks HyQ 2.5 m through the simulated 50° groove with TickModel, TickData and step() alone,
      judged from the simulator's ground truth (travel ≥ 2.45 m, slip ≤ 2 cm per stance, tilt < 20°, drop < 0.15 m,
      ≥ 99.9 % of ticks kOk) with zero allocations over the whole walk; abi_misuse runs the C ABI over the same tick
    tests: [tick_walk, abi_misuse]
  - id: SW-TICK-010
    statement: >-
      The defaults are the tested configuration: sw_create(NULL), sw_create_from_yaml("") and TickConfig{} give the
      controller that the acceptance walks prove (the torque limits as hard QP rows among them), and every
      acceptance walk creates its controller from the defaults plus only the options its scenario is about (the run
      writes nothing else into the configuration). The paper's configuration is the preset `paper` (the torque
      limits in the cost only, Table 1's swing PD without feed-forward, the paper's W), with a registered scenario
      that asserts what it does in the 50° groove: it walks the 2.5 m without a slip or a fall, but RH_HAA stays
      clamped at 150 N m for more than a second, the monitor's sustained-saturation rule degrades those ticks, and
      the run fails its ≥ 99.9 % SW_OK criterion and nothing else.
    source: >-
      the library's default had been torque limits in the cost only, while the acceptance suite ran with the torque
      rows: an integrator taking the defaults got a controller the suite had never proved
    verification: >-
      test — harness_stand the_torque_limit_mode_reaches_the_controller (the default run's configuration is empty);
      the acceptance walks (groove50 seeds, substeps, flat2, uphill15, normal-error-18, groove60-limits-off) pass
      with it; tick_walk walks the groove with TickModel's defaults; harness_accept_groove50-paper asserts the paper
      preset's failure and its cause (RH_HAA saturation > 1 s, no other joint clamped, degraded ticks = saturation
      ticks, every other criterion passes); tick_config checks the preset's values
    tests: [harness_stand, tick_walk, harness_accept_groove50-paper, harness_accept_groove50_seed1, tick_config]
  - id: SW-TICK-003
    statement: >-
      Each tick computes the kinematics of the measured configuration once, at its start, into TickData
      (model::RobotKinematics: every leg's link frames, joint axes, foot centre and foot Jacobian, the leg gravity
      torques for the IMU's gravity direction, the whole-robot CoM), and the state estimator and the whole-body
      controller read them instead of re-deriving the frames; a module given kinematics of another configuration
      recomputes its own and counts it (kinematics_mismatches).
    source: >-
      about 50 leg-kinematics calls per tick had re-derived the same frames (docs/performance.md); the model's memo of
      the last frames was mutable state in a model documented as immutable
    verification: >-
      test — tick_walk: over the whole 2.5 m groove walk neither the estimator nor the controller counted a
      mismatch (every tick's shared kinematics were theirs); model_kinematics: the shared kinematics equal the
      q-based queries bit for bit (SW-MODEL-020)
    tests: [tick_walk, model_kinematics]
  - id: SW-TICK-002
    statement: >-
      The tick's configuration is one YAML document: optional top-level keys preset (default | paper), variant and
      damping, and the sections controller, estimator, safety, gait, baseline and model; an empty document is the
      defaults. The preset is applied first, wherever it stands, and the sections change it. Errors throw
      std::invalid_argument naming the section and key as the file spells them and the value: "configuration:
      controller.mu = high is not a number", "configuration: controller.alpha = 0 is out of range; allowed: (0,
      inf)", an unknown key with the section's known keys, a key of another section with that section ("it is a key
      of the gait section (gait.t_swing_s)"), a duplicate key, a syntax error; a file's messages end with its path.
      TickConfig::to_yaml() writes every key, and from_yaml() reads it back to the same configuration.
    source: >-
      STYLE.md "contracts that speak"; configuration validated once, with a clear error; the gait's parameters
      belong to the gait's section
    verification: >-
      test — tick_config (every kind of key in every section, the preset, the file, unknown, moved and duplicate keys,
      wrong types, out-of-range values, each message compared in full, the writer's round trip, TickModel's
      validation); abi_misuse (the same through sw_create)
    tests: [tick_config, abi_misuse]

  - id: SW-BUILD-004
    statement: >-
      The module graph is checked on the sources too: every #include line of a module's headers and sources
      (include/steepwalk/<module>/, src/<module>/, sim/) names only headers of the modules its link line may name
      (SW-BUILD-003); only the C ABI, the simulator and the harness include the ABI's header steepwalk/steepwalk.h;
      no core module includes a CGAL, FCL or MuJoCo header. A violation fails build_module_graph with the file, the
      line and the rule.
    source: >-
      the link graph alone let a header dependency through (the safety monitor included steepwalk.h for the fault
      bits while linking only the model)
    verification: >-
      test — build_module_graph over the whole tree; build_module_graph_selftest: an invented tree with the ABI's
      header in safety, control including gait, CGAL in the core and a mutable model member is reported on each,
      and a clean tree is not
    tests: [build_module_graph, build_module_graph_selftest]
  - id: SW-ABI-030
    statement: >-
      The fault bits are one vocabulary, defined once in the plain-C header steepwalk/faults.h (plain C, no
      dependency), which steepwalk.h includes and which the safety monitor, the whole-body controller and the tick
      use directly; no core module includes steepwalk.h, and no module maps one set of bits onto another.
    source: "the safety module had included the C ABI's header for the bits; the ABI mapped the controller's own bits"
    verification: >-
      test — build_module_graph (no core module but the ABI includes steepwalk.h); abi_c_consumer compiles
      steepwalk.h, and with it faults.h, as C
    tests: [build_module_graph, abi_c_consumer]

  - id: SW-BASE-001
    statement: >-
      Every configuration-time check of the core uses one contract idiom (steepwalk/base/contract.hpp): a failed
      check throws std::invalid_argument "<who>: <key> = <value> is out of range; allowed: <range>" (or "<who>:
      <key> = <value> <what>"), naming the offending key as the configuration spells it (vector elements as key[i],
      matrix elements as key[r][c]), and every number in a message is the shortest decimal that reads back to the
      same double (std::to_chars: 0.6, 1e-09, 1e+06, nan, inf), never a fixed precision.
    source: >-
      STYLE.md "Contracts that speak"; the messages of the modules came in three number formats (17 digits printed
      0.6 as 0.59999999999999998, ostream's 6 digits, std::to_string printed 1e-9 as 0.000000)
    verification: >-
      test — base_contract checks the format (round trip included) and the message shapes; the configuration tests
      of each module check their messages with the shortest form (safety_config: "(2 * joint_limit_margin_rad =
      0.6, 3.141592653589793]", max_acc_m_s2 = 1e+05; estimation_contact: max_dt_s = 1e-04; model_parameters:
      trunk.inertia_com[2][1])
    tests: [base_contract, safety_config, estimation_contact, model_parameters, control_config]

  # Requirements of the whole-body controller core, steepwalk::control (helper "control"; issue 3 §1 and §5).
  - id: SW-CTRL-001
    statement: >-
      ControllerConfig holds every whole-body-controller parameter with the paper's Table 1 values as defaults
      (μ 0.5, K_pcom, K_dcom, K_pbase, K_dbase, K_sw 300, D_sw 6, S_w, W_τ, α 0.01, f_min 0, f_max 10·m) plus
      regularisation, pyramid, torque-row, stance PD, slew, fallback, residual-fault and rate settings; the static
      walk's Table 1 parameters (stepLoff, stepH, d, phase durations, h_d, gait RH RF LH LF) are gait::GaitConfig's.
      Its keys are described once by visit_fields() (SW-BASE-002) and loaded from YAML by the tick (SW-TICK-002);
      every key is documented in docs/configuration.md.
    source: "paper Table 1, Sec. 3, 5.3, 5.4; issue 3 §1 (configuration)"
    verification: >-
      test — control_config compares the defaults with Table 1; tick_config loads a document setting every kind of
      key of every section and checks that the writer prints every key
    tests: [control_config, tick_config]
  - id: SW-CTRL-002
    statement: >-
      The configuration is validated once; an unknown key, a wrong type, a syntax error or an out-of-range value throws
      std::invalid_argument whose message names the key, the value and the allowed range (the file too, when loaded
      from one). It is validated by ControllerConfig::validate(), which tick::TickModel calls once for the whole tick;
      the controller holds a reference to the validated configuration and does not validate it again.
    source: "issue 3 §1; house style (contracts that speak)"
    verification: >-
      test — control_config checks validate()'s messages field by field; tick_config the same through the YAML loader
      (unknown key, wrong types, syntax error, out-of-range values, each message checked)
    tests: [control_config, tick_config]
  - id: SW-CTRL-003
    statement: >-
      The desired wrench is b = [K_pcom e_x + K_dcom ė_x + m(ẍ^d − g_W); K_pbase e_R + K_dbase e_ω + I_G ω̇^d] with
      g_W = (0, 0, −9.81), e_R the rotation vector of R_d R_bᵀ, all errors, angular velocities and I_G in the world frame.
    source: "paper eq. 3–5 multiplied through by m and I_G (issue 3 §1)"
    verification: "test: each term against the formula; K_dcom,z = 0; rotation vector vs angle-axis incl. near 0 and π"
    tests: [control_wbc]
  - id: SW-CTRL-004
    statement: >-
      The centroidal map A of eq. 5 uses the contact points (foot sphere centre − r·n, in W) relative to the CoM, with
      the CoM offset in the base frame a parameter (default: the model's CoM at the stand pose).
    source: "paper eq. 5, Sec. 5.2; issue 3 §1"
    verification: "test: A's blocks against [p×] of independently computed contact points with a configured CoM offset; reported A f"
    tests: [control_wbc, control_grf_properties]
  - id: SW-CTRL-005
    statement: >-
      The GRF QP is eq. 6 with H = 2(AᵀS_wA + αW), g = −2AᵀS_w b over the stance feet (12 variables for 4 feet on
      GrfSolver4, 9 for 3 on GrfSolver3), rows per foot in the layout of shared/qp/grf-groove-dev.qp (t₁−μn, t₂−μn,
      −t₂−μn, −t₁−μn ≤ 0, then f_min ≤ nᵀf ≤ f_max; t₁ the walking direction projected on the surface, t₂ = n × t₁),
      per-leg bounds set per tick, warm-started tick to tick; the wrench residual ‖A f − b‖ is reported with every solve.
    source: "paper eq. 6–8, Sec. 3.2; issue 3 §1"
    verification: "test: built H, g and rows compared with the formulas on the groove scene; rows and bounds equal to those of 500 problems of grf-groove-dev.qp (3 and 4 feet) to 1e-12; residual recomputed from the forces; warm start gives the cold answer"
    tests: [control_groove, control_grf_properties]
  - id: SW-CTRL-006
    statement: >-
      Every certified force distribution lies inside each foot's friction pyramid and normal-force bounds to 1e-9 of
      the force scale, over random stance sets (3 or 4 feet), normals, μ, CoM offsets, desired accelerations,
      bounds, regularisations and pyramids.
    source: "paper eq. 7–8; issue 3 §5"
    verification: "test: RapidCheck property (fixed seed, 1000 cases)"
    tests: [control_grf_properties]
  - id: SW-CTRL-007
    statement: >-
      When the desired wrench is achievable inside the cones, the residual obeys ‖A f − b‖² ≤ α f*ᵀWf*/min S_w for any
      feasible f* with A f* = b, so the wrench is tracked exactly as α → 0.
    source: "paper eq. 6, Remark 3; issue 3 §5"
    verification: "test: RapidCheck property over α = 1e-2, 1e-5, 1e-8 against the bound; residual ≤ 1e-4 ‖b‖ at 1e-8"
    tests: [control_grf_properties]
  - id: SW-CTRL-008
    statement: >-
      The force distribution is equivariant: rotating the whole scene about the vertical axis (inertia and t₁ rotated
      with it) rotates the forces; mirroring left/right with a mirror-symmetric inertia mirrors them (legs swapped);
      scaling mass, inertia, bounds and gains by k scales them by k. The conditions are stated in the test.
    source: "issue 3 §5 (symmetries); house style (cross-algorithm identities)"
    verification: "test: three RapidCheck properties, agreement to 1e-8 of the force scale"
    tests: [control_grf_properties]
  - id: SW-CTRL-009
    statement: >-
      The regulariser is selectable: force norm (W = I), torque minimisation W = J_c Sᵀ W_τ S J_cᵀ (default), normal
      alignment W = blkdiag(T_i diag(K_t1, K_t2, 1) T_iᵀ); each produces what it claims.
    source: "paper Sec. 5.3, eq. 16"
    verification: "test: W = I builds the stated H; torque-min lowers ‖τ‖_{W_τ} (flat ground, strict) with the exact optimality inequality (flat and groove); eq. 16 lowers |f_t|/f_n"
    tests: [control_groove]
  - id: SW-CTRL-010
    statement: >-
      The pyramid is the paper's circumscribed one (μ) or, as an option, the inscribed one (μ/√2), whose forces lie
      inside the round friction cone.
    source: "paper eq. 8; issue 3 §1"
    verification: "test: groove scene and the cone property check |f_t| ≤ μ f_n for the inscribed pyramid"
    tests: [control_groove, control_grf_properties]
  - id: SW-CTRL-011
    statement: >-
      The joint-torque limits are hard QP rows |J_iᵀ f_i| ≤ torque_limit_row_fraction · τ_max(q) (on by default,
      the tested configuration SW-TICK-010; off in the paper's cost-only handling, preset paper); they are added
      lazily (a second, 8c-row solve warm-started from the 5c-row answer only when that answer violates a limit), so
      the option costs one torque check per tick unless a limit binds.
    source: "paper Sec. 5.3 (found too expensive there); issue 3 §1"
    verification: "test: non-binding limits use the fast path only; binding limits are respected by the certified answer"
    tests: [control_wbc]
  - id: SW-CTRL-012
    statement: >-
      Stance feed-forward torques are τ_ff = −J_iᵀ f_i (eq. 9) with J_i the Jacobian of the lowerleg point at the
      contact, f in W (rotated into B by the Jacobian's R_WB).
    source: "paper eq. 9"
    verification: "test: against central differences of the virtual work of f at the body-fixed contact point (model body poses only)"
    tests: [control_wbc]
  - id: SW-CTRL-013
    statement: >-
      Stance legs add a low-gain joint PD (configurable, defaults documented) around references computed in closed
      form from the desired base pose, p_B = R_dᵀ(p_W − x^d_com) + Bx_com, then IK, with rates from the corrected eq. 11,
      so that a world-fixed foot stays fixed under any desired base motion.
    source: "paper eq. 10, 11, Sec. 3.1; issue 3 §1"
    verification: "test: FK of the references returns the world-fixed foot (50 random base poses); rates vs finite differences"
    tests: [control_wbc]
  - id: SW-CTRL-014
    statement: "Swing legs get the joint impedance K_sw, D_sw around the caller's references plus the leg's own gravity torques."
    source: "paper Sec. 2.4, Table 1; issue 3 §1"
    verification: "test: τ_ff and τ_PD of a swing leg against the formula and the model's leg gravity torques"
    tests: [control_wbc]
  - id: SW-CTRL-015
    statement: >-
      The command is protected: slew-limited against the previous command (configurable rate) and clamped to the
      model's τ_max(q), with a saturation flag per joint and a fault bit.
    source: "issue 3 §1 (output protection)"
    verification: "test: a 600 N m demand clamps to 150 N m with flags; a reversed demand moves ≤ 5 N m per tick"
    tests: [control_wbc]
  - id: SW-CTRL-016
    statement: >-
      A QP that is not certified (infeasible, invalid, inaccurate, out of iterations) is a defined event: the tick
      applies the last certified forces re-projected onto the current cones and bounds (or b's force shared and
      projected when none exists), returns TickStatus::kDegraded with kFaultQpFallback, counts it, and after
      max_fallback_ticks consecutive fallbacks raises the latched halt flag.
    source: "issue 3 §1 (QP failure)"
    verification: "test: crossing bounds and an iteration cap of 1 injected; status, bits, counters, finite projected forces, halt latch and clear"
    tests: [control_wbc]
  - id: SW-CTRL-017
    statement: >-
      A wrench residual above wrench_residual_threshold·m·g for wrench_residual_ticks consecutive QP ticks raises
      kFaultWrenchResidual and degrades the tick, although the QP is certified.
    source: "paper Remark 4; issue 3 §1"
    verification: "test: all feet on one 50° slope with μ = 0.05 — certified QP, large residual, fault after the configured ticks"
    tests: [control_wbc]
  - id: SW-CTRL-018
    statement: >-
      The tick WholeBodyController::compute and GrfOptimizer::solve are noexcept and allocate nothing on every path
      (3 or 4 feet, fewer, stance changes, fallback, invalid input, torque rows, reduced WBC rate).
    source: "issue 3 §1 (real time); docs/architecture.md"
    verification: "test: AllocationGuard (operator new and malloc counted, Eigen's no-malloc check on) around repeated ticks"
    tests: [control_wbc, control_grf_properties]
  - id: SW-CTRL-019
    statement: >-
      The WBC runs at 1 kHz by default, optionally at a lower rate (the paper's 133 Hz) with the joint PD every tick;
      forces are held between updates and a stance change forces an update.
    source: "paper Sec. 4.2; issue 3 §1"
    verification: "test: 133 ± 1 QP updates in 1000 ticks, PD updated every tick, update on a stance change"
    tests: [control_wbc]
  - id: SW-CTRL-020
    statement: >-
      HyQ at the stand pose in the 50° groove with μ = 0.5: the QP is solved (certified), the forces sum to the weight
      within 1 %, lie inside the cones, and a perturbed base pose gets a restoring wrench.
    source: "paper Sec. 4.2 (groove experiment); issue 3 §1, §5"
    verification: "test: both pyramids, 200 ticks each; base displaced 1 cm along each axis"
    tests: [control_groove]
  - id: SW-CTRL-021
    statement: >-
      A tick input that is not finite, has a non-unit stance normal, μ ≤ 0, negative bounds or a non-rotation matrix is
      rejected: TickStatus::kInvalidInput, kFaultInvalidInput, damping-only finite torques, counted.
    source: "issue 3 §1, §3 (safety); house style (safety checks are behaviour)"
    verification: "test: six injected bad inputs, torques checked against −K_d,st q̇"
    tests: [control_wbc]

  - id: SW-CTRL-030
    statement: >-
      Baseline (3) of Sec. 4.2.4 computes the floating-base gravity compensation of eq. 13,
      τ_ff = (N_c Sᵀ)^# N_c g: a static equilibrium with some contact forces (min_f ‖Sᵀτ + J_cᵀf − g‖ ≤ 1e-9 mg) with
      the minimum norm, for any stance set; swing legs get their own gravity torques.
    source: "paper Sec. 4.2.4, eq. 13; issue 5 §3"
    verification: "test: flat and 50° groove, four and three stance legs, residual and null-space orthogonality"
    tests: [control_baselines]

  - id: SW-CTRL-031
    statement: >-
      Baselines (1) high-gain joint PD (K = 500, D = 6, no feed-forward) and (3) low-gain PD (K = 150, D = 3) plus
      eq. 13 replace only the torque law of a tick, around the controller's own references, clamped to τ_max(q);
      the paper's controller and baseline (2) (vertical normals, applied by the caller) are left unchanged.
    source: "paper Sec. 4.2.4; issue 5 §3"
    verification: "test: torques against the stated laws on the groove scene"
    tests: [control_baselines]

  - id: SW-CTRL-032
    statement: The baselines' torque laws allocate nothing (they run inside the 1 kHz tick).
    source: "brief: no heap allocation inside the control tick"
    verification: "test: AllocationGuard around apply_baseline"
    tests: [control_baselines]

  # Requirements of the multibody simulator core (sim/, issue 4), helper "sim". IDs SW-SIM-001 … SW-SIM-099.
  - id: SW-SIM-001
    statement: >-
      The simulator computes the forward dynamics of HyQ as a floating base (6 DoF) with 12 revolute joints over the
      model's 13 bodies by Featherstone's articulated-body algorithm, and the inverse dynamics by RNEA; ABA followed by
      RNEA returns the applied generalised forces (with gravity and external forces) to 1e-9.
    source: "Issue 4 'What it simulates' and 'Dynamics identities'; Featherstone RBDA (2008) Tables 5.1, 7.1, 9.6"
    verification: "test: random states/torques/external forces (RapidCheck) and transforms vs their 6x6 matrices"
    tests: [sim_dynamics_properties, sim_dynamics_unit]
  - id: SW-SIM-002
    statement: >-
      M(q) from CRBA is symmetric positive definite, equals ABA's response to unit generalised forces (gravity and
      velocity zeroed) to 1e-10 relative, gives the kinetic energy ½uᵀMu, and M u̇ + h = τ holds for ABA's u̇.
    source: "Issue 4 'Dynamics identities'; RBDA Table 6.2"
    verification: "test: RapidCheck over random HyQ states"
    tests: [sim_dynamics_properties]
  - id: SW-SIM-003
    statement: >-
      With gravity, damping and contacts off, joint torques do not change the total spatial momentum: the momentum
      rate implied by ABA is zero to round-off (and equals the external plus gravity wrench when those are on), and
      along a 10 s RK4 trajectory linear momentum changes < 1e-9 and angular momentum about the CoM < 1e-6 relative.
    source: "Issue 4 'Checks against physics: Integrator' (momentum conservation)"
    verification: "test: instantaneous identity on random states; trajectory momentum in sim_integrator"
    tests: [sim_dynamics_properties, sim_integrator]
  - id: SW-SIM-004
    statement: >-
      The simulated tree is built from steepwalk::model (bodies, joint frames, axes, masses, CoMs, inertias, joint
      damping 0.1 N m s/rad, friction, joint limits): body poses and foot positions equal the model's kinematics and
      the gravity vector equals the model's generalized_gravity (mapped to the simulator's coordinates) to 1e-9; joint
      limits act as one-sided spring-dampers (k = 1e4 N m/rad, b = 20 N m s/rad) that never pull.
    source: "Issue 4 'What it simulates'; brief sim.md stage 1"
    verification: "test: comparison with the model module's independent implementation; passive torque cases"
    tests: [sim_dynamics_unit]
  - id: SW-SIM-005
    statement: >-
      The dynamics algorithms and integrator steps are noexcept and allocate nothing after construction.
    source: "docs/architecture.md real-time rules; brief common.md"
    verification: "test: AllocationGuard (operator new and malloc counted) around ABA, RNEA, CRBA, Euler and RK4 steps"
    tests: [sim_dynamics_unit]
  - id: SW-SIM-006
    statement: >-
      Configuration is validated once: invalid trees (parent order, non-unit axis, mass <= 0, inertia not positive
      definite, negative damping, lower >= upper, wrong joint count) and invalid options throw std::invalid_argument
      whose message names the offending value.
    source: "brief common.md (configuration-time validation)"
    verification: "test: each invalid input and the exact message fragment"
    tests: [sim_dynamics_unit]
  - id: SW-SIM-010
    statement: >-
      Time stepping is semi-implicit (symplectic) Euler with N substeps inside each 1 ms control period (N a parameter),
      RK4 optional; free fall matches z0 − g t²/2 with semi-implicit Euler's exact first-order error g t h/2 (ratio 2.000
      per halving of h = 1 ms/N) and RK4 to round-off.
    source: "Issue 4 'Integration' and 'Checks against physics: Integrator'"
    verification: "test: free fall of HyQ for N = 1, 2, 4, 8"
    tests: [sim_integrator]
  - id: SW-SIM-012
    statement: >-
      The simulator's default is one 1 ms semi-implicit Euler step per control period, inside the contact model's
      stability bound h < 1.36 ms (h²ω² + 2hc < 4 for the lightest contact mass, 0.25 kg); the friction, drop and
      stand checks pass at h = 1 ms and 0.5 ms, and the 50° groove walk passes at 1 and at 2 substeps with true
      travel less than 2 cm apart.
    source: "Issue 4 'Integration' (the substep count's effect shown in a test) and 'Performance' (the trade-off)"
    verification: "test: sim_contact at both steps; sim_stand at 1, 2, 4 substeps; the acceptance walk at 1 and 2"
    tests: [sim_contact, sim_stand, harness_accept_groove50-substeps]
  - id: SW-SIM-011
    statement: >-
      For a free-floating HyQ moving its joints (gravity, damping, limits, contacts off, zero torque, non-zero initial
      velocities) the energy error shrinks at the integrator's order as the step is halved (semi-implicit Euler ratio 2,
      RK4 ratio 16, within a factor 1.4), and at the finest step (RK4, 0.25 ms) the relative energy drift over 10 s is
      below 1e-4. Semi-implicit Euler does not reach 1e-4 over 10 s at a practical step (6e-4 at 62.5 µs), so the 10 s
      criterion is carried by RK4.
    source: "Issue 4 'Checks against physics: Integrator'"
    verification: "test: printed error ratios and drift"
    tests: [sim_integrator]
  - id: SW-SIM-020
    statement: >-
      An MJCF of HyQ is generated in code from the same HyqModel (sim::hyq_mjcf); loaded in MuJoCo 2.2 headless, its
      M(q) (mj_fullM) and gravity torques (qfrc_bias at zero velocity) equal the simulator's, mapped through MuJoCo's
      free-joint velocity convention, to 1e-9 over random configurations; an MJCF with one inertia rotated by 90° fails.
    source: "Issue 4 'Against an independent engine (required)'"
    verification: "test: RapidCheck over random configurations + negative control"
    tests: [sim_mujoco_crosscheck]
  - id: SW-SIM-021
    statement: >-
      Contact-free trajectories over 1 s from random states under random constant torques (gravity and damping on,
      limits off) agree with MuJoCo's RK4 at 0.1 ms to 1e-9 m (base position), 1e-8 rad (orientation), 1e-10 rad
      (joints) and 1e-8 (velocities), and the difference shrinks when the step is halved.
    source: "Issue 4 'Against an independent engine (required)'"
    verification: "test: 4 random trajectories at h = 0.1 ms and 0.05 ms"
    tests: [sim_mujoco_crosscheck]
  - id: SW-SIM-030
    statement: >-
      Terrain primitives plane, inclined plane, V-groove (walls z = |y|·tan θ either side of the world x axis, θ in
      [0°, 70°], length >= 5 m), box step and height map give the signed distance and outward normal of a point per
      surface feature; invalid parameters throw std::invalid_argument naming the value.
    source: "Issue 4 'Contacts'"
    verification: "test: distances/normals at known points; height map sampled from an incline equals the incline"
    tests: [sim_contact]
  - id: SW-SIM-031
    statement: >-
      Coulomb friction with real stick–slip (tangential spring–damper anchor, sliding at μ_k f_n with the anchor
      following): a block on an inclined plane with tan θ < μ moves < 0.1 mm in 10 s; with tan θ > μ it slides with
      acceleration g(sin θ − μ_k cos θ) within 2 %.
    source: "Issue 4 'Checks against physics: Friction'"
    verification: "test: 10 kg block, 20° and 35° slopes, μ_s 0.5, μ_k 0.4 (measured: 6e-16 m; 0.000 %)"
    tests: [sim_contact]
  - id: SW-SIM-032
    statement: >-
      A foot sphere (model radius) pushed tangentially at 0.95 μ f_n does not move (< 1e-6 m in 1 s) and at 1.05 μ f_n
      slides with acceleration (F − μ_k f_n)/m within 3 %.
    source: "Issue 4 'Checks against physics: Friction'"
    verification: "test: foot body with held orientation (a free sphere would roll)"
    tests: [sim_contact]
  - id: SW-SIM-033
    statement: >-
      Compliant normal contact f_n = max(0, k_n δ + b_n δ̇) never pulls; a dropped sphere settles at the predicted
      penetration m g / k_n (within 0.1 %) and rebounds with the restitution of the clamped spring–damper model
      (1-D reference integration, within 0.03). Defaults k_n = k_t = 1e5 N/m, b_n = b_t = 300 N s/m, stable for
      h < 1.6 ms (contact.hpp states the bound).
    source: "Issue 4 'Checks against physics: Contact'"
    verification: "test: 2 kg sphere, b_n = 1000 and 50 N s/m"
    tests: [sim_contact]
  - id: SW-SIM-040
    statement: >-
      HyQ held by a stiff joint PD (K_p 3000 N m/rad, K_d 30 N m s/rad, static feed-forward) at the stand pose on flat
      ground stands 20 s with foot motion < 0.5 mm (measured 1.7e-5 m).
    source: "Issue 4 'Checks against physics' (stiff-PD stand)"
    verification: "test: sim::run_pd_stand"
    tests: [sim_stand]
  - id: SW-SIM-041
    statement: >-
      In a 50° groove with μ = 1 the PD-held robot stands with every foot on its wall without slipping (< 1 mm;
      measured 9e-5 m at 1, 2 and 4 substeps).
    source: "Issue 4 'Checks against physics' (stiff-PD stand)"
    verification: "test: sim::run_pd_stand, 20 s at the default 1 substep, 10 s at 2 and 4"
    tests: [sim_stand]
  - id: SW-SIM-042
    statement: >-
      On a single 50° plane with μ = 1 the PD-held robot slides (no static contact force within 45° of a normal 50°
      from vertical can carry its weight): foot slip > 5 cm within 2 s.
    source: "Issue 4 'Checks against physics' (the contact model can say no)"
    verification: "test: sim::run_pd_stand on Terrain::inclined(50°)"
    tests: [sim_stand]
  - id: SW-SIM-043
    statement: >-
      Actuators: commanded torques are clamped to the model's torque limits (URDF 150 N m or lever model; switchable
      off) and tracked with a first-order lag (default 5 ms, exact exponential per substep).
    source: "Issue 4 'Actuators and sensors'"
    verification: "test: step response equals 150 (1 − e^(−t/T)); limits off passes the command"
    tests: [sim_simulator]
  - id: SW-SIM-044
    statement: >-
      Sensors fill sw_sensors (time, q, q̇, τ, orientation, gyro, accelerometer specific force: +g at rest) with
      optional seeded Gaussian noise (issue defaults), bias, quantisation and a delay of whole ticks; runs are
      deterministic given the seed and differ between seeds.
    source: "Issue 4 'Actuators and sensors'; include/steepwalk/steepwalk.h"
    verification: "test: repeated runs, noise statistics, quantum, delay, standing accelerometer and force balance"
    tests: [sim_simulator]
  - id: SW-SIM-045
    statement: >-
      The simulator resets to named poses: stand on a plane (base aligned with its normal, feet on the surface) and
      stand in a groove of angle θ with every foot on its wall (IK), and step() is noexcept and allocation-free.
    source: "Issue 4 'Interface and tools'"
    verification: "test: foot distances from the walls at 20°, 50°, 70°; AllocationGuard around step()"
    tests: [sim_simulator]
  - id: SW-SIM-046
    statement: >-
      A plain CSV log (header + rows, default 100 Hz) holds time, base pose and twist, q, q̇, τ commanded and applied,
      foot contact forces and slip.
    source: "Issue 4 'Interface and tools' (logging)"
    verification: "test: header, column count, row count at 100 Hz; bad path and rate rejected"
    tests: [sim_simulator]
  - id: SW-SIM-050
    statement: >-
      `steepwalk sim --terrain flat|slope|groove --angle-deg A --mu-sim M --pd-stand T --json [--seed S]` runs the
      stiff-PD stand for T simulated seconds and prints one JSON object with max_foot_slip_m, base_drop_m, sim_time_s,
      wall_s and steps_per_s; a bad command line exits 2 with the usage.
    source: "issue 4, Interface and tools"
    verification: >-
      test: the 50° groove with mu = 1 holds (slip < 1 mm), the single 50° plane with mu = 1 slides (slip > 5 cm),
      the keys are present, bad options exit 2.
    tests: [cli_sim_stand]

  # Requirements drafted by helper "fastpath": the fixed-size fast path of Solver<12, 20> / Solver<9, 15>
  # (src/qp/fastpath.hpp, issue 2 §3-§4). IDs SW-QP-080..099.
  - id: SW-QP-080
    statement: >-
      The fixed instantiations Solver<12, 20> and Solver<9, 15> solve a problem of exactly MaxN variables and MaxM
      rows on a fixed-size fast path (Cholesky of H, face search from the equalities and the previous active set,
      fixed-size certificate) when Settings::use_fast_path is true (the default), and report it in
      Result::fast_path; on the GRF problem file the fast path takes at least 2 400 of the 2 500 problems, cold and
      warm. Any problem it does not certify (a non-positive or non-finite pivot, input that is not clean, a dependent
      normal, more than 2·MaxN face changes, a certificate above 0.01·kkt_tolerance) is solved by the general path
      from scratch.
    source: >-
      issue 2 §4 (fixed sizes; the active set changes on well under 1 % of ticks); ANCHORS.md "What the numbers say"
    verification: >-
      test — qp_solver_fastpath counts Result::fast_path over grf-groove-dev.qp, cold and warm (measured 2 493 and 2 496 of 2 500)
    tests: [qp_solver_fastpath]
  - id: SW-QP-081
    statement: >-
      The fast path returns the general path's optimum: on every problem of grf-groove-dev.qp (cold and warm, in
      file order) and on random GRF-like problems (4 and 3 feet, friction pyramids in random contact frames, equality
      and bound rows), both are kSolved and ‖x_fast − x_general‖∞ ≤ 2e-8·(1 + ‖x_general‖∞) (H's condition number
      ≈ 3e7; measured ≤ 8.9e-9, with the fast path nearer xstar: 4.7e-9 vs 9.2e-9).
    source: >-
      issue 2 §3 ("the fast path ... must give the same answers"); strictly convex QP has a unique optimum and the
      fast path accepts only a point that meets the KKT conditions
    verification: >-
      test — qp_solver_fastpath compares a fast-path solver with a use_fast_path = false solver on the whole GRF file and in a RapidCheck property
    tests: [qp_solver_fastpath]
  - id: SW-QP-082
    statement: >-
      The fast-path certificate is the definition of certificate.hpp computed from (problem, x, y, z) alone with
      fixed sizes (kkt_residuals_fixed); on random inputs (random H, C, bounds of every kind including infinite ones,
      multipliers of both signs and zero) each of the four residuals equals kkt_residuals() to 1e-12 relative and
      +inf matches +inf.
    source: >-
      issue 2 §3-§4 ("The certificate is part of every solve ... the fast path must produce the same certificate")
    verification: >-
      test — qp_solver_fastpath property fast_certificate_equals_kkt_residuals (12/20 and 9/15)
    tests: [qp_solver_fastpath]
  - id: SW-QP-083
    statement: >-
      Inputs of the fast-path size that the fast path does not handle reach the general path and get its status and
      message: NaN in H, inf in g, |C_kj| = 1e300, asymmetric H, lo > hi, NaN bound → invalid-input naming the value;
      indefinite H → non-convex; an equality row stays on the fast path with the general path's answer.
    source: >-
      issue 2 §3 (bad input returns its status and message, never a crash)
    verification: >-
      test — qp_solver_fastpath case fast_size_bad_input_reaches_general_path
    tests: [qp_solver_fastpath]
  - id: SW-QP-084
    statement: >-
      The fast path allocates nothing: cold and warm solves of GRF problems on Solver<12, 20> and Solver<9, 15> that
      take the fast path make no operator new/delete call (and no malloc/free in builds without sanitizers).
    source: >-
      issue 2 §3 (allocate nothing after construction)
    verification: >-
      test — qp_solver_fastpath case fast_path_allocates_nothing with AllocationGuard
    tests: [qp_solver_fastpath]

  # Requirements of the C ABI (include/steepwalk/steepwalk.h, src/abi/, issue 3 §4). IDs SW-ABI-001 … SW-ABI-099.
  - id: SW-ABI-001
    statement: >-
      The C ABI of issue 3 §4 is provided verbatim by include/steepwalk/steepwalk.h (plain C, include guards,
      extern "C", stdint/stddef only) and implemented by the shared library steepwalk::steepwalk with the SONAME
      libsteepwalk.so.1, usable from a program written in C.
    source: "issue 3 §4"
    verification: "test: a C11 program (-Wpedantic -Werror) links the library and runs 10 000 ticks"
    tests: [abi_c_consumer, abi_c_consumer_inscribed, install_consumer]

  - id: SW-ABI-002
    statement: >-
      find_package(steepwalk) on an installed (and relocated) prefix gives steepwalk::steepwalk, and a C consumer
      builds and runs against it.
    source: "issue 3, Done when"
    verification: "test: install, build the consumer, move the prefix, build and run again"
    tests: [install_consumer, abi_c_consumer]

  - id: SW-ABI-003
    statement: >-
      NULL pointers to any function give SW_ERR_INVALID_ARGUMENT (sw_destroy(NULL) is a no-op); sw_step writes
      every field of a non-NULL `out` on every path, with finite torques (zero when there is no controller or no
      sensor frame), and counts the call.
    source: "issue 3 §4 (NULL pointers; out always written)"
    verification: "test: sentinel-filled commands on every error path"
    tests: [abi_misuse]

  - id: SW-ABI-004
    statement: >-
      Before sw_set_terrain succeeds, sw_step returns SW_ERR_NOT_READY with damping-only torques τ = −D q̇ and
      SW_FAULT_NOT_READY; sw_walk returns SW_ERR_NOT_READY.
    source: "issue 3 §4"
    verification: "test: torques compared with −6 q̇"
    tests: [abi_misuse]

  - id: SW-ABI-005
    statement: >-
      sw_set_terrain rejects NULL, μ ≤ 0, non-finite μ, and zero, non-unit (|‖n‖ − 1| > 1e-6) or non-finite
      normals with SW_ERR_INVALID_ARGUMENT, counts them (terrain_rejected), and keeps the terrain in force; the
      first accepted terrain arms the estimator's initialisation with four feet in contact (Sec. 4.2), later ones
      update the normals.
    source: "issue 3 §4"
    verification: "test: nine rejected terrains, then a good one; a bad update while standing"
    tests: [abi_misuse]

  - id: SW-ABI-006
    statement: >-
      A NaN in any sensor field, or sensor time going backwards, gives SW_SAFE_STOP with damping-only finite
      torques, phase SW_PHASE_SAFE and the sensor fault bit; after recover_ticks usable frames the controller stands
      again with SW_OK.
    source: "issue 3 §3, §4"
    verification: "test: NaN injected into every third double of sw_sensors; backwards time"
    tests: [abi_misuse]

  - id: SW-ABI-007
    statement: >-
      sw_estop latches SW_SAFE_STOP (SW_FAULT_ESTOP | LATCHED | DAMPING) until sw_clear_faults, after which the
      controller restarts standing (estimator re-initialised).
    source: "issue 3 §3 (safe stop latched until cleared)"
    verification: "test: 1000 latched ticks, clear, back to SW_OK"
    tests: [abi_misuse]

  - id: SW-ABI-008
    statement: sw_walk rejects a non-finite or negative distance with SW_ERR_INVALID_ARGUMENT.
    source: "issue 3 §4"
    verification: "test"
    tests: [abi_misuse]

  - id: SW-ABI-009
    statement: >-
      sw_create reads one YAML file (the tick's configuration, SW-TICK-002: sections controller, estimator, safety,
      gait, baseline, model; keys preset, variant, damping), sw_create_from_yaml the same document from a string;
      a missing file, an unknown section or key, a wrong type or an out-of-range value returns NULL with a message
      naming the file, section and key in `error` (truncated safely; NULL or zero-length buffers allowed).
    source: "issue 3 §1 (configuration validated once, with a clear error)"
    verification: "test: five bad files, tiny and NULL buffers, one good file"
    tests: [abi_misuse]

  - id: SW-ABI-031
    statement: >-
      steepwalk.h states the ABI stability rule: what is additive under the same SW_ABI_VERSION (a new function, a
      new configuration key or section) and what breaks it (a struct's size, field order or type, SW_NUM_FAULT_BITS,
      a signature, the meaning of an existing value, a removed function), with the version and SONAME then raised;
      sw_abi_version() returns SW_ABI_VERSION. sw_create_from_yaml(text) is such an addition: the configuration as a
      string (NULL or "" the defaults), with the same validation and messages as sw_create's file.
    source: >-
      a host that builds its configuration in memory (the harness, the hardware adapter) had to write a temporary
      file; an integrator needs to know which changes of the library it can take without rebuilding
    verification: >-
      test — abi_misuse create_from_yaml_text (a good document, NULL and "", an out-of-range value with the message
      compared in full, a syntax error, a NULL error buffer; sw_abi_version() == SW_ABI_VERSION)
    tests: [abi_misuse]
  - id: SW-ABI-040
    statement: >-
      sw_get_grf_record (additive, same SW_ABI_VERSION) gives the GRF QP of the last controlled tick as certified:
      per contact its leg, force, normal, the pyramid's tangents, μ' of the rows, the pyramid kind, the normal-force
      bounds, and the certificate's tolerance and residual; the forces are the telemetry's grf_des_W. Real-time
      safe (no allocation), SW_ERR_INVALID_ARGUMENT for NULL.
    source: "issue 14 §2 (every certified force checked exactly on the logged numbers)"
    verification: >-
      test: abi_misuse the_grf_record_is_the_certified_qp_of_the_tick (a stand: four contacts, forces = telemetry,
      unit orthogonal tangents, μ' = μ, bounds), step_allocates_nothing, null_pointers_everywhere;
      verification_acceptance_exact rechecks every record of the acceptance walks
    tests: [abi_misuse, verification_acceptance_exact]
  - id: SW-ABI-041
    statement: >-
      sw_get_step_plan (additive) gives the latest move-CoM target with its sequence number (0 before the first), the
      swing leg, the three stance legs and contact points it was planned from, the target, d, the claimed triangle
      and region margins and the region polygon. Real-time safe, SW_ERR_INVALID_ARGUMENT for NULL.
    source: "issue 14 §2 (every move-CoM target rechecked from the controller's log)"
    verification: >-
      test: abi_misuse (sequence 0 before a walk, NULL, no allocation); harness_stand
      a_walk_logs_every_target_and_every_grf_record (sequence 1, 2, …; stance legs; d; margins)
    tests: [abi_misuse, harness_stand]

  - id: SW-ABI-010
    statement: >-
      sw_step, sw_get_telemetry, sw_get_telemetry_ext, sw_get_counters, sw_estop and sw_clear_faults allocate
      nothing, also through the fault paths.
    source: "issue 3 §4 (sw_step allocates nothing and never blocks)"
    verification: "test: AllocationGuard over 1000 ticks with a NaN frame, an e-stop and a clear"
    tests: [abi_misuse]

  - id: SW-ABI-011
    statement: >-
      sw_status_name, sw_phase_name and sw_fault_name name every defined value and return "unknown" otherwise;
      counters count every sw_step by status and by fault bit.
    source: "issue 3 §4"
    verification: "test"
    tests: [abi_misuse]

  - id: SW-ABI-020
    statement: >-
      Standing in the 50° groove through the C ABI for 10 000 ticks, fed with the model's sensor data at the stand
      pose, every tick is SW_OK, the commanded torques mapped back to foot forces with the model sum to the weight
      within 1 % and lie inside the controller's friction pyramids (μ = 0.5), and a base pose 2 cm lower or 2 cm to
      the left gets a restoring net force.
    source: "issue 3, Done when"
    verification: "test: C consumer"
    tests: [abi_c_consumer, abi_c_consumer_inscribed, abi_groove_fixture]

  - id: SW-ABI-021
    statement: >-
      With the inscribed pyramid (friction_pyramid: inscribed) the same stand keeps every commanded force inside
      the true circular cone |f_t| ≤ μ f_n.
    source: "issue 3 §1 (inscribed option)"
    verification: "test: C consumer with a configuration file"
    tests: [abi_c_consumer_inscribed]

  - id: SW-CTRL-034
    statement: >-
      GrfOptimizer keeps, per contact slot, the tangents, the pyramid's μ' and the pyramid rows of eq. 8 of the last
      (normal, walk direction, μ) seen there and recomputes them whenever one of the three changes bit for bit: a reused
      optimizer builds bit for bit the problem (H, g, C, bounds, tangents, μ') of a fresh optimizer per scene, and its
      certified forces are the fresh one's within the solver tolerance.
    source: "issue 12 §3 (the tick: the per-contact rows of the groove's fixed walls are the same every tick)"
    verification: "test: control_grf_properties reused_optimizer_answers_as_a_fresh_one (RapidCheck: two random scenes and the first again, changing normals, μ, walk direction and stance set); the default 50° walk ends at the same true distance, 2.495792579 m, with the rows kept and recomputed"
    tests: [control_grf_properties]
  - id: SW-CTRL-033
    statement: >-
      Stance legs' feed-forward torques include the leg's own gravity torques, τ_ff = g_leg − J_iᵀ f_i (the joint
      rows of Sᵀτ = g − J_cᵀ f; config stance_leg_gravity, default on; off gives eq. 9 as printed); the optional
      torque rows bound this τ_ff.
    source: "paper eq. 9 with the legs' mass (issue 3 §2: 63 N of leg weight); issue 3 Done when (forces sum to the weight within 1 %)"
    verification: "test: finite differences of the legs' potential energy and virtual work, both settings"
    tests: [control_wbc, abi_c_consumer]

  # Requirements for the safety monitor (helper "safety"; IDs SW-SAFE-001 … SW-SAFE-099). Issue 3 §3.
  # The lead merges this draft into spec/requirements.yaml. Policy table and configuration: docs/safety.md.
  - id: SW-SAFE-001
    statement: >-
      A sensor frame with a non-finite value in time_s, q, qd, tau, quat_wxyz, gyro_B or acc_B (or a missing array)
      raises SW_FAULT_SENSOR_NONFINITE; one with a finite value out of its physical range (|q̇| > max_joint_speed_rad_s,
      |τ| > max_joint_torque_Nm, |ω_i| > max_gyro_rad_s, |a_i| > max_acc_m_s2, | |quat| − 1 | > quat_norm_tolerance,
      q beyond a joint limit by more than joint_sensor_slack_rad) raises SW_FAULT_SENSOR_RANGE. Either gives
      level kDamping at once and sensors_usable = false for that frame, and only for such frames.
    source: "issue 3 §3 (non-finite or out-of-range sensors); brief policy row 1"
    verification: >-
      test — safety_monitor poisons every element of every sensor field with NaN, +inf and −inf, nulls every array,
      and puts each range just outside and just inside its bound; safety_properties compares sensors_usable with an
      independent judgement of every random frame
    tests: [safety_monitor, safety_properties]
  - id: SW-SAFE-002
    statement: >-
      The sensor condition ends by itself after recover_ticks consecutive usable frames (kDamping and its sensor bits
      until then, sensors_usable = true on those frames); when an episode accumulates sensor_fault_ticks_to_latch
      unusable frames the monitor latches kSafeStop (SW_FAULT_LATCHED), and clear() is refused until the last frame is
      usable, after which the episode's damping stage ends after recover_ticks usable frames.
    source: "brief policy row 1 (frames valid for recover_ticks → continue; persists → latched safe stop)"
    verification: >-
      test — safety_monitor: exact tick counts of the way back, latch after 99/100 bad frames, latch of a sensor bad
      every other frame, no latch for separate episodes, clear refusal and the damping stage after clear
    tests: [safety_monitor]
  - id: SW-SAFE-003
    statement: >-
      Sensor time: after the first frame following construction or reset() (which only sets the reference time),
      dt = time_s − previous finite time_s ≤ 0 (stale or backwards) or dt > max_sensor_gap_s raises
      SW_FAULT_SENSOR_TIME with the sensor-fault action; the reference follows every finite time stamp. The monitor
      reads no clock.
    source: "issue 3 §3 (stale or non-monotonic sensor time, time injected); brief time-fault semantics"
    verification: >-
      test — safety_monitor injects a repeated, a backwards and a 10.1 ms gap frame, accepts a 9.9 ms gap and an
      arbitrary first time, and a clock restart after reset(); inspection — src/safety has no clock call
    tests: [safety_monitor]
  - id: SW-SAFE-004
    statement: >-
      On a usable frame with base roll or pitch (ZYX, yaw-independent) beyond max_roll_pitch_rad the monitor latches
      kSafeStop with SW_FAULT_ATTITUDE; it stays latched when the attitude returns, and clear() succeeds only when the
      last frame is usable and within the bound.
    source: "issue 3 §3 (base roll/pitch beyond a configured bound); brief policy row 2 (the robot is falling)"
    verification: >-
      test — safety_monitor tilts ±30.5° in roll and in pitch at 60° yaw (29.5° passes, yaw alone passes), checks
      the latch, the refusal at 30.5° and with an unusable frame, and the clear at 0°; safety_properties asserts
      kSafeStop after any such frame until a successful clear
    tests: [safety_monitor, safety_properties]
  - id: SW-SAFE-005
    statement: >-
      A joint beyond its model limit by more than joint_limit_margin_rad raises SW_FAULT_JOINT_LIMIT at kDegraded,
      by more than twice the margin at kDamping; the condition ends only after recover_ticks usable frames with every
      joint within its limits.
    source: "issue 3 §3 (joint limits); brief policy row 3"
    verification: >-
      test — safety_monitor for both limits of all 12 joints (0.9, 1.1, 2.1 margins, hysteresis inside the margin,
      exact way back); safety_properties checks the minimum level and the recovery count on random excursions
    tests: [safety_monitor, safety_properties]
  - id: SW-SAFE-006
    statement: >-
      A joint reported saturated on consecutive usable frames spanning saturation_time_s raises
      SW_FAULT_TORQUE_SATURATION at kDegraded; a break restarts that joint's timer, joints do not add up; the
      condition ends after recover_ticks usable frames with no joint saturated.
    source: "issue 3 §3 (sustained torque saturation); brief policy row 4"
    verification: test — safety_monitor (499 ms no fault, 500 ms fault, broken saturation never faults, way back)
    tests: [safety_monitor]
  - id: SW-SAFE-007
    statement: >-
      The controller bits SW_FAULT_QP, SW_FAULT_WRENCH_RESIDUAL, SW_FAULT_HALT and SW_FAULT_NO_STANCE (the WBC's
      degrading set) raise a kDegraded condition on any frame and are held in faults until recover_ticks usable
      frames without them (or a successful clear()); SW_FAULT_TORQUE_CLAMPED and SW_FAULT_REFERENCE are passed
      through for their tick without a level; any other controller bit is ignored.
    source: "issue 3 §3 (QP faults and large wrench residuals); brief policy row 5"
    verification: >-
      test — safety_monitor per bit (exact way back, restart during recovery, no recovery on unusable frames,
      foreign bits ignored); safety_properties with random 32-bit controller words checks every bit is held
      until its way back
    tests: [safety_monitor, safety_properties]
  - id: SW-SAFE-008
    statement: >-
      A foot that the gait expects in stance and the estimator sees in contact, with slip speed above slip_speed_m_s
      (or NaN) on usable frames spanning slip_time_s, raises SW_FAULT_FOOT_SLIP at kDegraded, ending after
      recover_ticks usable frames without such a foot.
    source: "issue 3 §3 (estimated foot slip); brief policy row 6"
    verification: test — safety_monitor (threshold time, NaN speed, swing and out-of-contact feet excluded, way back)
    tests: [safety_monitor]
  - id: SW-SAFE-009
    statement: >-
      A foot the gait expects in stance that the estimator sees out of contact for contact_loss_time_s raises
      SW_FAULT_CONTACT_LOSS at kDegraded, ending after recover_ticks usable frames with contact on every
      expected-stance foot; legs not expected in stance are not judged.
    source: "issue 3 §3 (unexpected loss of contact); brief policy row 7, with a recover_ticks hysteresis"
    verification: test — safety_monitor (debounce, bouncing foot no fault, swing leg no fault, way back)
    tests: [safety_monitor]
  - id: SW-SAFE-010
    statement: >-
      SafetyInput::no_ground raises SW_FAULT_NO_GROUND at kDegraded, held until clear().
    source: "brief policy row 8 (the gait holds; cleared by sw_clear_faults)"
    verification: test — safety_monitor (5000 ticks held, cleared by clear())
    tests: [safety_monitor]
  - id: SW-SAFE-011
    statement: >-
      SafetyInput::estop latches kSafeStop with SW_FAULT_ESTOP; clear() ends it (the e-stop is not a condition that
      holds), and an e-stop still asserted latches again on the next tick.
    source: "brief policy row 9"
    verification: test — safety_monitor (exact faults word, held 1500 ticks, clear, re-latch)
    tests: [safety_monitor]
  - id: SW-SAFE-012
    statement: >-
      The decision's level is the most severe active condition, and faults contains every active condition's bits,
      SW_FAULT_DAMPING exactly when the level is kDamping or kSafeStop and SW_FAULT_LATCHED exactly when kSafeStop;
      no degraded condition lowers or masks a damping or latched one.
    source: "issue 3 §3 (actions ordered by severity); brief decision rule"
    verification: >-
      test — safety_monitor stacks degraded, damping and latched conditions and unwinds them; safety_properties
      checks the bit/level identities and minimum levels on every random tick
    tests: [safety_monitor, safety_properties]
  - id: SW-SAFE-013
    statement: >-
      clear() returns false and changes nothing while a latching condition holds (sensor or attitude latch with the
      last frame unusable, attitude latch with the attitude beyond the bound); otherwise it drops the latch, the
      e-stop, no-ground and the controller conditions, keeps the conditions with their own way back, and returns true.
    source: "brief interface (clear: true if no latching condition holds now, else nothing changes)"
    verification: >-
      test — safety_monitor (refusals leave level, latch and counters unchanged; kept contact-loss condition);
      safety_properties asserts refusal and no-change on random sequences
    tests: [safety_monitor, safety_properties]
  - id: SW-SAFE-014
    statement: >-
      counters() gives per-fault-bit tick counts (index = bit), per-level entries and ticks, unusable frames, clears,
      clear refusals and resets; level ticks sum to ticks; reset() keeps the counters.
    source: "issue 3 §3 (every fault counted); brief interface"
    verification: test — safety_monitor checks exact counts in each injection; safety_properties checks the sums
    tests: [safety_monitor, safety_properties]
  - id: SW-SAFE-015
    statement: >-
      The SW_FAULT_* values the monitor uses are those of the plain-C header steepwalk/faults.h that the C ABI's header
      includes (SW-ABI-030; included, not copied); level_name() gives "continue", "degraded", "damping", "safe_stop" and "unknown".
    source: "brief (must use exactly those bit values)"
    verification: test — safety_monitor/bit_values_are_the_abi_header; static_asserts in src/safety
    tests: [safety_monitor]
  - id: SW-SAFE-016
    statement: >-
      check(), clear() and reset() are noexcept and allocate nothing.
    source: "docs/architecture.md real-time rules 1–2; brief (check every tick, noexcept, allocation-free)"
    verification: >-
      test — safety_allocation: static_asserts on noexcept; 20 000 ticks visiting every level with clear() and reset()
      under AllocationGuard count 0 allocations (operator new everywhere, malloc in non-sanitizer builds)
    tests: [safety_allocation]
  - id: SW-SAFE-017
    statement: >-
      SafetyConfig::validate() (called once by tick::TickModel) throws std::invalid_argument
      "SafetyConfig: <key> = <value> is out of range; allowed: <range>" for every key outside its documented range,
      NaN included.
    source: "common rules (configuration validated once, message naming key, value and range); docs/safety.md"
    verification: test — safety_config compares the exact message for every key, several bad values each
    tests: [safety_config]
  - id: SW-SAFE-018
    statement: >-
      reset() makes the monitor as new: every condition, timer and latch dropped, the next frame only sets the
      reference time.
    source: "brief interface (reset: as new, e.g. after sw_set_terrain re-initialises)"
    verification: test — safety_monitor (reset after a latched, degraded state gives continue and no time fault)
    tests: [safety_monitor]
  - id: SW-SAFE-019
    statement: >-
      Over random sequences of sensor frames (valid, non-finite, out of range, stale, backwards, gaps), attitudes,
      joint excursions, controller words, contact, slip, no-ground, e-stop, clear() and reset() calls, the monitor
      never crashes, its level is never below what the evidence demands, no way back completes in fewer than
      recover_ticks usable ticks, and after reset() it decides exactly as a newly constructed monitor.
    source: "brief (RapidCheck property: never below the most severe active condition's action, never crash)"
    verification: >-
      test — safety_properties (RC_PARAMS seed=31415, 300 cases of up to 1500 ticks, per-case fault rates from quiet
      to stormy; also under ASan/UBSan)
    tests: [safety_properties]

  # Requirements for the state estimator (helper "estimation"; IDs SW-EST-001 … SW-EST-099). Issue 3 §2.
  # The lead merges this draft into spec/requirements.yaml.
  - id: SW-EST-001
    statement: >-
      StateEstimator estimates the force of the ground on each foot as f_i = −J_i⁻ᵀ(τ_leg,i − g_leg,i(q)) in B, with
      g_leg from HyqModel::leg_gravity_torques for gravity R_WBᵀ(0, 0, −9.81), solved as the 3×3 system
      J_iᵀ x = τ − g_leg (partial-pivot LU, no explicit inverse), rotated to W; normal_force_N = f_W · n_i.
    source: "paper Sec. 4.1 (f_i ≃ −J_i⁻ᵀ τ_leg,i); issue 3 §2 (leg gravity torques removed)"
    verification: >-
      test — estimation_forces: for random q within the limits, random orientation and random forces (|f_k| ≤ 800 N),
      τ = g_leg − Jᵀf; the estimate from reset() and from update() equals f within 1e-9(1 + |f|) (LU error bound)
      Closed loop: estimation_sim_stand compares the estimate with the simulator's contact forces (flat, 50° groove): normal error < 25 N (observed 9 N)
    tests: [estimation_forces, estimation_sim_stand]
  - id: SW-EST-002
    statement: >-
      The leg's own weight is removed from the force estimate: a leg carrying no ground force (τ = g_leg) reads a
      zero force and leaves contact.
    source: "issue 3 §2 (63 N of leg weight against 300 N foot loads)"
    verification: >-
      test — estimation_forces/leg_weight_is_removed: hanging legs read |f| < 1e-9 N and no contact, while the
      paper's plain −J⁻ᵀτ would read more than 20 N in total (checked in the same test)
    tests: [estimation_forces]
  - id: SW-EST-003
    statement: >-
      Where σ_min of a foot Jacobian is below sigma_min_m (default 0.02 m/rad) the force estimate of that foot is
      marked invalid (force_valid false), its last valid value is kept, the contact debounce is frozen, and the tick
      is counted (counters().singular_jacobian).
    source: "issue 3 §2 (no inverses of near-singular matrices); Sec. 3.3 singularity guard"
    verification: >-
      test — estimation_forces: random poses check force_valid ⇔ σ_min ≥ threshold; a straight LF knee keeps the
      previous force bit-for-bit, the other legs are still estimated, the counter rises by one
    tests: [estimation_forces]
  - id: SW-EST-004
    statement: >-
      A foot's contact state flips from off to on after contact_debounce_ticks consecutive ticks with normal force
      above contact_on_N, and from on to off after as many consecutive ticks below contact_off_N (hysteresis
      on > off ≥ 0; defaults 60 N, 25 N, 3 ticks); every flip is counted.
    source: "paper Sec. 4.1 (threshold on the normal component of the GRF); issue 3 §2 (hysteresis)"
    verification: >-
      test — estimation_contact: a scripted force sequence on a 30° slope (with a tangential component that must
      not count) against the expected state per tick and the flip count; random sequences and random thresholds
      against a reference state machine (RapidCheck)
      Closed loop: estimation_sim_stand: every foot stays in contact while standing in the simulator
    tests: [estimation_contact, estimation_sim_stand]
  - id: SW-EST-005
    statement: >-
      EstimatorConfig::validate() (called once by tick::TickModel) rejects every out-of-range or
      non-finite parameter, among them contact_on_N ≤ contact_off_N, with std::invalid_argument naming the key, the
      value and the allowed range.
    source: "common rules (configuration-time validation); issue 3 §1 (errors name key, value and range)"
    verification: "test — estimation_contact/configuration_is_validated: one case per key, message checked for key and value"
    tests: [estimation_contact]
  - id: SW-EST-006
    statement: >-
      reset() starts standing on four feet: all contacts on and all feet anchored at their FK positions, base
      (x, y) = (0, 0) and base height such that the mean height of the four contact points (sphere centre − r·n_i)
      is 0, velocity zero, heading = horizontal projection of the base x axis from the IMU, distance 0.
    source: "paper Sec. 4.2 (the robot starts with all four feet in contact); issue 3 §2"
    verification: >-
      test — estimation_standing (property: random attitude, pose and normals up to 60°) checks each item
      independently of the code (contact points from foot_position); estimation_odometry checks the reset height
      against the synthetic truth (≤ 2 mm)
    tests: [estimation_standing, estimation_odometry]
  - id: SW-EST-007
    statement: >-
      Base position by leg odometry over the stance feet (expected stance AND contact): a foot's world position is
      latched when it enters stance, from the feet already in stance; the base position is the mean of
      anchor − R_WB p_foot,B(q), fused with the IMU prediction; over a walk the distance walked is within 2 % of the
      truth.
    source: "issue 3 §2 (leg odometry fused with the IMU; distance within 2 %)"
    verification: >-
      test — estimation_odometry: synthetic static walks from the model (feet fixed in W, legs swinging one at a
      time, q by IK, q̇ by finite differences, noisy and biased IMU, noisy q and τ): 2.5 m at 0.01 m/s at 1 kHz and
      1 m at 0.05 m/s with a 4 ms tick: distance within 2 %, displacement error ≤ 5 mm, every touchdown re-anchored;
      a noise-free walk within 0.1 mm
      Closed loop: estimation_sim_stand: base displacement within 5 mm of the simulator truth over a 5 cm sway (observed 2.5 mm)
    tests: [estimation_odometry, estimation_odometry_groove_length, estimation_sim_stand]
  - id: SW-EST-008
    statement: >-
      Base velocity from the stance feet kinematics v = −R_WB(J q̇) − ω_W × R_WB p_foot (averaged) fused with the
      IMU (complementary filter: prediction with a_W = R_WB acc_B + g, correction with gains that do not depend on
      the tick rate); orientation from the IMU; ω_W = R_WB gyro_B.
    source: "issue 3 §2"
    verification: >-
      test — estimation_odometry: RMS velocity error ≤ 6 mm/s with noise, ≤ 0.1 mm/s noise-free, at 1 ms and 4 ms
      ticks. Closed loop: estimation_sim_stand: RMS velocity error < 10 mm/s against the simulator truth (observed 1.2 mm/s)
    tests: [estimation_odometry, estimation_odometry_groove_length, estimation_sim_stand]
  - id: SW-EST-009
    statement: >-
      com_W is the whole-robot CoM of the model at the measured q (legs included) placed by the estimated base
      pose; com_vel_W its velocity (base velocity, rotation, and the rate of the CoM in B).
    source: "paper Sec. 4.2 (neglecting the legs' weight in the CoM caused a failure); issue 3 §2"
    verification: >-
      test — estimation_standing/com_includes_the_legs (com_W − base = R com(q), differs from the trunk CoM, the
      rate term follows moving legs within 5 %); estimation_odometry: RMS CoM velocity error ≤ 12 mm/s over the walks
    tests: [estimation_standing, estimation_odometry]
  - id: SW-EST-010
    statement: >-
      distance_walked_m = (base_pos_W − base_pos_W at reset) · heading, heading the base x axis at reset projected
      on the horizontal plane and normalised.
    source: "issue 3 §2 (the distance walked)"
    verification: "test — estimation_standing (heading, IMU-only displacement along it); estimation_odometry (against the truth)"
    tests: [estimation_standing, estimation_odometry]
  - id: SW-EST-011
    statement: >-
      With no foot in stance the base position and velocity are integrated from the IMU alone and every such tick
      is counted (counters().no_stance_ticks); standing with a biased IMU the leg odometry keeps the position
      (no drift).
    source: "issue 3 §2 (never in a static walk: integrate the IMU and count it)"
    verification: >-
      test — estimation_standing: constant acceleration integrated exactly (1e-9) and counted per tick; 20 s
      standing with a 0.27 m/s² accelerometer bias stays within 2 mm
    tests: [estimation_standing]
  - id: SW-EST-012
    statement: >-
      foot_slip_speed is the low-passed magnitude of the tangential (in the terrain plane) velocity of each stance
      foot, v̂ + ω × R p_foot + R J q̇; 0 for feet not in stance.
    source: "issue 3 §3 (the safety monitor's estimated foot slip)"
    verification: >-
      test — estimation_standing: one foot sliding at 0.1 m/s reads 0.075 m/s (others 0.025 m/s, v̂ averages the
      feet) within 0.01 m/s; estimation_odometry: no stance foot reads more than 0.05 m/s during the noisy walks
    tests: [estimation_standing, estimation_odometry, estimation_odometry_groove_length]
  - id: SW-EST-013
    statement: >-
      reset(), update(), set_expected_stance(), state() and counters() are noexcept; reset() and update() allocate
      no memory, on every path (rejected frame, invalid dt, singular Jacobian, invalid normal).
    source: "common rules (never allocate on a real-time path); docs/architecture.md"
    verification: "test — estimation_robustness: static_assert noexcept; AllocationGuard around 1000 updates counts 0"
    tests: [estimation_robustness]
  - id: SW-EST-014
    statement: >-
      A frame time difference that is ≤ 0 or not finite is replaced by nominal_dt_s (1 ms) and counted
      (counters().invalid_dt); a gap above max_dt_s (50 ms) is clamped and counted (counters().clamped_dt).
    source: "issue 3 §2 / brief (if dt ≤ 0 or not finite, treat as 1 ms and count it)"
    verification: "test — estimation_robustness/bad_time_steps_are_replaced_and_counted: counts and integrated dt checked"
    tests: [estimation_robustness]
  - id: SW-EST-015
    statement: >-
      A frame with a non-finite value, a quaternion whose norm is farther than quat_norm_tolerance from 1, an
      accelerometer or gyro reading beyond its configured range, or whose result would not be finite is dropped
      whole and counted (counters().rejected_frames); a non-finite or non-unit normal is replaced by the last valid
      one and counted. The state never becomes non-finite and good frames are accepted again afterwards.
    source: "brief (never produce NaN); docs/STYLE.md (safety checks are behaviour)"
    verification: >-
      test — estimation_robustness: RapidCheck sequences with NaN, ±inf, ±1e300 in random fields, random
      quaternion norms and bad normals: state finite after every frame, the rejections counted, recovery
    tests: [estimation_robustness]

  # Requirements for steepwalk::gait, the static walk's motion generation (helper "gait"; IDs SW-GAIT-001 … 099).
  # The lead merges this draft into spec/requirements.yaml. Readings of the paper: docs/gait.md.
  - id: SW-EST-016
    statement: >-
      Leg odometry treats each stance foot as a rigid sphere of radius r rolling without slip: the contact point
      stays where the foot touched down and the centre moves by r (e × n), e the rotation vector of the lowerleg
      since touchdown, with velocity ω_l × r n; the slip speed is that of the contact point.
    source: "issue 3 §2 (distance within 2 %); the simulated foot is a rigid sphere (issue 4)"
    verification: "test: synthetic walks whose feet roll (fixed point of IK and rolling); 2.5 m groove walk in the simulator (docs/performance.md, summary.json: 1.046 m estimated vs 1.041 m true over 1 m)"
    tests: [estimation_odometry, estimation_odometry_groove_length]

  - id: SW-GAIT-001
    statement: >-
      StaticWalk runs the state machine of Fig. 4: move-CoM for t_mcom (4 s), unload for t_load (2.5 s), swing (t_sw =
      2 s nominal, ended by contact or by the search), load for t_load (2.5 s), then the next leg of
      ControllerConfig::gait_sequence (RH, RF, LH, LF); phase() reports the sw_phase values stand 0, move-CoM 1,
      unload 2, swing 3, load 4, and swing_leg() the leg of the current step.
    source: "paper Sec. 3, Fig. 4, Table 1, Appendix A (gait sequence); issue 5 §1"
    verification: "test: gait_unit state_machine_timings_and_sequence times every phase on a kinematic robot at 1 kHz"
    tests: [gait_unit]
  - id: SW-GAIT-002
    statement: >-
      In move-CoM the desired CoM follows a 5th-order polynomial from the current desired CoM state (position,
      velocity, acceleration) to the target at rest in t_mcom, and its position, velocity and acceleration are written
      to ControlInput::desired every tick; the desired base orientation is the start yaw with zero roll and pitch and
      zero angular velocity and acceleration.
    source: "paper Sec. 3.1 (minimum-jerk spline), Sec. 4.2.1 (base horizontal)"
    verification: >-
      test: gait_unit min_jerk_spline_meets_its_boundary_conditions (boundary states, 15/8 Δ/T peak speed,
      derivative) and com_target_placement_and_spline (start, end at rest, peak speed, R_d = I)
    tests: [gait_unit]
  - id: SW-GAIT-003
    statement: >-
      The CoM target of a step lies at stability_margin_m (d = 0.09 m) from the midpoint of the largest edge of the
      horizontal support triangle of the three future stance contacts, along that edge's inward normal, at the current
      desired CoM height; it is walked towards the support region's centroid until it lies region_margin_m inside the
      region polygon; then the 3-foot GRF QP (control::GrfOptimizer) must hold the weight there (certified, residual
      ≤ target_check_residual·m g), otherwise the target moves towards the centroid, each move counted.
    source: "paper Sec. 3.1, Fig. 5 and Fig. 10; issue 5 §1 (check before unloading); reading in docs/gait.md"
    verification: >-
      test: gait_unit com_target_placement_and_spline recomputes the distance to the edge and the perpendicular
      through its midpoint, and checks forces_exist() true at the target and false far outside
    tests: [gait_unit]
  - id: SW-GAIT-004
    statement: >-
      compute_support_region() returns the static-equilibrium region of the CoM over three contacts with friction
      pyramids (the controller's μ', tangents and normal bounds) by Bretl & Lall's iterative projection (LPs max dᵀc
      over forces and CoM, solved by a fixed-size two-phase simplex): a convex counter-clockwise polygon whose every
      vertex carries forces satisfying Σf = m g ẑ, zero moment about the CoM and the pyramid and bound rows, with
      outer − inner area ≤ the tolerance; on flat ground it is the contact triangle for any μ; on slopes it shrinks
      with μ and is reported infeasible below the slope's friction angle.
    source: "paper Sec. 3.1 and its ref. [3] (Bretl & Lall 2008); issue 5 §1"
    verification: >-
      test: gait_support_region — the triangle oracle (flat, μ 0.05 and 50), a 30° slope (μ 1 > 0.6 > infeasible at
      0.5), the 50° groove with both pyramids cross-checked with the controller's QP inside and 3 cm outside, and a
      RapidCheck property over random feet, normals and μ (vertex equilibria, convexity, containment on flat ground,
      monotone in μ)
    tests: [gait_support_region]
  - id: SW-GAIT-005
    statement: >-
      reset(), walk(), halt(), update() and the queries are noexcept and allocate nothing (the support-region LPs and
      the target QP checks included); time comes only from GaitInput::time_s; the constructor sizes everything (the
      configurations are validated once, by the tick).
    source: "docs/architecture.md real-time rules; brief of the gait helper"
    verification: "test: gait_unit update_allocates_nothing runs 12 s of walking (a whole step) under AllocationGuard"
    tests: [gait_unit]
  - id: SW-GAIT-006
    statement: >-
      During unload the swing leg stays in stance while its f_max follows a minimum-jerk spline from the estimated
      normal force at the start of the unload to 0 in t_load, with f_min ramped to 0 with it, written every tick; the
      other legs keep f_min_N and f_max = f_max_mass_multiple·m.
    source: "paper Sec. 3.2; issue 5 §1"
    verification: "test: gait_unit unload_and_load_ramps compares every tick with the min-jerk formula"
    tests: [gait_unit]
  - id: SW-GAIT-007
    statement: >-
      At touchdown the leg returns to stance and during load its f_max follows a minimum-jerk spline from 0 to
      10·m N in t_load (f_min from 0 to f_min_N), written every tick.
    source: "paper Sec. 3.2 (the 10m of the paper); issue 5 §1"
    verification: "test: gait_unit unload_and_load_ramps compares every tick with the min-jerk formula"
    tests: [gait_unit]
  - id: SW-GAIT-008
    statement: >-
      Driving the WholeBodyController (a pure function of its input) through lift-off and touchdown, the largest joint
      torque step between two ticks stays below 1 N m within 50 ms of lift-off and below 3 N m within 50 ms of
      touchdown, and the controller's slew limiter never engages.
    source: "paper Sec. 3.2 (no torque discontinuity when a contact breaks or makes); issue 5 §1"
    verification: >-
      test: gait_unit no_torque_jump_across_liftoff_and_touchdown (24 s, two steps, on the kinematic robot; measured
      0.015 N m and 1.7 N m); the closed loop reports its largest step too
    tests: [gait_unit]
  - id: SW-GAIT-009
    statement: >-
      The swing target is stepLoff (0.11 m) forward of the hip at the start of the swing along the walking direction
      projected on the plane of the foot's surface normal; the lateral and normal coordinates are those of the
      lift-off point.
    source: "paper Sec. 3.3 (step length w.r.t. the hip), Fig. 5; reading in docs/gait.md"
    verification: "test: gait_unit swing_shape_clearance_and_touchdown_point recomputes the target from the hip"
    tests: [gait_unit]
  - id: SW-GAIT-019
    statement: >-
      A halted walk is left with resume() only once the robot stands (not during a swing, nor after no-ground); the
      gait sequence then continues with the leg after the last completed step. The C ABI resumes a walk the caller
      asked for once the safety monitor is back to continue, towards the same estimated end distance.
    source: "issue 3 §3 (degraded: a clear way back); issue 5 §1"
    verification: "test: gait_unit resume_continues_the_sequence_after_a_halt"
    tests: [gait_unit]
  - id: SW-GAIT-010
    statement: >-
      The swing path (C² piecewise quintic through lift-off, via-point and pre-touchdown knots) reaches the step height
      stepH along the surface normal at the via point, stays above the lift-off plane until the end, never moves
      backwards, ends at the target moving along −n at the search speed; the swing joint references are the model's
      IK of the desired foot position in B, with rates J⁻¹ṗ_B.
    source: "paper Sec. 3.3, Fig. 5"
    verification: "test: gait_unit swing_shape_clearance_and_touchdown_point (heights, FK of the references = path)"
    tests: [gait_unit]
  - id: SW-GAIT-011
    statement: >-
      From the via point on, an estimated normal force above touchdown_force_N ends the swing (early touchdown,
      counted) and starts the load; a force before the via point does not.
    source: "paper Sec. 3.3 (stop early on contact during the downward motion), Sec. 4.1 (force threshold)"
    verification: "test: gait_unit early_touchdown_ends_the_swing, contact_before_the_apex_is_ignored"
    tests: [gait_unit]
  - id: SW-GAIT-012
    statement: >-
      Without contact at the end of the nominal swing the foot moves along −n at search_speed_m_s until contact, the
      search limit, the IK workspace limit or σ_min(J_foot) < sigma_min_stop_m; the last three raise the latched
      no-ground event: the leg stays in the air (never loaded), the walk ends, the phase is stand, walk() is refused
      until reset(). StaticWalk::search_stop() names which of the three ended it; each can end a search on its own.
    source: "paper Sec. 3.3 (searching motion, σ_min guard); issue 5 §1 (no ground is a defined event)"
    verification: >-
      test: gait_unit no_ground_search_is_a_defined_event (constant speed, ends at the default search limit, latching);
      a_long_search_ends_at_the_sigma_min_guard (a 1 m limit: the reach ends it with the default guard, σ_min 0.054 at
      HyQ's knee limit; a 0.08 guard ends it earlier with the held reference above and the reachable next one below
      the threshold)
    tests: [gait_unit]
  - id: SW-GAIT-013
    statement: >-
      halt() stops the walk safely: a move-CoM goes to stand without a velocity jump, an unloading leg is loaded again
      without swinging, a swinging leg finishes (touchdown or search) and loads; then stand, with the CoM splined to
      the four feet's centroid; walk() is refused until reset().
    source: "brief of the gait helper; issue 5 §1"
    verification: "test: gait_unit halt_finishes_the_step_then_stands (the three cases)"
    tests: [gait_unit]
  - id: SW-GAIT-014
    statement: >-
      walk(d) starts a walk of d metres along the start heading, or extends a running one by d; it refuses a
      negative or non-finite d; the walk ends at the end of the step in which the estimated forward CoM travel reaches
      the target, and the robot stands.
    source: "issue 5 §1 (sw_walk(distance), stop when the estimated distance is reached)"
    verification: "test: gait_unit walk_distance_and_arguments"
    tests: [gait_unit]
  - id: SW-GAIT-015
    statement: >-
      GaitConfig::validate() (also called by the StaticWalk constructor, with ControllerConfig::validate()) throws
      std::invalid_argument naming the key, its value and the allowed range of the first bad parameter.
    source: "common rules (configuration-time validation)"
    verification: "test: gait_unit gait_config_validation_names_the_key"
    tests: [gait_unit]
  - id: SW-GAIT-016
    statement: >-
      With height_correction (default on), during load the desired CoM height is splined (minimum jerk, t_load) to
      h_d = height_m above the mean foot-centre height of the four feet.
    source: "paper Sec. 3.4, eq. 12 (h_d measured at the CoM); reading in docs/gait.md"
    verification: "test: gait_unit height_correction_during_load (every tick against the formula; off keeps z)"
    tests: [gait_unit]
  - id: SW-GAIT-017
    statement: >-
      In the simulator on flat ground, fed from ground truth, StaticWalk + WholeBodyController walk 0.5 m and stand:
      true CoM progress ≥ 0.45 m, |roll|, |pitch| < 20°, stance-foot slip ≤ 2 cm, every tick ok.
    source: "brief of the gait helper (closed loop); issue 5 §3 criteria"
    verification: "test: gait_closed_loop flat_ground_half_metre (release-only; prints the real-time factor)"
    tests: [gait_closed_loop]
  - id: SW-GAIT-018
    statement: >-
      In the simulator's 50° groove (controller μ 0.5, wall μ 1.0, URDF torque limits), with the paper's controller
      settings and again with the controller's torque-limit rows on, one full gait cycle (46 s) makes forward progress
      (> 0.08 m) with |roll|, |pitch| < 20°, base drop < 0.15 m and stance-foot slip ≤ 2 cm.
    source: "paper Sec. 4.2; brief of the gait helper (closed loop)"
    verification: "test: gait_closed_loop groove_50_deg_one_gait_cycle and ..._torque_rows (release-only)"
    tests: [gait_closed_loop]

  # Requirements for the groove-walk harness, `steepwalk groove`, scripts/run-groove and the report (helper
  # "harness"; IDs SW-HARN-001 … SW-HARN-099). The lead merges this draft into spec/requirements.yaml.
  - id: SW-HARN-001
    statement: >-
      steepwalk::harness::run_walk closes the loop simulator → sw_sensors → sw_step → joint torques → simulator at
      1 kHz and drives the controller only through the C ABI (sw_create, sw_set_terrain, sw_walk, sw_step,
      sw_get_telemetry[_ext], sw_get_counters, sw_destroy); the library steepwalk_harness links exactly steepwalk::sim,
      steepwalk::model and steepwalk::steepwalk. The controller is given the operator's terrain (the normal of the
      terrain feature under each foot, rotated by the configured normal error, and the controller's μ) and the walk
      distance; a controller answering SW_ERR_NOT_READY to sw_walk is a failed run, not a crash or a hang (the harness
      asks again once a second; the judge fails the distance criterion).
    source: "issue 5 §2–§3 (\"drive the controller only through the C ABI, as other simulators will\")"
    verification: >-
      test — harness_stand runs closed-loop stands through the ABI and a walk refused by a latched safety stop
      (a_refused_walk_fails_the_distance_criterion); inspection — run.cpp is the
      only harness source calling sw_*, and spec_module_graph (check_module_graph.py) allows only sim, model and
      steepwalk for steepwalk_harness
    tests: [harness_stand]
  - id: SW-HARN-002
    statement: >-
      The judge measures forward travel as the simulator's true base x at the end minus at the start (the heading at
      start is +x) and passes the distance criterion when it is ≥ distance − 0.05 m; the controller's estimate
      (sw_telemetry.distance_walked_m) is reported next to it but never judged.
    source: "issue 5 §3 (\"Passes means\": true forward travel ≥ the distance − 0.05 m; judged from ground truth)"
    verification: "test — harness_unit scripts travels of distance − 0.051 m (fail) and − 0.049 m (pass)"
    tests: [harness_unit]
  - id: SW-HARN-003
    statement: >-
      The judge declares a fall, with its time and reason, at the first tick with |roll| ≥ 20° or |pitch| ≥ 20° (Z-Y-X
      angles of the true base orientation) or the base more than 0.15 m below its start height; run_walk then
      simulates linger_s (1 s) more and ends the run.
    source: "issue 5 §3 (no fall: |roll|, |pitch| < 20°, base never more than 0.15 m below its start height)"
    verification: "test — harness_unit scripts a roll of 20.5°, a pitch of −21° and a drop of 0.151 m (each detected at the scripted tick) and 19.9°/0.149 m (not a fall)"
    tests: [harness_unit]
  - id: SW-HARN-004
    statement: >-
      The judge records each foot's slip during each stance — the simulator's largest tangential displacement of the
      foot's contact point since touchdown (Simulator::foot_slip_m), closed at each lift-off and at the end of the
      run — and fails the slip criterion when any stance exceeds 2 cm; it also records the first time a foot in
      contact exceeds 2 cm.
    source: "issue 5 §3 (each foot's slip during each stance ≤ 2 cm); issue 4 (slip definition)"
    verification: >-
      test — harness_unit scripts a 3 cm slip that ends at a lift-off (recorded with that lift-off's time, first
      violation while sliding), a 1.99 cm slip (passes), and feet of a PD-held robot sliding down a single 50° plane
      with μ = 1 in the simulator (detected)
    tests: [harness_unit]
  - id: SW-HARN-005
    statement: >-
      The judge fails the link-contact criterion when any of the simulator's non-foot contact spheres (thigh and shin
      capsules, trunk box corners; sim/contact.hpp) touches the terrain, and names the spheres and the first time.
    source: "issue 5 §3 (no shin, thigh or trunk contact with the walls)"
    verification: "test — harness_unit scripts an LF shin contact and places the simulated trunk in the ground"
    tests: [harness_unit]
  - id: SW-HARN-006
    statement: >-
      From the controller's outputs the judge fails a run with any SW_SAFE_STOP, with fewer than 99.9 % of sw_step
      calls returning SW_OK, or with any tick whose telemetry qp_status is not solved (certified); it counts statuses,
      phases and the ticks of every fault bit.
    source: "issue 5 §3 (no SW_SAFE_STOP, ≥ 99.9 % of ticks SW_OK, every QP solve certified)"
    verification: "test — harness_unit scripts degraded ticks at exactly 99.9 % (pass) and one more (fail), an uncertified QP tick, fault bits and a safe stop"
    tests: [harness_unit]
  - id: SW-HARN-007
    statement: >-
      The judge measures the minimum friction-cone margin μ f_n − |f_t| of the simulated contact forces on the true
      circular cone (simulator μ, true terrain normal) and of the controller's desired forces on its own cone
      (controller μ, the normals it was given), over stance legs with f_n ≥ 20 N; the feedback ratio
      ∫|τ_PD|dt / ∫|τ|dt over the stance legs' joints (telemetry_ext.tau_pd_Nm, sw_command.tau_Nm); the time each joint
      is commanded at or beyond the model's torque limit; QP statistics (status counts, iterations, KKT, wrench
      residual) and the wall time of sw_step measured outside the call (mean, p50, p99, max).
    source: "issue 5 §2 (headline numbers); paper Sec. 4.2.2 (feedback ratio, Fig. 8–9)"
    verification: "test — harness_unit checks the margins of a force 30° off its normal, a force below 20 N left unscored, the ratio of scripted torques and 3 ms of saturation"
    tests: [harness_unit]
  - id: SW-HARN-008
    statement: >-
      With an output directory a run writes sim.csv (the simulator's own log) and controller.csv (the telemetry next
      to the truth: desired/estimated/true CoM, base position and rpy, desired, estimated and simulated GRFs with their
      normal and tangential parts, phase, swing leg, status, faults, QP figures, stance and contact flags, τ_PD and τ)
      at 100 Hz with the documented headers, and summary.json with at least pass, distance_m, distance_est_m,
      max_stance_slip_m, slip_per_foot_m, fell, min_cone_margin_N, min_cone_margin_des_N, feedback_ratio,
      realtime_factor, wall_s, sim_s, the criteria, QP statistics, saturation per joint, fault counts and the options.
    source: "issue 5 §2 (CSV logs 100 Hz, summary.json keys)"
    verification: "test — harness_cli_schema runs a 2 s groove stand and checks every key and type, the CSV headers, row counts and 10 ms spacing"
    tests: [harness_cli_schema]
  - id: SW-HARN-009
    statement: >-
      scripts/report/make_report.py writes a self-contained report.html (no external references) with the paper's
      Fig. 6 (CoM tracking), Fig. 7 (base orientation), Fig. 8 (LF desired vs estimated GRFs) and Fig. 9 (all GRFs
      against the friction-cone bounds for μ 0.5 and 1.0) made from the run and embedded as base64 PNGs, a table of the
      run's options, a table of the criteria with the requirement ID of each, and the headline numbers, among them the
      slowest sw_step with its tick index and time (summary.json tick_time_us max_tick, max_time_s) and whether it was
      the tick's work or the machine: from that tick's instruction count when tick_instructions.txt
      (scripts/callgrind-walk --ticks-out) lies beside the run, else the command that counts it; `steepwalk groove`
      runs it unless --no-report.
    source: "issue 5 §2 (report.html, self-contained, Fig. 6–9, headline numbers); issue 12 §5 (IDs, options table, the sw_step maximum explained)"
    verification: "test — harness_cli_report checks four decodable PNG data URIs, no external src/href, the figure titles and table rows, the requirement IDs and the options table, the slowest tick's index and the verdict from a tick_instructions.txt"
    tests: [harness_cli_report]
  - id: SW-HARN-010
    statement: >-
      `steepwalk groove` takes --angle, --mu-sim, --mu-ctrl, --torque-limits on|off|lever, --noise on|off, --seed,
      --distance, --terrain flat|slope|slope-up|groove, --variant wbc|high-gain-pd|flat-normals|gravity-comp,
      --normal-error, --max-time, --out, --no-report, --quiet (and the truth perturbations), lists them in --help,
      shows progress on stderr (a bar on a terminal, a line per 10 % otherwise) and exits 0 on pass, 1 on fail, 2 on a
      usage error.
    source: "issue 5 §2 (options, progress bar, exit code says pass/fail)"
    verification: "test — harness_cli_usage checks --help, nine bad command lines (exit 2 with the usage), an unfinished walk (exit 1, FAIL printed, summary pass = false) and the progress lines"
    tests: [harness_cli_usage]
  - id: SW-HARN-011
    statement: >-
      scripts/run-groove installs missing packages (scripts/install-deps), configures the release preset, builds only
      the CLI, runs build/release/src/cli/steepwalk groove "$@", prints where the report is and exits with the
      command's status.
    source: "issue 5 §2 (the README's main command)"
    verification: "inspection (automated) — harness_run_groove_script checks the script's syntax, steps, order and exit status statically (running it would rebuild build/release)"
    tests: [harness_run_groove_script]
  - id: SW-HARN-012
    statement: >-
      Through the C ABI, the controller holds HyQ for 5 s in the 50° groove (controller μ 0.5, wall μ 1.0, 150 N m
      torque limits, sensor noise) and on flat ground, and the run passes every stand criterion of the judge: no fall,
      slip < 5 mm, no link contact, no safe stop, 100 % SW_OK, every QP certified, simulated forces inside the true
      cone, no foot losing contact.
    source: "issue 5 §3 (acceptance criteria applied to a stand); Sec. 4.2 (the robot starts inside the groove)"
    verification: "test — harness_stand (two seeds in the groove, one on flat ground)"
    tests: [harness_stand]
  - id: SW-HARN-013
    statement: >-
      The truth can be perturbed per run — every link's mass and inertia scaled, the whole-robot CoM moved by a
      base-frame offset, the actuators' torque lag and the sensor delay set — while the controller keeps its nominal
      model; the controller's normals can be rotated about the groove axis (each wall steeper, or all rolled).
    source: "issue 5 §3 (seeds perturbing mass ±5 %, CoM ±1 cm, wall μ, torque lag, sensor delay; slope-estimate error 18°)"
    verification: "test — harness_unit checks mass × 1.05 and the CoM shift of the perturbed model exactly, and the normals' angles from vertical under both rotation modes"
    tests: [harness_unit]

  # Requirements for the fuzz targets (helper "fuzz"; IDs SW-FUZZ-001 … SW-FUZZ-099). Issue 3 §5 ("Start fuzz/").
  # The lead merges this draft into spec/requirements.yaml. How to run and read the targets: docs/fuzzing.md.
  # Every requirement is checked twice: by libFuzzer (scripts/fuzz, clang + ASan/UBSan; scripts/test, and so CI, runs
  # both targets with a fixed seed and a fixed input count: fuzz_qp 3 000, fuzz_abi 400) and by the replay ctests
  # below, which feed the checked-in seed corpus through the same invariant code compiled with g++.
  - id: SW-FUZZ-001
    statement: >-
      For any QP decoded from bytes (n ≤ 12, m ≤ 20; H PD, PSD, low rank, indefinite, asymmetric or ill-conditioned;
      bounds finite, absent (±inf, |b| ≥ 1e20) or NaN; lo > hi; non-finite and huge entries) every steepwalk::qp
      solver instantiation (Dynamic, <12, 20> with and without the fast path, <9, 15>) returns without a crash or
      undefined behaviour, with a status of the enum, a NUL-terminated message and a finite objective.
    source: "issue 3 §5 (fuzz target building a QP from bytes; no crash, statuses consistent)"
    verification: "test — fuzz_qp under ASan/UBSan (scripts/fuzz); fuzz_qp_regression replays the seed corpus"
    tests: [fuzz_qp_regression]
  - id: SW-FUZZ-002
    statement: >-
      Invalid input (decided by the fuzzer from the data: a non-finite entry of H, g or C, |entry| > max_magnitude,
      a NaN bound, lo > hi with both present, H asymmetric beyond symmetry_tolerance·(1 + max|H|), n or m above the
      solver's capacity) gives kInvalidInput, and kInvalidInput is never returned for valid input.
    source: "solver.hpp Status::kInvalidInput; issue 3 §5 brief (invalid input ⇒ kInvalidInput, never kSolved)"
    verification: "test — fuzz_qp compares the status with its own judgement of every decoded problem"
    tests: [fuzz_qp_regression]
  - id: SW-FUZZ-003
    statement: >-
      kSolved ⇒ the KKT certificate of certificate.hpp, recomputed by the fuzzer in long double from (problem, x, y, z),
      holds: stationarity, primal feasibility, dual sign and complementarity each ≤ kkt_tolerance plus the bound on
      the error of evaluating that residual in double (γ_k·Σ|terms|, k the longest dot product); the reported kkt is
      ≤ kkt_tolerance and the reported objective equals ½xᵀHx + gᵀx to 1e-12 of its scale.
    source: "certificate.hpp (scaled KKT residuals); issue 3 §5 brief (certificate holds when recomputed)"
    verification: "test — fuzz_qp recomputes the certificate independently of certificate.cpp after every solve"
    tests: [fuzz_qp_regression]
  - id: SW-FUZZ-004
    statement: >-
      kPrimalInfeasible ⇒ (y, z) is a Farkas certificate verified independently by the fuzzer (not all zero, no
      multiplier on an absent bound, ‖Cᵀy + z‖ and the bound sum within the tolerances of check_farkas);
      kUnbounded ⇒ direction() is a verified ray (H d ≈ 0, gᵀd < 0, in the recession cone) and H is not clearly
      positive definite.
    source: "certificate.hpp (FarkasCheck, RayCheck)"
    verification: "test — fuzz_qp verify_farkas / verify_ray after every such status"
    tests: [fuzz_qp_regression]
  - id: SW-FUZZ-005
    statement: >-
      The convexity verdict agrees with the eigenvalues of H computed by the fuzzer (Eigen's SelfAdjointEigenSolver):
      min eig < −1e-7·max|eig| ⇒ kNonConvex; kNonConvex ⇒ min eig < −1e-11·max|eig| and Result::min_eigenvalue equals
      the computed one to 1e-8·max|eig|; min eig > 1e-7·max|eig| ⇒ never kNonConvex.
    source: "solver.hpp Status::kNonConvex (nonconvex_tolerance relative to ‖H‖)"
    verification: "test — fuzz_qp facts_of() eigenvalues vs the status"
    tests: [fuzz_qp_regression]
  - id: SW-FUZZ-006
    statement: >-
      x, y, z and direction() are finite after every solve, whatever the status, and have the problem's sizes
      (n, m, n, n) whenever the problem fits the solver; every active-set entry indexes a constraint of the problem.
    source: "solver.hpp Result (always fully written); issue 3 §5 brief (x finite whenever a point is returned)"
    verification: "test — fuzz_qp solve_and_check()"
    tests: [fuzz_qp_regression]
  - id: SW-FUZZ-007
    statement: >-
      Solving the same problem again with warm start gives a consistent status: kInvalidInput and kNonConvex
      reproduce exactly; kSolved is never paired with kUnbounded, nor kPrimalInfeasible with kUnbounded; kSolved is
      paired with kPrimalInfeasible only when the two certificates are consistent within their tolerances (the
      problem's feasibility is undecidable at kkt_tolerance: −gap ≤ Σ|y_k|·tol·P_k + Σ|z_j|·tol·(1 + |x_j|) +
      |(Cᵀy + z)ᵀx| + rounding, P_k the KKT certificate's per-row scale); with the automatic iteration limit a
      certified cold solve certifies again from its own active set, or its warm solve certifies infeasibility under
      that same condition.
    source: "solver.hpp solve(warm_start): the answer equals a cold start's"
    verification: >-
      test — fuzz_qp run(): cold, then warm, on the same solver object; the replay of
      corpus/fuzz_qp/cancelling_1e12_components_undecidable (both answers certified); self_check_undecidable (a 1e-10
      gap is excused at tolerance 1e-9, a 1e-6 gap and a gap of 1 are not)
    tests: [fuzz_qp_regression]
  - id: SW-FUZZ-008
    statement: >-
      The dynamic solver and the fixed instantiations (with the fast path on or off) give consistent statuses on the
      same problem (as in SW-FUZZ-007), and two certified answers of a strictly convex problem with condition ≤ 1e4
      agree: ‖x₁ − x₂‖∞ ≤ 10·√(kkt_tolerance·cond)·(1 + ‖x‖∞).
    source: "solver.hpp (fast path returns the same optimum or hands over); uniqueness of a strictly convex optimum"
    verification: "test — fuzz_qp run(): the chosen solver vs a fresh Solver<Dynamic>"
    tests: [fuzz_qp_regression]
  - id: SW-FUZZ-009
    statement: >-
      A neighbouring problem (g perturbed by 1e-3 of the data scale) warm-started from the previous solve satisfies
      SW-FUZZ-001 … 006 and is consistent with a cold solve of it (the controller's tick-to-tick use).
    source: "issue 3 §1 (QP solved every tick, warm-started); solver.hpp warm start"
    verification: "test — fuzz_qp run() with the perturbed re-solve bit"
    tests: [fuzz_qp_regression]
  - id: SW-FUZZ-020
    statement: >-
      Any sequence of C-ABI calls decoded from bytes (sw_create/sw_destroy, sw_set_terrain with valid, tilted,
      per-leg, zero, non-unit or non-finite normals and μ zero, negative, NaN, inf or huge, sw_walk with fuzzed
      distances, sw_step with sensor frames from the standing frame with fuzzed fields — NaN, ±inf, ±1e300, offsets,
      raw bit patterns — and time going backwards, stalling, jumping or non-finite, sw_estop, sw_clear_faults,
      sw_get_telemetry[_ext], sw_get_counters, NULL controller/argument pointers, the name functions) runs without a
      crash, undefined behaviour or leak, and every return value is a defined sw_status.
    source: "issue 3 §4 (NULL pointers, bad normals, μ ≤ 0, NaN anywhere → documented status, nothing crashes), §5"
    verification: "test — fuzz_abi under ASan/UBSan (scripts/fuzz); fuzz_abi_regression replays the seed corpus"
    tests: [fuzz_abi_regression]
  - id: SW-FUZZ-021
    statement: >-
      Whenever out is not NULL, sw_step overwrites every field of sw_command (pre-filled by the fuzzer with a
      sentinel pattern): status equals the return value, phase is a sw_phase, swing_leg is in −1…3, faults has only
      bits below SW_NUM_FAULT_BITS, and all twelve torques are finite with |τ| ≤ 150 N m; also for sw_step(NULL, ...).
    source: "issue 3 §4 (writes every field of out, on errors too; finite torques)"
    verification: "test — fuzz_abi check_command() after every sw_step"
    tests: [fuzz_abi_regression]
  - id: SW-FUZZ-022
    statement: >-
      Until sw_set_terrain has returned SW_OK, sw_step returns SW_ERR_NOT_READY (or SW_ERR_INVALID_ARGUMENT when s or
      out is NULL) and sets SW_FAULT_NOT_READY; afterwards it never returns SW_ERR_NOT_READY nor sets that bit, and
      sw_step(c, NULL, out) returns SW_ERR_INVALID_ARGUMENT.
    source: "issue 3 §4 (before sw_set_terrain succeeds, sw_step returns SW_ERR_NOT_READY); steepwalk.h fault bits"
    verification: "test — fuzz_abi check_step() tracks readiness from the calls it made"
    tests: [fuzz_abi_regression]
  - id: SW-FUZZ-023
    statement: >-
      For every non-negative sw_step status, SW_SAFE_STOP ⇔ (SW_FAULT_DAMPING or SW_FAULT_LATCHED set), and
      SW_FAULT_DAMPING ⇒ SW_PHASE_SAFE; SW_ERR_INVALID_ARGUMENT ⇒ SW_FAULT_INVALID_INPUT.
    source: "steepwalk.h (severity actions; SW_FAULT_* documentation)"
    verification: "test — fuzz_abi check_step()"
    tests: [fuzz_abi_regression]
  - id: SW-FUZZ-024
    statement: >-
      After sw_estop returns SW_OK, every sw_step of a ready controller (other than an argument error) returns
      SW_SAFE_STOP with SW_FAULT_LATCHED and SW_FAULT_ESTOP until sw_clear_faults returns SW_OK; sw_estop on a
      controller always returns SW_OK, sw_clear_faults SW_OK or SW_ERR_NOT_READY.
    source: "steepwalk.h (sw_estop latches until sw_clear_faults)"
    verification: "test — fuzz_abi estop/clear_faults operations and check_step()"
    tests: [fuzz_abi_regression]
  - id: SW-FUZZ-025
    statement: >-
      sw_set_terrain never accepts a NULL terrain, a normal with a non-finite component, a zero normal, or μ that is
      not a finite positive number; every call on a controller that returns an error is counted in terrain_rejected.
    source: "issue 3 §4 (non-unit or zero normals, μ ≤ 0, NaN → the documented status; the counters say what happened)"
    verification: "test — fuzz_abi set_terrain() modes 3, 5, 7 and the μ specials"
    tests: [fuzz_abi_regression]
  - id: SW-FUZZ-026
    statement: >-
      sw_get_counters equals the fuzzer's own count of the calls it made: steps, each status_* (by the returned
      status), terrain_rejected exactly; fault_ticks[k] between the ticks seen with bit k and that plus the ticks
      stepped without out; qp_solves and qp_fallbacks monotonic and ≤ steps.
    source: "steepwalk.h sw_counters; issue 3 §4 (the counters say what happened)"
    verification: "test — fuzz_abi check_counters() at fuzzed points and at the end of every input"
    tests: [fuzz_abi_regression]
  - id: SW-FUZZ-027
    statement: >-
      sw_walk rejects a non-finite or negative distance (error status); NULL controllers give SW_ERR_INVALID_ARGUMENT
      from sw_set_terrain, sw_walk, sw_step, sw_estop, sw_clear_faults, sw_get_telemetry[_ext] and sw_get_counters,
      and so do NULL output pointers of the getters.
    source: "issue 3 §4 (NULL pointers → the documented status)"
    verification: "test — fuzz_abi walk(), null_step() and the NULL variants of every getter"
    tests: [fuzz_abi_regression]
  - id: SW-FUZZ-028
    statement: >-
      sw_get_telemetry and sw_get_telemetry_ext with valid pointers return SW_OK and write finite estimates, forces,
      residuals and torques (whatever sensor data came before), contact and stance flags in {0, 1}, torque limits in
      [0, 150] N m; the name functions return non-empty NUL-terminated strings for any argument, and sw_status_name
      knows every defined status.
    source: "steepwalk.h sw_telemetry / sw_telemetry_ext; name functions are pure"
    verification: "test — fuzz_abi telemetry(), telemetry_ext(), names()"
    tests: [fuzz_abi_regression]

  - id: SW-HARN-014
    statement: >-
      Acceptance (issue 5 §3), judged from the simulator's ground truth with the controller driven only through the
      C ABI: HyQ walks 2.5 m in the 50° groove (controller μ 0.5, wall μ 1.0, 150 N m limits, sensor noise, torque
      limits as QP rows) with truth perturbations (mass ±5 %, CoM ±1 cm, wall μ 0.8–1.2, torque lag 2–10 ms, 0–2 ms
      sensor delay) for seeds 1–10 (SW-HARN-100); flat ground 2 m; the three baselines stand on flat ground
      (positive controls), baseline (2) walks 2 m there, and at 50° each slips first and then falls.
    source: "issue 5 §3"
    verification: "test: ctest -L acceptance (Release); each ctest runs one Boost test case and fails when it checked no assertion"
    tests: [harness_accept_flat2, harness_accept_groove50_seed1, harness_accept_groove50_seed2, harness_accept_groove50_seed3, harness_accept_groove50_seed4, harness_accept_groove50_seed5, harness_accept_groove50_seed6, harness_accept_groove50_seed7, harness_accept_groove50_seed8, harness_accept_groove50_seed9, harness_accept_groove50_seed10, harness_accept_baseline-high-gain-pd, harness_accept_baseline-flat-normals, harness_accept_baseline-gravity-comp]
  - id: SW-HARN-015
    limitation: true
    statement: >-
      Known limitations, registered with their numbers and causes (so that a fix and a regression both show): with
      HyQ's 150 N m limits the 60° groove walk stalls in its first gait cycle (< 0.1 m, < 95 % SW_OK, no fall, no slip
      over 2 cm) with the torque limits in the cost and as hard rows; the 50° walk with the lever torque model
      reaches the distance and passes every criterion but the SW_OK share (< 96 %).
    source: "issue 5 §3 (the 60° and lever walks, reported); the gait's CoM targets are blind to the torque limits"
    verification: >-
      test: harness_accept_groove60-limits-on, harness_accept_groove50-lever assert the failing criteria and the
      fault bits that make them (the non-OK ticks by cause)
    tests: [harness_accept_groove60-limits-on, harness_accept_groove50-lever]
  - id: SW-HARN-016
    statement: >-
      With an output directory a run writes plans.csv (one row per move-CoM target, %.17g) and, with
      RunOptions::grf_log, grf.bin (every controlled tick's GRF record: forces per tick, the rows of a leg whenever
      they change; format in certificate_log.hpp); harness::read_plans and read_grf_log read them back bit for bit and
      refuse a truncated or foreign file naming the file and the line or byte offset. The acceptance walks write both.
    source: "issue 14 §2 (the acceptance walks' logs)"
    verification: >-
      test: harness_unit certificate_logs_round_trip_and_refuse_damage; harness_stand
      a_walk_logs_every_target_and_every_grf_record
    tests: [harness_unit, harness_stand]
  - id: SW-HARN-017
    statement: >-
      With an output directory a run writes swings.csv: its terrain (kind and angle) on the first line, then every
      5 ms of every swing the swing number, leg, time, time into the swing, the true base pose, the controller's
      joint references and the true joint angles (%.17g); harness::read_swings reads it back and refuses a foreign or
      damaged file naming the line.
    source: "issue 14 §3 (the swings of the acceptance walks, for the collision checks)"
    verification: "test: verification_swing_collision reads the logs of the acceptance walks and of its own walks"
    tests: [verification_swing_collision]

  # Requirements of helper "walk3" (issue 5 §3: the failing groove acceptance scenarios), to be merged into
  # spec/requirements.yaml by the lead.
  - id: SW-GAIT-100
    statement: >-
      The swing-leg joint law scales its feedback by the leg's joint-space inertia, τ_pd = M(q)[ω²(q_ref − q) +
      2ζω(q̇_ref − q̇)] (ControllerConfig swing_gains = inertia_scaled, swing_bandwidth_rad_s ω = 25 rad/s,
      swing_damping_ratio ζ = 1 by default), with M(q) of the leg's three links computed from the model; the paper's
      K_sw, D_sw on every joint (Table 1) stays selectable (swing_gains = joint_pd). Bad values are rejected at
      configuration time naming the key.
    source: >-
      Paper eq. 10 and Table 1 (K_sw = 300, D_sw = 6); issue 5 §3 (robust to actuator lag 2–10 ms and 0–2 ms sensor
      delay). Rationale: K_sw, D_sw on HyQ's shin (0.026 kg m² about KFE) make a ≈ 107 rad/s knee loop whose damping
      term crosses over at ≈ 230 rad/s, far beyond a 10 ms torque lag's bandwidth (docs/gait.md, "Swing-leg control").
    verification: >-
      test: control_swing checks M(q) against the simulator's independent CRBA (50 random poses × 4 legs, relative
      error < 1e-9), both laws' torques through the controller, configuration keys and messages, no allocation.
    tests: [control_swing]
  - id: SW-GAIT-101
    statement: >-
      The swing-leg torque includes the leg's inverse dynamics along its path as feed-forward, τ_ff = g(q) + M(q) q̈_ref
      (swing_feedforward, on by default); the gait supplies q̈_ref = J⁻¹(R_WBᵀ p̈_W − J̇ q̇_ref) from the swing spline's
      acceleration (ControlInput::qdd_swing_ref, zero on stance legs and during the search).
    source: "Paper Sec. 3.3 (minimum-jerk swing path), eq. 10; issue 5 §3"
    verification: >-
      test: control_swing swing_laws_through_the_controller (τ_ff = g + M q̈_ref with and without the flag); gait_unit
      swing_acceleration_reference_is_the_rate_derivative (q̈_ref against central differences of q̇_ref, ≤ 2 % of peak)
    tests: [control_swing, gait_unit]
  - id: SW-GAIT-102
    statement: >-
      With the default swing law, the swing-leg loop (M(q) at the stand pose, first-order torque lag T, sensor delay d,
      1 kHz control) converges for every T ∈ {2, 5, 7.8, 10, 12} ms and d ∈ {0 … 3} ms, where the paper's K_sw = 300,
      D_sw = 6 diverge at T = 10 ms, d = 2 ms.
    source: "issue 5 §3 truth perturbations (torque lag 2–10 ms, sensor delay 0–2 ms); the seeds 5, 8, 9 failure"
    verification: "analysis (as a test): control_swing swing_loop_is_stable_under_actuator_lag"
    tests: [control_swing]
  - id: SW-GAIT-103
    statement: >-
      Bumpless stance entry: when a leg enters stance, the offset between its foot and the Sec. 3.1 stance reference is
      latched and faded out with a minimum-jerk blend over stance_entry_blend_s (2.5 s = t_load by default; 0 = off),
      so the just-touched, unloaded foot has no PD error and is not dragged along the surface by a CoM tracking error;
      after the blend the reference is the plain Sec. 3.1 one.
    source: >-
      Paper Sec. 3.1–3.2 (stance references, load phase); issue 5 §1 (no torque jumps at touchdown). Rationale: with a
      5 % mass error the CoM settles ≈ 6 mm off its desired height against K_pcom,z = 500 N/m, which pulled each new
      stance foot up (or pushed it down) its wall by that much, step after step (seed 5 climbed 15 cm in 300 s, seed 8
      sank 5 cm and then saturated LF HAA).
    verification: "test: control_swing stance_entry_starts_at_the_foot (entry error < 1e-9 rad with the blend, > 0.01 rad without)"
    tests: [control_swing]
  - id: SW-GAIT-104
    statement: >-
      With torque_limit_constraints, the GRF QP's torque rows bound |τ_ff,i| by torque_limit_row_fraction (0.9 by
      default) of τ_max(q), leaving headroom for the joint feedback and the actuator's lag before the output clamp.
    source: "Paper Sec. 5.3 (torque limits); issue 5 §3 (seed 8: LF HAA held at the 150 N m clamp by the rows alone)"
    verification: "test: control_wbc torque_limit_rows_bind_only_when_needed (|τ_ff| ≤ 0.9 τ_max when the rows bind)"
    tests: [control_wbc]
  - id: SW-HARN-100
    statement: >-
      Acceptance: the 50° groove walk of 2.5 m passes every criterion of issue 5 §3 for each of the seeds 1–10, each
      seed perturbing the truth (mass ±5 %, CoM ±1 cm, wall μ 0.8–1.2, torque lag 2–10 ms, 0–2 ms sensor delay, noise).
    source: "issue 5 §3"
    verification: "test: ctest -L acceptance (Release), harness_accept_groove50_seed1 … seed10"
    tests: [harness_accept_groove50_seed1, harness_accept_groove50_seed2, harness_accept_groove50_seed3,
            harness_accept_groove50_seed4, harness_accept_groove50_seed5, harness_accept_groove50_seed6,
            harness_accept_groove50_seed7, harness_accept_groove50_seed8, harness_accept_groove50_seed9,
            harness_accept_groove50_seed10]
  - id: SW-HARN-101
    statement: >-
      Acceptance: on a single 50° slope with μ = 1 (no static stand exists, Sec. 2) the robot starts where it is held,
      in the stand with the least base tilt the legs allow (1/100 steps of the plane's tilt: 29°, inside the
      controller's 30° attitude bound), and the controller detects from the wrench residual (not the QP status) that
      it cannot hold the robot: SW_FAULT_WRENCH_RESIDUAL ticks, degraded status or a safe stop, and a failed verdict.
      A fall is judged there as a tilt beyond 50° (start + 20°).
    source: "issue 5 §3 (single 50° slope); paper Sec. 2, Remark 4"
    verification: "test: ctest -L acceptance, harness_accept_slope50"
    tests: [harness_accept_slope50]

  # Requirements from helper "qp3" (degenerate vertices, iteration limit, warm-start robustness, fast-path cost;
  # IDs SW-QP-100 … SW-QP-119). To be merged into spec/requirements.yaml by the lead.
  - id: SW-QP-100
    statement: >-
      A strictly convex QP whose optimum is a degenerate vertex (more constraints active than the face can carry:
      rows that are linear combinations of other active rows, duplicated or negated rows, bounds that pin a variable
      with lo = hi, equality rows repeated by bounds, active rows with zero multiplier) is solved and certified
      (kkt <= 1e-9) by every instantiation (dynamic, <12,20> and <9,15>, with and without the fast path), cold and
      warm, at the known optimum; this includes the GRF problem with f_min = f_max = 0 on every foot.
    source: >-
      Issue 2 (solver correctness); fuzz finding grf_all_fmax_zero_nonfinite_x (the gait ramps f_max and f_min to
      zero on an unloading leg, paper Sec. 3.2). A dependent violated constraint whose value on the face, sum r_i b_i,
      satisfies it is round-off at a degenerate vertex and is set aside without stepping (src/qp/active_set.hpp).
    verification: >-
      test: RapidCheck properties on constructed degenerate optima and on unloaded GRF problems, plus the decoded
      fuzz finding (tests/qp/data/grf_all_fmax_zero_degenerate.qp); the fuzz input is in the replay corpus.
    tests: [qp_solver_degenerate, fuzz_qp_regression]
  - id: SW-QP-101
    statement: >-
      Settings::max_iterations is a hard limit: no solve (fast path or general path, any status) reports more
      active-set iterations (additions + drops, the start face included) than the limit; max-iterations is reported
      only with iterations equal to the limit.
    source: Issue 2 (real-time bound on the solve); report "3 allowed, more used".
    verification: "test: RapidCheck property with limits 1-12 on degenerate and GRF problems, and a unit case with 4 equalities and a limit of 3."
    tests: [qp_solver_degenerate]
  - id: SW-QP-102
    statement: >-
      No status carries a non-finite x, y or z: every published vector is finite (a non-finite entry from an
      overflow is replaced by 0 and the certificate judges what is left).
    source: SW-FUZZ-006; fuzz finding grf_all_fmax_zero_nonfinite_x (non-finite x with max-iterations).
    verification: "test: the degenerate properties assert finite outputs for every status; the fuzz target checks it on every solve."
    tests: [qp_solver_degenerate, fuzz_qp_regression]
  - id: SW-QP-103
    statement: >-
      A warm-started solve does not answer worse than a cold one: when the warm start ends uncertified, unbounded
      or at the iteration limit, the problem is solved again cold (a verified Farkas certificate is kept), so that a
      problem a cold start certifies is certified warm as well.
    source: solver.hpp ("the answer equals a cold start's"); fuzz findings illcond_warm_face_retry_cold and semidefinite_warm_ray_retry_cold (fuzz/corpus/fuzz_qp/).
    verification: "test: the fuzz replay corpus holds both inputs; the fuzz target asserts that cold solved implies warm solved."
    tests: [fuzz_qp_regression]

  # Requirements from helper "walk5" (the controller's torque-limit model; the 15° uphill walk; IDs SW-GAIT-120 … 139,
  # SW-HARN-130 … 139, SW-ABI-120 … 129). To be merged into spec/requirements.yaml by the lead.
  - id: SW-ABI-120
    statement: >-
      The sw_create configuration has a `model` section whose key `torque_limit_model` (urdf | lever | none, default
      urdf) selects the joint-torque limits of the controller's own robot model, and `cylinder_force_max_N` (0, 1e6]
      (default 3333 N) the lever model's F_max; every user of τ_max(q) in the controller (torque rows of the GRF QP, the
      command clamp and its saturation flags, the damping-only clamp, telemetry_ext.tau_max_Nm) uses it. An unknown key,
      an unknown model name, a non-scalar or a value out of range makes sw_create return NULL with a message naming
      model.<key>; so does a top-level key given twice (it would silently replace the first).
    source: "issue 5 §3 (60° groove with the limits off, 50° with the lever model): a real robot's controller knows its actuators"
    verification: "test: abi_misuse model_torque_limit_key_and_its_bad_values (bad values and a duplicate section rejected by name; tau_max of the clamp is 150 N m for urdf and the default, ≥ 1e4 for none, the lever arm's for lever and scales with F_max)"
    tests: [abi_misuse]
  - id: SW-HARN-130
    statement: >-
      harness::run_walk writes the run's torque-limit mode into the controller's configuration (model.torque_limit_model:
      none for --torque-limits off, lever for lever; nothing for the default urdf), so the controller bounds its torques
      by the limits of the actuators the simulated robot has; the text goes to sw_create_from_yaml and, when not empty,
      to the output directory's controller.yaml.
    source: "issue 5 §3; docs/groove.md (--torque-limits)"
    verification: "test: harness_stand the_torque_limit_mode_reaches_the_controller (controller.yaml per mode; a colliding model section fails creation); harness_accept_groove60-limits-off walks with the controller's limits off"
    tests: [harness_stand, harness_accept_groove60-limits-off]
  - id: SW-HARN-131
    statement: >-
      Acceptance: the 60° groove with the torque limits off (simulator and controller), 2.5 m, passes every criterion of
      the judge (the paper's simulation result).
    source: "issue 5 §3 (60° groove: with torque limits off it walks)"
    verification: "test: ctest -L acceptance, harness_accept_groove60-limits-off"
    tests: [harness_accept_groove60-limits-off]
  - id: SW-GAIT-120
    statement: >-
      Every CoM height target of the walk (the load's h_d above the feet's mean foot-centre height, eq. 12, and each
      move-CoM target) is the highest height, in 5 mm steps down to 0.25 m below it, at which every stance foot's
      Sec. 3.1 reference moved reach_margin_m (default 0.05 m, [0, 0.2], 0 = off) further from and closer to its hip
      stays within the leg's workspace and joint limits; on flat ground the target stays h_d.
    source: "issue 5 §3 (15° uphill with the base level): docs/gait.md, Height on a slope"
    verification: "test: gait_unit height_keeps_every_stance_leg_a_reach_margin_on_a_slope (flat: unchanged; 15° plane: h_d leaves a hind leg without margin, the result keeps it and 5 mm higher does not; margin 0 off; bad value rejected); harness_accept_uphill15 (the walk it makes possible)"
    tests: [gait_unit, harness_accept_uphill15]
  - id: SW-GAIT-121
    statement: >-
      The swing target is stepLoff along the walking direction on the foot's surface plane from the point of that plane
      right below the hip along gravity (not from the hip's own coordinate along the tilted direction), so that on a
      slope rising along the walk the footholds keep their horizontal place under the hips; on the groove walls and on
      flat ground both readings are the same.
    source: "paper Sec. 3.3 (stepL = stepLoff forward w.r.t. the hip); docs/gait.md, Height on a slope"
    verification: "test: gait_unit swing_target_is_step_length_from_below_the_hip_on_a_slope (foothold stepLoff·cos θ ahead of the hip horizontally, on the plane; the hip's own t-coordinate would be > 0.1 m further); harness_accept_uphill15"
    tests: [gait_unit, harness_accept_uphill15]
  - id: SW-GAIT-030
    statement: >-
      The gait's plane geometry — the CoM target d from the largest edge's midpoint of the projected support triangle
      (StepPlanner) and the support region's inside margin (SupportRegion::inside_margin) — is computed by the
      scalar-generic functions of support_geometry.hpp instantiated on double, the same text verification/ compiles on
      exact numbers (SW-VER-010).
    source: "issue 14 §2 (written once, templated on the scalar)"
    verification: >-
      test: verification_support_geometry_exact checks the core's compiled inside_margin against the exact text;
      gait_support_region and gait_unit check the margins and targets the walk uses
    tests: [verification_support_geometry_exact, gait_support_region, gait_unit]
  - id: SW-GAIT-031
    statement: >-
      Each step's plan records what its move-CoM target was chosen from and what is claimed for it: the three stance
      contact points (the legs other than the swing leg, in leg order), the target, its margin inside their
      projected triangle and inside the support region (geometry::margin, SW-GAIT-030), exposed as
      StaticWalk::last_plan() with a sequence number counting the targets.
    source: "issue 14 §2"
    verification: >-
      test: harness_stand a_walk_logs_every_target_and_every_grf_record; verification_acceptance_exact rechecks every
      claim of the acceptance walks exactly
    tests: [harness_stand, verification_acceptance_exact]
  - id: SW-GAIT-022
    statement: >-
      No tick carries a whole step plan. The Sec. 3.1 plan of a step (support region by iterative projection, the
      target d inside its largest edge, the 3-foot GRF QP checks, the reach-limited height of SW-GAIT-120) runs in
      units of at most one LP, one QP check or four heights; the walk plans the next step one unit per tick while it
      stands and in the last 1 s of a walking load (StaticWalk::plan_ahead, which the tick calls after the
      whole-body controller when its GRF QP did not need the torque-row stage), and starts the step with that plan
      when the stance foot centres are within 1 cm (the sensor noise moves them by ≈ 2 mm from tick to tick) and
      their normals within 0.01 of the plan's (same leg, μ, heading and CoM height),
      otherwise it plans in the step's first tick (counted: plans_ahead, synchronous_plans). A plan in units is the
      plan in one call, bit for bit. The height search of a load (eq. 12) or of the stand's recentring tries four
      heights in the phase's first tick and the rest in the next ticks (deferred_heights); its spline then ends when
      the phase's would have.
    source: "issue 12 §3 (the phase-start IK search and the region LPs are the largest ticks: under 3× the median)"
    verification: >-
      test: gait_unit region_projection_one_lp_per_step_is_the_whole_projection,
      step_plan_in_slices_is_the_plan_in_one_call, walk_starts_every_step_with_the_plan_made_ahead (5 steps, every one
      from its plan ahead, equal to a plan made in the tick), a_plan_whose_feet_moved_is_made_again_in_the_tick,
      height_search_in_slices_and_a_deferred_load_height, update_allocates_nothing; the largest tick of the default
      50° walk: scripts/callgrind-walk (docs/performance.md)
    tests: [gait_unit]
  - id: SW-PERF-001
    statement: >-
      The 1 kHz tick (sw_step through the C ABI: safety monitor, estimator, gait, whole-body controller and its GRF
      QP) of HyQ standing in the 50° groove on bench_abi_tick's frames (joint angles dithered by ±1 mrad, so that every
      tick solves a fresh QP, warm-started) executes at most 35 000 instructions per tick (callgrind around the
      measured loop only, scripts/callgrind-tick) and allocates nothing. Wall time, the real-time factor of the
      closed loop and the largest tick of a whole walk are measured, not asserted: docs/performance.md.
    source: "issue 12 §3 (the tick: median ≤ 35 000 instructions, today ≈ 70 600)"
    verification: "test: perf_tick_instructions (scripts/callgrind-tick 2000, ≤ 35 000 and > 20 000 per tick); abi_misuse step_allocates_nothing; bench_abi_tick exits non-zero on an allocation"
    tests: [perf_tick_instructions, abi_misuse]
  - id: SW-HARN-132
    statement: >-
      Acceptance: a 15° slope rising in the walking direction, base kept horizontal, 2 m: passes every criterion of the
      judge.
    source: "issue 5 §3 (a 15° slope uphill in the walking direction, 2 m: pass)"
    verification: "test: ctest -L acceptance, harness_accept_uphill15"
    tests: [harness_accept_uphill15]

  # Requirements of helper walk4 (issue 5 §3, slope-estimate error), for the lead to merge into spec/requirements.yaml.
  - id: SW-CTRL-120
    statement: >-
      The GRF QP offers the diamond friction pyramid (friction_pyramid: diamond): per contact the four rows
      (±t₁ ± t₂ − μn)ᵀf ≤ 0, i.e. |f·t₁| + |f·t₂| ≤ μ f_n, with the same row count as eq. 8 (so the fixed-size 12×20
      and 9×15 solvers still apply); every certified force lies inside the round cone |f_t| ≤ μ f_n of eq. 7 while μ
      stays available in full along t₁ (the walk) and t₂ (the wall's slope). The cone margin, the fallback projection
      and the gait's support region (pyramid_edges) use the same pyramid. Not the default (the circumscribed pyramid
      of eq. 8 stays): the diamond makes the seeded 50° walks torque-limited (docs/groove.md).
    source: "paper eq. 7–8; Sec. 4.2.1 (μ = 0.5 against the estimated 1 gives the tolerance to normal errors only if the forces stay inside the round cone of μ)"
    verification: "test: the built rows of the groove scene; the round cone on the groove stand and over random scenes (RapidCheck, all three pyramids); the YAML key and its error message"
    tests: [control_groove, control_grf_properties, control_config, control_normal_error]
  - id: SW-CTRL-121
    statement: >-
      The controller key walk_tangent_weight κ (≥ 0; default 0.005; 0 is the paper's W) adds κ t₁t₁ᵀ to each contact's block of the
      regulariser W of eq. 6 when the torque rows are on (torque_limit_constraints; without them W stays the paper's,
      its only torque protection): a soft penalty on the along-walk friction component, which torque minimisation uses to
      save torque and which takes the force towards the circumscribed pyramid's corners (35° off the normal). It
      leaves the rows (feasible set, torque rows) unchanged; on the groove with the normals 18° off (believed 32°)
      the largest |f·t₁|/f_n of the stand and the 3-foot stances does not grow with it.
    source: "paper Sec. 4.2.1 (tolerance to slope-estimation errors of up to 18°), Sec. 5.4 (forces away from the cone boundaries); issue 5 §3"
    verification: "test: the W block is exactly the regulariser plus κ t₁t₁ᵀ; the t₁ share with κ = 0 and 0.5 for force_norm and torque_min; the key's default, parsing and range; the diamond pyramid's round-cone bound at δ = −18…18°"
    tests: [control_normal_error, control_config, harness_accept_normal-error-18]
  - id: SW-CTRL-122
    statement: >-
      Static analysis of the +18° case: at the paper's stand pose in the 50° groove, the smallest uniform fraction of
      HyQ's joint torque limits for which some CoM position in a 3-foot support triangle admits forces inside the
      believed cones (μ 0.5) with a wrench residual within 1 % of the weight is below the torque rows' 0.9 at the true
      50° and above 1 (the full 150 N m) at a believed 68°, for the circumscribed pyramid (the most permissive) and so
      for every pyramid inside it.
    source: "issue 5 §3 (the +18° case); brief walk4 (show with numbers if +18° is impossible under 150 N m)"
    verification: "analysis as a test: bisection on the torque-row fraction over a barycentric CoM grid and at the gait's CoM target, believed 50–68°"
    tests: [control_normal_error]
  - id: SW-HARN-120
    statement: >-
      Acceptance (issue 5 §3): with the controller's normals turned 18° towards the vertical ("steeper" mode with
      δ = −18°: the controller believes 32° walls) HyQ walks the 50° groove 2.5 m and passes every judge criterion
      with the default controller (walk_tangent_weight κ = 0.005, SW-CTRL-121; with κ = 0 one stance slips 5.4 cm).
    source: "issue 5 §3 (slope-estimate error); paper Sec. 4.2.1"
    verification: "test: the acceptance walk normal-error-18, judged from the simulator's ground truth"
    tests: [harness_accept_normal-error-18]

  # Requirements drafted by helper "qp4": the block pattern of C on the fixed-size fast path (src/qp/fastpath.hpp,
  # issue 2 §4). IDs SW-QP-120..139.
  - id: SW-QP-120
    statement: >-
      On every solve the fast path of Solver<12, 20> / Solver<9, 15> tests C exactly for the per-foot block pattern
      (BlockPattern<N, M>: N/3 blocks of 3 columns and M/(N/3) rows; every entry outside the blocks is ±0, tested as
      Σ|C_kj| over those entries == 0, so the smallest subnormal, a NaN or an inf breaks it). With the pattern, the
      violation scan's C x and the row norms run over the blocks only, and the answer (x, y, z, the
      objective, the four certificate residuals, the active set and the iteration count) is bit for bit the answer
      of the dense loops; on grf-groove-dev.qp the pattern is found in every problem.
    source: >-
      issue 2 §4 (instruction targets, certificate included; the fast path stays general for its size: nothing is
      assumed about C, the pattern is verified on each solve and the skipped terms are exact zeros)
    verification: >-
      test — qp_solver_fastpath cases block_loops_equal_dense_loops_on_grf_file (both sizes, cold and warm, block
      loops vs FastPath::set_use_block_pattern(false), bitwise comparison) and block_pattern_test_is_exact (−0 keeps
      the pattern and the answer; denorm_min breaks it and the general path's answer results; NaN/inf outside the
      blocks → invalid-input from the general path naming C(k,j))
    tests: [qp_solver_fastpath]
  - id: SW-QP-121
    statement: >-
      A problem of the fast-path size whose C has no block pattern (non-zeros in every entry outside the foot blocks)
      stays on the fast path with the dense loops: on 40 densified random GRF-like problems per size, cold and warm,
      the fast path takes at least 90 % of the solves, every answer is kSolved with ‖x_fast − x_general‖∞ ≤
      1e-9·(1 + ‖x_general‖∞), and each residual of its certificate is within 1e-13 of kkt_residuals() evaluated on
      its own (x, y, z).
    source: >-
      issue 2 §4 ("the fast path stays general for its size and produces the same certificate")
    verification: >-
      test — qp_solver_fastpath case dense_c_takes_dense_loops (FastPath::blocked() is false on each problem)
    tests: [qp_solver_fastpath]
  - id: SW-QP-122
    statement: >-
      The unboundedness and infeasibility certificates judge each row against the terms that form it, not against
      one normwise scale: the ray's curvature |(H d)_i| against ‖d‖∞ + (|H||d|)_i, its recession-cone violation in
      row k against ‖d‖∞ + (|C||d|)_k, the Farkas residual |(Cᵀy + z)_j| against ‖(y,z)‖∞ + (|Cᵀ||y| + |z|)_j, and
      the Farkas gap Σ y⁺hi − y⁻lo against ‖(y,z)‖∞ + Σ |multiplier · its bound| (not the largest bound of all rows).
      A direction that passes is an exact ray of a problem whose H and C differ from the given ones by about tol
      relative to each entry (Oettli–Prager), so one huge entry (of a free or a constraining row, or of H) cannot
      make the other rows' residuals look negligible. The fuzz checker's independent verifiers use the same rule.
    source: >-
      issue 2 §3 (every status carries a certificate that verifies); the fuzz_qp inputs free_row_1e11_false_ray (a
      free row 1e11·x6: the cold solve answered "unbounded" with a ray that violates the equality rows by O(1)) and
      near_singular_ray_vs_solved (H_11 = 1e19 and a constraining row with an entry 1e11: a prox step that moved
      boxed variables by 0.19 and curved by |H d| = 2e8 passed as the ray of a bounded problem, against a warm
      "solved")
    verification: >-
      test — qp_certificate_unit cases free_rows_do_not_scale_the_certificates and
      one_huge_entry_does_not_excuse_the_other_rows (hand-computed residuals 0.5 where a normwise scale gives 1e-11
      or 1e-19; a genuine ray next to a 1e19 entry still passes); qp_solver_unit case
      infeasible_pair_next_to_a_huge_row (x1 ≥ 1, x1 ≤ 0 beside a row 1e11·x0 ≤ 1e11 held at its bound: both
      instantiations answer primal-infeasible with a valid certificate, gap −0.5 where the largest-bound scale gave
      −1e-11); fuzz_qp_regression replays both inputs (their cold, warm and cross-checked answers agree)
    tests: [qp_certificate_unit, qp_solver_unit, fuzz_qp_regression]
  - id: SW-QP-123
    statement: >-
      The KKT certificate judges each row's primal violation and complementarity against that row's own primal
      scale P_k = 1 + max(‖x‖∞, (|C||x|)_k) (the bound of x_j against 1 + |x_j|), in kkt_residuals() and in the fast
      path's residuals alike, instead of one scale 1 + max(‖Cx‖∞, ‖x‖∞): a free row (which constrains nothing) or
      a row with huge entries scales only its own residual, never the tolerance of the other rows.
    source: >-
      issue 2 §3; the fuzz_qp input free_row_1e11_false_ray, whose warm solve was certified "solved" (kkt 8e-12)
      while violating two rows by 0.47 and 0.18 and a bound by 0.54, because its free row had C_6 x = −6.7e10; and
      the pair x1 ≥ 1, x1 ≤ 0 beside a row 1e11·x0 ≤ 1e11, certified "solved" at x = (1, 1); and the fuzz_qp input
      cancelling_1e14_components_hide_a_bound (seed 7): an infeasible problem "solved" with x₄ = −x₅ = 5e14, whose
      ‖x‖ had excused x₂ = 0 against its bound x₂ ≥ 8e-4 (the warm solve: primal-infeasible)
    verification: >-
      test — qp_certificate_unit case free_rows_do_not_scale_the_primal_residual (the violation of the example with a
      1e11 row added, free or constraining, is 2e-3/(1 + 1.002), as without it) and bounds_have_their_own_scale
      (x = (0, 1e14, −1e14) violates x0 ≥ 1 by 1, relative 1, not 1e-14); qp_solver_unit case
      infeasible_pair_next_to_a_huge_row (the point (1, 1) has primal residual 0.5); fuzz_qp_regression replays
      free_row_1e11_false_ray, which now ends in max-iterations, honestly (kkt 0.26), instead of a false "solved",
      and cancelling_1e14_components_hide_a_bound (no "solved" against "primal-infeasible");
      the GRF conformance sets still certify every solve (qp_conformance_grf_*)
    tests: [qp_certificate_unit, qp_solver_unit, fuzz_qp_regression, qp_conformance_grf_cold]
  - id: SW-QP-124
    statement: >-
      `steepwalk qp solve` prints, for an answer whose status is unbounded, the ray as "direction" (n numbers,
      %.17g, scaled to ‖d‖∞ = 1), so that the certificate can be checked from the output alone; other statuses
      print no direction.
    source: >-
      issue 2 §3 (every status carries a certificate that verifies); reading the fuzz input
      near_singular_ray_vs_solved needed the ray, which the tool did not print
    verification: >-
      test — cli_qp_ray solves two unbounded problems and a bounded neighbour with the dense and the fixed-size
      solvers and checks each printed ray in Python (H d = 0, g'd < 0, inside the recession cone)
    tests: [cli_qp_ray]
  - id: SW-QP-130
    statement: >-
      The QP properties judge optimality by an oracle that shares no code with the solver or its certificate
      (tests/qp/qp_oracle.hpp): the KKT conditions in long double on its own per-condition scales, and the active set
      the answer reports (its nonzero multipliers) verified by re-solving the equality-constrained problem it
      defines (full-pivot LU in long double): that solution must itself satisfy the KKT conditions and the answer
      must lie within ‖K⁻¹‖∞·‖residual‖∞ of it. The oracle refuses an answer moved by 1e-5 along the gradient and one
      with its largest multiplier's sign flipped.
    source: "issue 14 §2 (an independent optimality oracle: a flaw in kkt_residuals must not pass both)"
    verification: >-
      test: qp_solver_properties (feasible_problems_are_certified, warm_start_equals_cold_start,
      invariant_under_positive_row_scaling, invariant_under_permutation assert the oracle;
      the_independent_oracle_refuses_wrong_answers); qp_solver_degenerate (degenerate vertices, KKT-only where the
      active set's system is singular)
    tests: [qp_solver_properties, qp_solver_degenerate]
