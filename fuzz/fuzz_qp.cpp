// fuzz_qp: bytes → one dense QP (n ≤ 12, m ≤ 20) → steepwalk::qp solvers, with invariants checked independently.
//
// Input layout (every prefix is valid; missing bytes read as 0, docs/fuzzing.md has the full table):
//   [0] n = 1 + b % 12          [1] m = b % 21
//   [2] structure: bits 0-2 H mode (kHModes), bit 3 GRF structure (n = 12, m = 20, friction pyramids of paper
//       eq. 7-8), bit 4 bounds placed around a point x0 (feasible by construction), bit 5 non-finite/huge entries
//       allowed in H, g, C, bit 6 NaN bounds and lo > hi allowed, bit 7 variable bounds
//   [3] solver: bits 0-1 kind (dynamic, Solver<12,20>, Solver<9,15>), bits 2-3 kkt_tolerance, bits 4-5
//       max_iterations, bit 6 fast path off, bit 7 a further warm solve with a perturbed g
//   [4] H scale exponent, [5] g/C/bound scale exponent, then the entries.
//
// Invariants (SW-FUZZ-001 … 009): the status is one of the enum; invalid input (decided here from the data) ⇔
// kInvalidInput; kSolved ⇒ the KKT certificate recomputed here in long double holds within kkt_tolerance plus the
// rounding error of evaluating it in double; kPrimalInfeasible ⇒ the Farkas certificate verifies (same recipe);
// kUnbounded ⇒ the ray verifies and H is not clearly positive definite; kNonConvex ⇔ H clearly indefinite (own
// eigenvalues); every returned vector is finite with the problem's sizes; warm start and the other solver
// instantiation give consistent statuses and, for well-conditioned strictly convex problems, the same x.
#include "fuzz_support.hpp"

#include <steepwalk/qp/certificate.hpp>
#include <steepwalk/qp/problem.hpp>
#include <steepwalk/qp/qp_file.hpp>
#include <steepwalk/qp/solver.hpp>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <vector>

namespace {

using steepwalk::fuzz::ByteReader;
using steepwalk::fuzz::kInf;
using steepwalk::fuzz::kNaN;
namespace qp = steepwalk::qp;
using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using LD = long double;

constexpr int kMaxN = 12;
constexpr int kMaxM = 20;
constexpr double kEps = std::numeric_limits<double>::epsilon();

// ---- decoding ----------------------------------------------------------------------------------------------------

double pow10(int e) { return std::pow(10.0, static_cast<double>(e)); }

// An entry of H, g or C. Mostly moderate values on a grid the mutator can walk; zeros and integers (degenerate
// and exactly representable cases); wide magnitudes; and, when allowed, the values validate() must reject.
double number(ByteReader& in, double scale, bool allow_bad) {
  const std::uint8_t sel = in.u8();
  if (sel < 150) return scale * in.unit();
  if (sel < 190) return scale * static_cast<double>(static_cast<int>(in.u8() % 9u) - 4);
  if (sel < 215) return 0.0;
  if (sel < 235) {
    const std::uint8_t e = in.u8();
    return ((e & 1u) ? -1.0 : 1.0) * scale * pow10(static_cast<int>((e >> 1) % 25u) - 12);
  }
  if (!allow_bad) return scale * in.unit();
  static constexpr std::array<double, 10> kSpecial = {kNaN,  kInf,  -kInf,  1e100, -1e100,
                                                      2e100, 1e300, 5e-324, -0.0,  0.0};
  const std::uint8_t k = in.u8();
  if (k % 11u == 10u) return in.raw_double();
  return kSpecial[k % kSpecial.size()];
}

// A bound value: finite, absent (±inf or magnitude ≥ Settings::infinity = 1e20), or NaN when allowed.
double bound_value(ByteReader& in, double scale, bool allow_bad) {
  const std::uint8_t sel = in.u8();
  if (sel < 170) return scale * in.unit();
  if (sel < 200) return 0.0;
  if (sel < 235) {
    static constexpr std::array<double, 8> kAbsent = {-kInf, kInf, 1e20, -1e20, 1e30, -1e300, 9.99e19, -9.99e19};
    return kAbsent[in.u8() % kAbsent.size()];  // the last two are present (just below 1e20)
  }
  return allow_bad ? kNaN : scale * in.unit();
}

struct Decoded {
  MatrixXd H, C;
  VectorXd g, lo, hi, xlo, xhi;
  int kind = 0;  // 0 dynamic, 1 Solver<12,20>, 2 Solver<9,15>
  qp::Settings settings;
  bool perturbed_resolve = false;
  VectorXd g_perturbation;
};

// Bounds of one row (or variable) with value v0 = C_i x0 of the point x0 when `around` is set.
void decode_bounds(ByteReader& in, double scale, bool allow_bad, bool around, double v0, double& lo, double& hi) {
  const std::uint8_t mode = in.u8() % 8u;
  if (around) {
    const double a = std::abs(bound_value(in, scale, false));
    const double b = std::abs(bound_value(in, scale, false));
    switch (mode) {
      case 0:
        lo = v0 - a, hi = v0 + b;
        break;
      case 1:
        lo = v0 - a, hi = kInf;
        break;
      case 2:
        lo = -kInf, hi = v0 + b;
        break;
      case 3:
        lo = v0, hi = v0;
        break;
      case 4:
        lo = -kInf, hi = kInf;
        break;
      default:
        lo = std::isfinite(a) ? v0 - a : -kInf, hi = std::isfinite(b) ? v0 + b : kInf;
        break;
    }
    return;
  }
  const double a = bound_value(in, scale, allow_bad);
  switch (mode) {
    case 0:
      lo = a, hi = a + std::abs(number(in, scale, false));
      break;
    case 1:
      lo = a, hi = kInf;
      break;
    case 2:
      lo = -kInf, hi = a;
      break;
    case 3:
      lo = a, hi = a;
      break;
    case 4:
      lo = -kInf, hi = kInf;
      break;
    default: {
      lo = a;
      hi = bound_value(in, scale, allow_bad);
      if (!allow_bad && lo > hi) std::swap(lo, hi);
      break;
    }
  }
}

// Friction pyramids and normal-force bounds of four feet (paper eq. 7-8) on the GRF problem of eq. 6:
// H = AᵀS_wA + αI, g = −AᵀS_wb (the controller's structure; the sizes of Solver<12, 20>).
void decode_grf(ByteReader& in, bool allow_bad, Decoded& d) {
  const int n = 12, m = 20;
  d.H.setZero(n, n);
  d.C.setZero(m, n);
  d.g.setZero(n);
  d.lo.setZero(m);
  d.hi.setZero(m);
  d.xlo.setConstant(n, -kInf);
  d.xhi.setConstant(n, kInf);
  Eigen::Matrix<double, 6, 12> A = Eigen::Matrix<double, 6, 12>::Zero();
  const double mu = in.u8() < 230 ? 0.05 + 1.2 * in.fraction() : 0.0;
  const double f_max = 850.0 * (in.u8() < 200 ? 10.0 * in.fraction() : 1e-6 * in.fraction());
  const double f_min = in.u8() < 200 ? 0.0 : 50.0 * in.fraction();
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d p(((i & 2) ? -0.37 : 0.37) + 0.1 * in.unit(), ((i & 1) ? -0.2 : 0.2) + 0.1 * in.unit(),
                            -0.6 + 0.1 * in.unit());
    Eigen::Vector3d nrm(0.8 * in.unit(), 0.8 * in.unit(), 1.0 + 0.5 * in.unit());
    if (nrm.norm() < 1e-3) nrm = Eigen::Vector3d::UnitZ();
    nrm.normalize();
    Eigen::Vector3d t1 = Eigen::Vector3d::UnitX() - nrm.x() * nrm;
    if (t1.norm() < 1e-6) t1 = Eigen::Vector3d::UnitY() - nrm.y() * nrm;
    t1.normalize();
    const Eigen::Vector3d t2 = nrm.cross(t1);
    A.block<3, 3>(0, 3 * i).setIdentity();
    Eigen::Matrix3d px;
    px << 0, -p.z(), p.y(), p.z(), 0, -p.x(), -p.y(), p.x(), 0;
    A.block<3, 3>(3, 3 * i) = px;
    const std::array<Eigen::Vector3d, 4> rows = {t1 - mu * nrm, -t1 - mu * nrm, t2 - mu * nrm, -t2 - mu * nrm};
    for (int r = 0; r < 4; ++r) {
      d.C.block<1, 3>(5 * i + r, 3 * i) = rows[static_cast<std::size_t>(r)].transpose();
      d.lo(5 * i + r) = -kInf;
      d.hi(5 * i + r) = 0.0;
    }
    d.C.block<1, 3>(5 * i + 4, 3 * i) = nrm.transpose();
    d.lo(5 * i + 4) = f_min;
    d.hi(5 * i + 4) = f_max;
  }
  Eigen::Matrix<double, 6, 1> b;
  b << 100.0 * in.unit(), 100.0 * in.unit(), 833.8 + 300.0 * in.unit(), 50.0 * in.unit(), 50.0 * in.unit(),
      20.0 * in.unit();
  const Eigen::Matrix<double, 6, 1> s_w = (Eigen::Matrix<double, 6, 1>() << 5, 5, 10, 10, 10, 10).finished();
  const double alpha = pow10(-static_cast<int>(in.u8() % 10u));
  d.H = A.transpose() * s_w.asDiagonal() * A + alpha * MatrixXd::Identity(n, n);
  d.H = 0.5 * (d.H + d.H.transpose()).eval();
  d.g = -(A.transpose() * (s_w.asDiagonal() * b));
  if (allow_bad) {
    // One poisoned entry somewhere (validate() must name it).
    const std::uint8_t where = in.u8() % 4u;
    const double v = number(in, 1.0, true);
    const int i = in.u8() % 12u, k = in.u8() % 20u;
    if (where == 0) d.H(i, i) = v;
    if (where == 1) d.g(i) = v;
    if (where == 2) d.C(k, i) = v;
    if (where == 3) d.hi(k) = v;
  }
}

Decoded decode(ByteReader& in) {
  Decoded d;
  int n = 1 + in.u8() % kMaxN;
  int m = in.u8() % (kMaxM + 1);
  const std::uint8_t structure = in.u8();
  const std::uint8_t solver_byte = in.u8();
  const double h_scale = pow10(static_cast<int>(in.u8() % 9u) - 4);
  const double scale = pow10(static_cast<int>(in.u8() % 9u) - 4);
  const int h_mode = structure & 7;
  const bool grf = (structure & 8u) != 0;
  const bool around = (structure & 16u) != 0;
  const bool bad_entries = (structure & 32u) != 0;
  const bool bad_bounds = (structure & 64u) != 0;
  const bool var_bounds = (structure & 128u) != 0;

  d.kind = (solver_byte & 3) == 3 ? 0 : (solver_byte & 3);
  static constexpr std::array<double, 4> kTol = {1e-9, 1e-6, 1e-12, 1e-9};
  static constexpr std::array<int, 4> kIter = {0, 0, 3, 40};
  d.settings.kkt_tolerance = kTol[(solver_byte >> 2) & 3u];
  d.settings.max_iterations = kIter[(solver_byte >> 4) & 3u];
  d.settings.use_fast_path = (solver_byte & 64u) == 0;
  d.perturbed_resolve = (solver_byte & 128u) != 0;

  if (grf) {
    decode_grf(in, bad_entries || bad_bounds, d);
    n = 12;
    m = 20;
  } else {
    const auto entry = [&](double s) { return number(in, s, bad_entries); };
    MatrixXd H(n, n);
    switch (h_mode) {
      case 0:    // LᵀL + δI: positive definite (δ > 0) or semidefinite (δ = 0)
      case 4:    // ... then one asymmetric entry
      case 5: {  // ... then a negative rank-one dip: borderline convexity
        MatrixXd L(n, n);
        for (Index j = 0; j < n; ++j)
          for (Index i = 0; i < n; ++i) L(i, j) = entry(1.0);
        static constexpr std::array<double, 4> kShift = {0.0, 1e-6, 1e-2, 1.0};
        H = L.transpose() * L + kShift[in.u8() % 4u] * MatrixXd::Identity(n, n);
        H = 0.5 * (H + H.transpose()).eval();
        H *= h_scale;
        if (h_mode == 4) {
          const Index i = in.u8() % n, j = in.u8() % n;
          H(i, j) += h_scale * pow10(-static_cast<int>(in.u8() % 16u)) * in.unit();
        } else if (h_mode == 5) {
          const Index i = in.u8() % n;
          H(i, i) -= h_scale * pow10(-static_cast<int>(in.u8() % 16u)) * std::abs(in.unit());
        }
        break;
      }
      case 1: {  // low-rank LᵀL (rank r < n; r = 0 is an LP)
        const Index r = in.u8() % n;
        MatrixXd L(r, n);
        for (Index j = 0; j < n; ++j)
          for (Index i = 0; i < r; ++i) L(i, j) = entry(1.0);
        H = h_scale * (L.transpose() * L);
        H = 0.5 * (H + H.transpose()).eval();
        break;
      }
      case 2:  // arbitrary symmetric: usually indefinite
        for (Index j = 0; j < n; ++j)
          for (Index i = 0; i <= j; ++i) H(i, j) = H(j, i) = entry(h_scale);
        break;
      case 3:  // nonnegative diagonal with zeros
        H.setZero();
        for (Index i = 0; i < n; ++i) H(i, i) = in.u8() < 100 ? 0.0 : std::abs(entry(h_scale));
        break;
      case 6:  // positive diagonal, condition up to 1e16
        H.setZero();
        for (Index i = 0; i < n; ++i) H(i, i) = h_scale * pow10(static_cast<int>(in.u8() % 17u) - 8);
        break;
      default:  // every entry on its own: asymmetric unless the two happen to agree
        for (Index j = 0; j < n; ++j)
          for (Index i = 0; i < n; ++i) H(i, j) = entry(h_scale);
        break;
    }
    d.H = H;
    d.g.resize(n);
    for (Index i = 0; i < n; ++i) d.g(i) = entry(scale);
    d.C.resize(m, n);
    for (Index j = 0; j < n; ++j)
      for (Index i = 0; i < m; ++i) d.C(i, j) = entry(1.0);
    VectorXd x0(n);
    for (Index i = 0; i < n; ++i) x0(i) = scale * in.unit();
    const VectorXd cx0 = d.C * x0;
    d.lo.resize(m);
    d.hi.resize(m);
    for (Index i = 0; i < m; ++i) {
      decode_bounds(in, scale, bad_bounds, around && std::isfinite(cx0(i)), cx0(i), d.lo(i), d.hi(i));
    }
    d.xlo.setConstant(n, -kInf);
    d.xhi.setConstant(n, kInf);
    if (var_bounds) {
      for (Index j = 0; j < n; ++j) decode_bounds(in, scale, bad_bounds, around, x0(j), d.xlo(j), d.xhi(j));
    }
  }
  d.g_perturbation.resize(n);
  for (Index i = 0; i < n; ++i) d.g_perturbation(i) = 1e-3 * scale * in.unit();
  return d;
}

qp::ProblemView view_of(const Decoded& d, const VectorXd& g) {
  return qp::ProblemView{d.H, g, d.C, d.lo, d.hi, d.xlo, d.xhi};
}

// ---- independent facts about the problem -------------------------------------------------------------------------

struct Facts {
  bool invalid = false;       // validate() must reject it (decided here from the data)
  bool size_invalid = false;  // n or m beyond the solver's capacity
  bool eig_known = false;
  double min_eig = 0.0, max_abs_eig = 0.0;
  [[nodiscard]] bool clearly_pd() const { return eig_known && max_abs_eig > 0 && min_eig > 1e-7 * max_abs_eig; }
  [[nodiscard]] bool clearly_indefinite() const { return eig_known && min_eig < -1e-7 * max_abs_eig; }
  [[nodiscard]] bool clearly_psd() const { return eig_known && min_eig >= -1e-11 * max_abs_eig; }
};

Facts facts_of(const qp::ProblemView& p, const qp::Settings& s, int max_n, int max_m) {
  Facts f;
  const Index n = p.n(), m = p.m();
  f.size_invalid = n > max_n || m > max_m;
  bool bad = f.size_invalid;
  double hmax = 0.0;
  const auto entry_bad = [&](double v) { return !std::isfinite(v) || std::abs(v) > s.max_magnitude; };
  for (Index j = 0; j < n; ++j)
    for (Index i = 0; i < n; ++i) {
      bad = bad || entry_bad(p.H(i, j));
      if (std::isfinite(p.H(i, j))) hmax = std::max(hmax, std::abs(p.H(i, j)));
    }
  for (Index i = 0; i < n; ++i) bad = bad || entry_bad(p.g(i));
  for (Index j = 0; j < n; ++j)
    for (Index i = 0; i < m; ++i) bad = bad || entry_bad(p.C(i, j));
  const auto present = [&](double b) { return std::abs(b) < s.infinity; };
  const auto bounds_bad = [&](double lo, double hi) {
    if (std::isnan(lo) || std::isnan(hi)) return true;
    if ((present(lo) && std::abs(lo) > s.max_magnitude) || (present(hi) && std::abs(hi) > s.max_magnitude)) return true;
    return present(lo) && present(hi) && lo > hi;
  };
  for (Index i = 0; i < m; ++i) bad = bad || bounds_bad(p.lo(i), p.hi(i));
  for (Index j = 0; j < n; ++j) bad = bad || bounds_bad(p.xlo(j), p.xhi(j));
  if (!bad) {
    const double sym_tol = s.symmetry_tolerance * (1.0 + hmax);
    for (Index j = 0; j < n; ++j)
      for (Index i = 0; i < n; ++i) bad = bad || std::abs(p.H(i, j) - p.H(j, i)) > sym_tol;
  }
  f.invalid = bad;
  if (!bad) {
    const MatrixXd Hs = 0.5 * (p.H + p.H.transpose());
    Eigen::SelfAdjointEigenSolver<MatrixXd> es(Hs, Eigen::EigenvaluesOnly);
    if (es.info() == Eigen::Success) {
      f.eig_known = true;
      f.min_eig = es.eigenvalues().minCoeff();
      f.max_abs_eig = es.eigenvalues().cwiseAbs().maxCoeff();
    }
  }
  return f;
}

// ---- independent certificates (long double; each residual gets the bound on the error of evaluating it in
// double, γ_k = k·u/(1 − k·u) with k the length of the longest dot product, so that a certificate the solver computed
// correctly in double is never rejected because of the solver's own rounding) ------------------------------------

LD gamma_of(Index k) {
  const LD u = static_cast<LD>(kEps) / 2;
  const LD ku = static_cast<LD>(k + 2) * u;
  return ku / (1 - ku);
}

struct Verdict {
  bool ok = true;
  char what[200] = {};
  void fail(const char* fmt, LD a, LD b) {
    if (!ok) return;
    ok = false;
    std::snprintf(what, sizeof what, fmt, static_cast<double>(a), static_cast<double>(b));
  }
};

Verdict verify_kkt(const qp::ProblemView& p, const VectorXd& x, const VectorXd& y, const VectorXd& z, double tol,
                   double infinity) {
  Verdict v;
  const Index n = p.n(), m = p.m();
  const LD gam = gamma_of(n + m + 2);
  const auto present = [&](double b) { return std::abs(b) < infinity; };
  LD stat = 0, stat_err = 0, hx_n = 0, g_n = 0, cty_n = 0, z_n = 0;
  for (Index i = 0; i < n; ++i) {
    LD hx = 0, hx_abs = 0, cty = 0, cty_abs = 0;
    for (Index j = 0; j < n; ++j) {
      hx += static_cast<LD>(p.H(i, j)) * x(j);
      hx_abs += std::abs(static_cast<LD>(p.H(i, j)) * x(j));
    }
    for (Index k = 0; k < m; ++k) {
      cty += static_cast<LD>(p.C(k, i)) * y(k);
      cty_abs += std::abs(static_cast<LD>(p.C(k, i)) * y(k));
    }
    const LD r = hx + p.g(i) + cty + z(i);
    stat = std::max(stat, std::abs(r));
    stat_err = std::max(stat_err, gam * (hx_abs + std::abs(static_cast<LD>(p.g(i))) + cty_abs + std::abs(z(i))));
    hx_n = std::max(hx_n, std::abs(hx));
    g_n = std::max(g_n, std::abs(static_cast<LD>(p.g(i))));
    cty_n = std::max(cty_n, std::abs(cty));
    z_n = std::max(z_n, std::abs(static_cast<LD>(z(i))));
  }
  LD x_n = 0, yz_n = z_n;
  for (Index j = 0; j < n; ++j) x_n = std::max(x_n, std::abs(static_cast<LD>(x(j))));
  for (Index k = 0; k < m; ++k) yz_n = std::max(yz_n, std::abs(static_cast<LD>(y(k))));
  // Each row against its own primal scale 1 + max(‖x‖∞, (|C||x|)_k), each bound against 1 + |x_j|
  // (qp/certificate.hpp); every item is checked with its own rounding allowance.
  const LD slack = 1 + 1e-6L;  // the solver's own scale factors carry a few ulps as well
  LD viol_worst = 0, comp_worst = 0, wrong = 0;
  bool viol_ok = true, comp_ok = true;
  const auto visit = [&](LD val, LD err, LD scale, double lo, double hi, double mult) {
    const LD bound_err = static_cast<LD>(kEps) * (present(lo) ? std::abs(lo) : 0.0) +
                         static_cast<LD>(kEps) * (present(hi) ? std::abs(hi) : 0.0);
    const LD e = (err + bound_err) / scale;
    LD viol = 0;
    if (present(lo)) viol = std::max(viol, lo - val);
    if (present(hi)) viol = std::max(viol, val - hi);
    viol_worst = std::max(viol_worst, viol / scale);
    if (!(viol / scale <= tol * slack + e)) viol_ok = false;
    LD c = 0, c_err = 0;
    if (mult > 0) {
      if (present(hi)) {
        c = mult * std::abs(hi - val), c_err = mult * e;
      } else {
        wrong = std::max(wrong, static_cast<LD>(mult));
      }
    } else if (mult < 0) {
      if (present(lo)) {
        c = -mult * std::abs(val - lo), c_err = -mult * e;
      } else {
        wrong = std::max(wrong, static_cast<LD>(-mult));
      }
    }
    const LD c_rel = c / ((1 + yz_n) * scale);
    comp_worst = std::max(comp_worst, c_rel);
    if (!(c_rel <= tol * slack + c_err / (1 + yz_n))) comp_ok = false;
  };
  for (Index k = 0; k < m; ++k) {
    LD s = 0, s_abs = 0;
    for (Index j = 0; j < n; ++j) {
      s += static_cast<LD>(p.C(k, j)) * x(j);
      s_abs += std::abs(static_cast<LD>(p.C(k, j)) * x(j));
    }
    visit(s, gam * s_abs, 1 + std::max(x_n, s_abs), p.lo(k), p.hi(k), y(k));
  }
  for (Index j = 0; j < n; ++j) visit(x(j), 0, 1 + std::abs(static_cast<LD>(x(j))), p.xlo(j), p.xhi(j), z(j));
  const LD stat_den = 1 + std::max({hx_n, g_n, cty_n, z_n});
  if (!(stat / stat_den <= tol * slack + stat_err / stat_den)) {
    v.fail("stationarity %.3g > tolerance + rounding %.3g", stat / stat_den, tol + stat_err / stat_den);
  }
  if (!viol_ok) v.fail("primal infeasibility %.3g (per row) > tolerance %.3g + rounding", viol_worst, tol);
  if (!(wrong / (1 + yz_n) <= tol * slack)) v.fail("dual sign %.3g > tolerance %.3g", wrong / (1 + yz_n), tol);
  if (!comp_ok) v.fail("complementarity %.3g (per row) > tolerance %.3g + rounding", comp_worst, tol);
  return v;
}

Verdict verify_farkas(const qp::ProblemView& p, const VectorXd& y, const VectorXd& z, double tol, double infinity) {
  Verdict v;
  const Index n = p.n(), m = p.m();
  const LD gam = gamma_of(n + m + 2);
  const auto present = [&](double b) { return std::abs(b) < infinity; };
  LD norm = 0;
  for (Index k = 0; k < m; ++k) norm = std::max(norm, std::abs(static_cast<LD>(y(k))));
  for (Index j = 0; j < n; ++j) norm = std::max(norm, std::abs(static_cast<LD>(z(j))));
  if (!(norm > 0)) {
    v.fail("Farkas multipliers are all zero (%g, %g)", 0, 0);
    return v;
  }
  // Column by column against ‖(y,z)‖∞ + (|Cᵀ||y| + |z|)_j (qp/certificate.cpp, check_farkas), with the rounding of
  // the sum allowed on top.
  LD res = 0;
  bool res_ok = true;
  for (Index j = 0; j < n; ++j) {
    LD s = z(j), s_abs = std::abs(static_cast<LD>(z(j)));
    for (Index k = 0; k < m; ++k) {
      s += static_cast<LD>(p.C(k, j)) * y(k);
      s_abs += std::abs(static_cast<LD>(p.C(k, j)) * y(k));
    }
    const LD den = norm + s_abs;
    res = std::max(res, std::abs(s) / den);
    if (!(std::abs(s) / den <= tol * (1 + 1e-6L) + gam * s_abs / den)) res_ok = false;
  }
  LD sum = 0, sum_abs = 0, wrong = 0;
  const auto visit = [&](double lo, double hi, double mult) {
    if (mult > 0) {
      if (present(hi)) {
        sum += static_cast<LD>(mult) * hi, sum_abs += std::abs(static_cast<LD>(mult) * hi);
      } else {
        wrong = std::max(wrong, static_cast<LD>(mult));
      }
    } else if (mult < 0) {
      if (present(lo)) {
        sum += static_cast<LD>(mult) * lo, sum_abs += std::abs(static_cast<LD>(mult) * lo);
      } else {
        wrong = std::max(wrong, static_cast<LD>(-mult));
      }
    }
  };
  for (Index k = 0; k < m; ++k) visit(p.lo(k), p.hi(k), y(k));
  for (Index j = 0; j < n; ++j) visit(p.xlo(j), p.xhi(j), z(j));
  const LD gap_den = norm + sum_abs;  // the terms of the sum (qp/certificate.cpp, check_farkas)
  const LD gap_err = gamma_of(n + m + 2) * sum_abs / gap_den;
  if (!res_ok) v.fail("Farkas residual |C'y + z| %.3g (per column) > tolerance %.3g + rounding", res, tol);
  if (!(wrong / norm <= tol * (1 + 1e-6L)))
    v.fail("Farkas multiplier on an absent bound %.3g > %.3g", wrong / norm, tol);
  if (!(sum / gap_den < -tol + gap_err))
    v.fail("Farkas gap %.3g is not below -tolerance (+rounding) %.3g", sum / gap_den, -tol + gap_err);
  return v;
}

Verdict verify_ray(const qp::ProblemView& p, const VectorXd& d, double tol, double infinity) {
  Verdict v;
  const Index n = p.n(), m = p.m();
  const LD gam = gamma_of(n + 2);
  const auto present = [&](double b) { return std::abs(b) < infinity; };
  LD d_n = 0;
  for (Index j = 0; j < n; ++j) d_n = std::max(d_n, std::abs(static_cast<LD>(d(j))));
  if (!(d_n > 0)) {
    v.fail("unbounded ray is zero (%g, %g)", 0, 0);
    return v;
  }
  // Row by row (qp/certificate.cpp, check_unbounded_ray): |(Hd)_i| against ‖d‖∞ + (|H||d|)_i, and each recession
  // violation against ‖d‖∞ + (|C||d|)_k, with the rounding of each sum allowed on top.
  LD curv = 0, rec = 0, gd = 0, gd_abs = 0, g_n = 0;
  bool curv_ok = true, rec_ok = true;
  const LD slack = 1 + 1e-6L;
  for (Index i = 0; i < n; ++i) {
    LD s = 0, s_abs = 0;
    for (Index j = 0; j < n; ++j) {
      s += static_cast<LD>(p.H(i, j)) * d(j);
      s_abs += std::abs(static_cast<LD>(p.H(i, j)) * d(j));
    }
    const LD den = d_n + s_abs;
    curv = std::max(curv, std::abs(s) / den);
    if (!(std::abs(s) / den <= tol * slack + gam * s_abs / den)) curv_ok = false;
    gd += static_cast<LD>(p.g(i)) * d(i);
    gd_abs += std::abs(static_cast<LD>(p.g(i)) * d(i));
    g_n = std::max(g_n, std::abs(static_cast<LD>(p.g(i))));
  }
  const LD gam_c = gamma_of(n + m + 2);
  const auto visit = [&](LD val, LD val_abs, double lo, double hi) {
    LD viol = 0;
    if (present(hi)) viol = std::max(viol, val);
    if (present(lo)) viol = std::max(viol, -val);
    const LD den = d_n + val_abs;
    rec = std::max(rec, viol / den);
    if (!(viol / den <= tol * slack + gam_c * val_abs / den)) rec_ok = false;
  };
  for (Index k = 0; k < m; ++k) {
    LD s = 0, s_abs = 0;
    for (Index j = 0; j < n; ++j) {
      s += static_cast<LD>(p.C(k, j)) * d(j);
      s_abs += std::abs(static_cast<LD>(p.C(k, j)) * d(j));
    }
    visit(s, s_abs, p.lo(k), p.hi(k));
  }
  for (Index j = 0; j < n; ++j) visit(d(j), std::abs(static_cast<LD>(d(j))), p.xlo(j), p.xhi(j));
  const LD g_den = d_n * (1 + g_n);
  if (!curv_ok) v.fail("ray curvature |Hd| %.3g (per row) > %.3g + rounding", curv, tol);
  if (!(gd / g_den < -tol + gam * gd_abs / g_den)) v.fail("ray descent g'd %.3g not below %.3g", gd / g_den, -tol);
  if (!rec_ok) v.fail("ray leaves the recession cone by %.3g (per row) > %.3g + rounding", rec, tol);
  return v;
}

// ---- one solve and its invariants ----------------------------------------------------------------------------------

struct Outcome {
  qp::Status status = qp::Status::kInvalidInput;
  VectorXd x, y, z;
  double objective = 0.0;
  bool warm_started = false;
  double primal_scale = 1.0;  // 1 + max(‖x‖∞, max_k (|C||x|)_k): the largest primal scale of the certificate at x
};

const char* name_of(qp::Status s) { return qp::status_name(s); }

// SW_FUZZ_VERBOSE=1: one line per solve on stderr (for reading a crash artifact, not for fuzzing).
bool verbose() {
  static const bool v = std::getenv("SW_FUZZ_VERBOSE") != nullptr;
  return v;
}

template <class SolverT>
Outcome solve_and_check(SolverT& solver, const qp::ProblemView& p, const Facts& f, bool warm, const char* label) {
  const qp::Result& r = solver.solve(p, warm);
  const qp::Settings& s = solver.settings();
  if (verbose()) {
    std::fprintf(stderr, "[%s%s] n %td m %td: %s, %d iterations (%d outer), fast path %d, warm %d, kkt %.3g: %s\n",
                 label, warm ? " warm" : "", p.n(), p.m(), name_of(r.status), r.iterations, r.outer_iterations,
                 r.fast_path ? 1 : 0, r.warm_started ? 1 : 0, r.kkt.max(), r.message.data());
  }
  const double tol = s.kkt_tolerance;
  Outcome o;
  o.status = r.status;
  const int code = static_cast<int>(r.status);
  SW_FUZZ_CHECK(code >= 0 && code <= static_cast<int>(qp::Status::kInvalidInput), "%s: status %d is not a Status",
                label, code);
  SW_FUZZ_CHECK(std::memchr(r.message.data(), '\0', r.message.size()) != nullptr, "%s: message not NUL-terminated",
                label);
  if (f.invalid) {
    SW_FUZZ_CHECK(r.status == qp::Status::kInvalidInput, "%s: invalid input solved as %s (%s)", label,
                  name_of(r.status), r.message.data());
  } else {
    SW_FUZZ_CHECK(r.status != qp::Status::kInvalidInput, "%s: valid input rejected: %s", label, r.message.data());
  }
  // Every returned vector is finite; sizes follow the problem whenever it fits the solver.
  o.x = solver.x();
  o.y = solver.y();
  o.z = solver.z();
  const VectorXd dir = solver.direction();
  SW_FUZZ_CHECK(o.x.allFinite() && o.y.allFinite() && o.z.allFinite() && dir.allFinite(),
                "%s: non-finite x/y/z/direction with status %s", label, name_of(r.status));
  if (!f.size_invalid) {
    SW_FUZZ_CHECK(o.x.size() == p.n() && o.z.size() == p.n() && o.y.size() == p.m() && dir.size() == p.n(),
                  "%s: output sizes x %td y %td z %td for n %td m %td", label, o.x.size(), o.y.size(), o.z.size(),
                  p.n(), p.m());
  }
  SW_FUZZ_CHECK(std::isfinite(r.objective), "%s: objective %g not finite", label, r.objective);
  if (!f.size_invalid && o.x.size() == p.n()) {
    // The largest of the certificate's per-row primal scales 1 + max(‖x‖∞, (|C||x|)_k) (qp/certificate.hpp).
    const double cx_abs = p.m() > 0 ? (p.C.cwiseAbs() * o.x.cwiseAbs()).maxCoeff() : 0.0;
    o.primal_scale = 1.0 + std::max(cx_abs, o.x.lpNorm<Eigen::Infinity>());
  }
  const auto active = solver.active_set();
  SW_FUZZ_CHECK(active.size() <= static_cast<std::size_t>(solver.max_n()), "%s: %zu active > max_n", label,
                active.size());
  for (const qp::ActiveConstraint& a : active) {
    SW_FUZZ_CHECK(a.index >= 0 && a.index < p.n() + p.m(), "%s: active index %d out of range", label, a.index);
  }
  if (f.invalid) return o;

  if (r.status == qp::Status::kSolved) {
    SW_FUZZ_CHECK(r.kkt.max() <= tol, "%s: solved with reported kkt %g > tol %g", label, r.kkt.max(), tol);
    const Verdict v = verify_kkt(p, o.x, o.y, o.z, tol, s.infinity);
    SW_FUZZ_CHECK(v.ok, "%s: solved but the recomputed certificate fails: %s (reported kkt %g, fast path %d)", label,
                  v.what, r.kkt.max(), r.fast_path ? 1 : 0);
    const double obj = 0.5 * o.x.dot(p.H * o.x) + p.g.dot(o.x);
    const double obj_scale =
        1.0 + std::abs(obj) + o.x.cwiseAbs().dot((p.H.cwiseAbs() * o.x.cwiseAbs()) * 0.5 + p.g.cwiseAbs());
    SW_FUZZ_CHECK(std::abs(obj - r.objective) <= 1e-12 * obj_scale * static_cast<double>(p.n() + 2),
                  "%s: reported objective %.17g, recomputed %.17g", label, r.objective, obj);
  }
  if (r.status == qp::Status::kPrimalInfeasible) {
    const Verdict v = verify_farkas(p, o.y, o.z, tol, s.infinity);
    SW_FUZZ_CHECK(v.ok, "%s: primal-infeasible but the Farkas certificate fails: %s (%s)", label, v.what,
                  r.message.data());
  }
  if (r.status == qp::Status::kUnbounded) {
    SW_FUZZ_CHECK(!f.clearly_pd(), "%s: unbounded with positive definite H (min eig %g)", label, f.min_eig);
    const Verdict v = verify_ray(p, dir, tol, s.infinity);
    SW_FUZZ_CHECK(v.ok, "%s: unbounded but the ray fails: %s", label, v.what);
  }
  if (r.status == qp::Status::kNonConvex) {
    SW_FUZZ_CHECK(!f.clearly_psd(), "%s: non-convex but min eig %g of max |eig| %g", label, f.min_eig, f.max_abs_eig);
    SW_FUZZ_CHECK(std::abs(r.min_eigenvalue - f.min_eig) <= 1e-8 * f.max_abs_eig + 1e-300,
                  "%s: reported min eigenvalue %g, computed %g", label, r.min_eigenvalue, f.min_eig);
  }
  if (f.clearly_indefinite()) {
    SW_FUZZ_CHECK(r.status == qp::Status::kNonConvex, "%s: H indefinite (min eig %g, max |eig| %g) but status %s",
                  label, f.min_eig, f.max_abs_eig, name_of(r.status));
  }
  if (f.clearly_pd()) {
    SW_FUZZ_CHECK(r.status != qp::Status::kNonConvex, "%s: positive definite H (min eig %g) called non-convex", label,
                  f.min_eig);
  }
  return o;
}

// A certified "solved" point x and a certified Farkas certificate (y, z) of the same problem contradict each other
// only beyond their tolerances. For any x, Σ_k y_k (b_k − C_k x) + Σ_j z_j (b_j − x_j) = gap − (Cᵀy + z)ᵀx, with
// b the bound each multiplier's sign selects and gap = Σ mult·b < 0. At a point that violates row k by at most
// tol·P_k (P_k = 1 + max(‖x‖∞, (|C||x|)_k), the KKT certificate's per-row scale) and bound j by at most
// tol·(1 + |x_j|), the left side is ≥ −Σ|y_k| tol P_k − Σ|z_j| tol (1 + |x_j|); so the pair is consistent exactly when
// −gap ≤ Σ|y_k| tol P_k + Σ|z_j| tol (1 + |x_j|) + |(Cᵀy + z)ᵀx| + rounding. A problem that close to the boundary of
// feasibility has no decidable answer at this tolerance (e.g. rows of 1e12 components that cancel), and either
// answer is right; anything beyond it is a wrong certificate.
bool feasibility_undecidable(const qp::ProblemView& p, const VectorXd& x, const VectorXd& y, const VectorXd& z,
                             double tol, double infinity) {
  const Index n = p.n(), m = p.m();
  const auto present = [&](double b) { return std::abs(b) < infinity; };
  LD xn = 0;
  for (Index j = 0; j < n; ++j) xn = std::max(xn, std::abs(static_cast<LD>(x(j))));
  LD gap = 0, gap_abs = 0, allowance = 0, residual_x = 0, residual_abs = 0;
  const auto bound_of = [&](double lo, double hi, double mult) -> LD {
    if (mult > 0 && present(hi)) return hi;
    if (mult < 0 && present(lo)) return lo;
    return 0;  // a multiplier on an absent bound is the Farkas check's business
  };
  for (Index k = 0; k < m; ++k) {
    LD cx_abs = 0;
    for (Index j = 0; j < n; ++j) cx_abs += std::abs(static_cast<LD>(p.C(k, j)) * x(j));
    const LD term = static_cast<LD>(y(k)) * bound_of(p.lo(k), p.hi(k), y(k));
    gap += term, gap_abs += std::abs(term);
    allowance += std::abs(static_cast<LD>(y(k))) * tol * (1 + std::max(xn, cx_abs));
    residual_abs += std::abs(static_cast<LD>(y(k))) * cx_abs;
  }
  for (Index j = 0; j < n; ++j) {
    const LD term = static_cast<LD>(z(j)) * bound_of(p.xlo(j), p.xhi(j), z(j));
    gap += term, gap_abs += std::abs(term);
    allowance += std::abs(static_cast<LD>(z(j))) * tol * (1 + std::abs(static_cast<LD>(x(j))));
    LD col = z(j);
    for (Index k = 0; k < m; ++k) col += static_cast<LD>(p.C(k, j)) * y(k);
    residual_x += col * x(j);
    residual_abs += std::abs(static_cast<LD>(z(j)) * x(j));
  }
  const LD rounding = gamma_of(n + m + 2) * (gap_abs + residual_abs);
  return -gap <= (allowance + std::abs(residual_x) + rounding) * (1 + 1e-6L);
}

// Two answers to the same problem: statuses that cannot both be right are an error, and for well-conditioned
// strictly convex problems two certified answers must be the same point (the optimum is unique; an ε-KKT point lies
// within about √(ε·cond)·P of it, where P = 1 + max(‖x‖, max_k (|C||x|)_k) is the largest of the certificate's
// per-row primal scales: a row with huge entries makes P ≫ 1 + ‖x‖, and that row's own violation may be ε·P).
void check_consistent(const qp::ProblemView& p, double infinity, const Outcome& a, const Outcome& b, const Facts& f,
                      double tol, const char* label) {
  using qp::Status;
  const auto deterministic = [](Status s) { return s == Status::kInvalidInput || s == Status::kNonConvex; };
  if (deterministic(a.status) || deterministic(b.status)) {
    SW_FUZZ_CHECK(a.status == b.status, "%s: %s vs %s", label, name_of(a.status), name_of(b.status));
    return;
  }
  const auto contradicts = [&](const Outcome& s, const Outcome& t) {
    if (s.status == Status::kSolved && t.status == Status::kPrimalInfeasible)
      return !feasibility_undecidable(p, s.x, t.y, t.z, tol, infinity);
    return (s.status == Status::kSolved && t.status == Status::kUnbounded) ||
           (s.status == Status::kPrimalInfeasible && t.status == Status::kUnbounded);
  };
  SW_FUZZ_CHECK(!contradicts(a, b) && !contradicts(b, a), "%s: %s vs %s (beyond the certificates' tolerances)", label,
                name_of(a.status), name_of(b.status));
  if (a.status == Status::kSolved && b.status == Status::kSolved && f.clearly_pd()) {
    const double cond = f.max_abs_eig / f.min_eig;
    if (cond <= 1e4) {
      const double scale = std::max(a.primal_scale, b.primal_scale);
      const double diff = (a.x - b.x).lpNorm<Eigen::Infinity>();
      SW_FUZZ_CHECK(diff <= 10.0 * std::sqrt(tol * cond) * scale,
                    "%s: two certified optima differ by %g (scale %g, cond %g)", label, diff, scale, cond);
    }
  }
}

template <class SolverT>
void run(const Decoded& d, SolverT& solver, const char* label) {
  const qp::ProblemView p = view_of(d, d.g);
  const Facts f = facts_of(p, d.settings, solver.max_n(), solver.max_m());
  const Outcome cold = solve_and_check(solver, p, f, false, label);
  const Outcome warm = solve_and_check(solver, p, f, true, label);
  // After a certified solve the warm start begins on the optimal active set: it must certify again (with the
  // automatic iteration limit; an artificial limit of a few iterations may stop either solve anywhere).
  // The one exception: a problem whose feasibility is undecidable at the tolerance (feasibility_undecidable), where
  // the warm solve may certify infeasibility just as rightly.
  if (cold.status == qp::Status::kSolved && d.settings.max_iterations == 0) {
    const bool excused = warm.status == qp::Status::kPrimalInfeasible &&
                         feasibility_undecidable(p, cold.x, warm.y, warm.z, d.settings.kkt_tolerance, d.settings.infinity);
    SW_FUZZ_CHECK(warm.status == qp::Status::kSolved || excused,
                  "%s: cold solved, warm start from its active set gives %s", label, name_of(warm.status));
  }
  check_consistent(p, d.settings.infinity, cold, warm, f, d.settings.kkt_tolerance, label);

  {
    // The other instantiation (dynamic ↔ fixed; for the dynamic one a fresh solver) must agree.
    qp::DenseSolver dense(kMaxN, kMaxM, d.settings);
    const Facts fd = facts_of(p, d.settings, kMaxN, kMaxM);
    const Outcome other = solve_and_check(dense, p, fd, false, "dense cross-check");
    if (!f.size_invalid)
      check_consistent(p, d.settings.infinity, cold, other, f, d.settings.kkt_tolerance, "first solver vs fresh dense");
  }
  if (d.perturbed_resolve) {
    // A neighbouring problem, warm-started from this one (the controller's tick to tick use).
    const VectorXd g2 = d.g + d.g_perturbation;
    const qp::ProblemView p2 = view_of(d, g2);
    const Facts f2 = facts_of(p2, d.settings, solver.max_n(), solver.max_m());
    const Outcome next = solve_and_check(solver, p2, f2, true, "perturbed warm");
    if (!f2.size_invalid) {
      qp::DenseSolver dense(kMaxN, kMaxM, d.settings);
      const Outcome ref = solve_and_check(dense, p2, f2, false, "perturbed cold dense");
      check_consistent(p2, d.settings.infinity, next, ref, f2, d.settings.kkt_tolerance, "perturbed warm vs cold");
    }
  }
}

// SW_FUZZ_DUMP=<file>: write the decoded problem (and its perturbed neighbour) as a .qp file
// (../shared/qp/FORMAT.md), so that a finding can be replayed with `steepwalk qp` and kept as a unit test.
void dump(const Decoded& d) {
  const char* path = std::getenv("SW_FUZZ_DUMP");
  if (path == nullptr) return;
  std::vector<qp::Problem> problems(2);
  for (std::size_t k = 0; k < 2; ++k) {
    qp::Problem& p = problems[k];
    p.name = k == 0 ? "fuzz" : "fuzz-perturbed-g";
    p.H = d.H;
    p.g = k == 0 ? d.g : VectorXd(d.g + d.g_perturbation);
    p.C = d.C;
    p.lo = d.lo;
    p.hi = d.hi;
    p.xlo = d.xlo;
    p.xhi = d.xhi;
  }
  std::ofstream out(path);
  qp::write_qp_stream(out, problems);
  std::fprintf(stderr, "wrote %s (solver kind %d, kkt_tolerance %g, max_iterations %d, fast path %d)\n", path, d.kind,
               d.settings.kkt_tolerance, d.settings.max_iterations, d.settings.use_fast_path ? 1 : 0);
}

}  // namespace

// The exception of feasibility_undecidable excuses only what the certificates' tolerances allow: checked once per
// process on two one-variable problems, 1 ≤ x ≤ u with the Farkas pair y = (−1 on x ≥ 1, +1 on x ≤ u).
void self_check_undecidable() {
  static const bool done = [] {
    const auto excused = [](double u, double x_solved) {
      const Eigen::MatrixXd H = Eigen::MatrixXd::Identity(1, 1), C = Eigen::MatrixXd::Ones(2, 1);
      const VectorXd g = VectorXd::Zero(1), lo = (VectorXd(2) << 1.0, -1e20).finished(),
                     hi = (VectorXd(2) << 1e20, u).finished(), xlo = VectorXd::Constant(1, -1e20),
                     xhi = VectorXd::Constant(1, 1e20);
      const qp::ProblemView p{H, g, C, lo, hi, xlo, xhi};
      return feasibility_undecidable(p, VectorXd::Constant(1, x_solved), (VectorXd(2) << -1.0, 1.0).finished(),
                                     VectorXd::Zero(1), 1e-9, 1e20);
    };
    SW_FUZZ_CHECK(!excused(0.0, 0.5), "feasibility_undecidable excuses x = 0.5 for 1 ≤ x ≤ 0 (gap -1)");
    SW_FUZZ_CHECK(!excused(1.0 - 1e-6, 1.0), "feasibility_undecidable excuses a gap of 1e-6 at tolerance 1e-9");
    SW_FUZZ_CHECK(excused(1.0 - 1e-10, 1.0), "feasibility_undecidable refuses a gap of 1e-10 at tolerance 1e-9");
    return true;
  }();
  (void)done;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  self_check_undecidable();
  ByteReader in(data, size);
  const Decoded d = decode(in);
  dump(d);
  switch (d.kind) {
    case 1: {
      qp::FixedSolver12x20 solver(12, 20, d.settings);
      run(d, solver, "Solver<12,20>");
      break;
    }
    case 2: {
      qp::FixedSolver9x15 solver(9, 15, d.settings);
      run(d, solver, "Solver<9,15>");
      break;
    }
    default: {
      qp::DenseSolver solver(kMaxN, kMaxM, d.settings);
      run(d, solver, "Solver<Dynamic>");
      break;
    }
  }
  return 0;
}
