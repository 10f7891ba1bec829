// The `.qp` reader and writer (src/qp/qp_file.cpp, ../shared/qp/FORMAT.md): exact round trips, every ParseError
// with its FILE:LINE, and the documented contents of the shared problem sets.
#define BOOST_TEST_MODULE qp_file_unit
#define BOOST_TEST_DYN_LINK
#include <boost/test/unit_test.hpp>

#include <property.hpp>
#include <steepwalk/qp/qp_file.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace qp = steepwalk::qp;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string shared_dir() {
  const char* dir = std::getenv("STEEPWALK_SHARED_DIR");
  BOOST_TEST_REQUIRE(dir != nullptr, "STEEPWALK_SHARED_DIR is not set (ctest sets it)");
  return dir;
}

// Bit-for-bit equality (so -0.0 differs from 0.0 and inf compares equal to inf).
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

template <class A, class B>
bool same_bits(const A& a, const B& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return false;
  for (Eigen::Index j = 0; j < a.cols(); ++j) {
    for (Eigen::Index i = 0; i < a.rows(); ++i) {
      if (!same_bits(a(i, j), b(i, j))) return false;
    }
  }
  return true;
}

// Empty string when equal, else the first field that differs.
std::string difference(const qp::Problem& a, const qp::Problem& b) {
  if (a.name != b.name) return "name";
  if (!same_bits(a.H, b.H)) return "H";
  if (!same_bits(a.g, b.g)) return "g";
  if (!same_bits(a.C, b.C)) return "C";
  if (!same_bits(a.lo, b.lo)) return "lo";
  if (!same_bits(a.hi, b.hi)) return "hi";
  if (!same_bits(a.xlo, b.xlo)) return "xlo";
  if (!same_bits(a.xhi, b.xhi)) return "xhi";
  if (!same_bits(a.c0, b.c0)) return "c0";
  if (a.fstar.has_value() != b.fstar.has_value() || (a.fstar && !same_bits(*a.fstar, *b.fstar))) return "fstar";
  if (a.xstar.has_value() != b.xstar.has_value() || (a.xstar && !same_bits(*a.xstar, *b.xstar))) return "xstar";
  if (a.seq != b.seq || a.step != b.step) return "seq/step";
  return "";
}

std::vector<qp::Problem> round_trip(const std::vector<qp::Problem>& problems) {
  std::ostringstream out;
  qp::write_qp_stream(out, problems);
  std::istringstream in(out.str());
  return qp::read_qp_stream(in, "round-trip");
}

std::vector<qp::Problem> parse(const std::string& text, const std::string& name = "t.qp") {
  std::istringstream in(text);
  return qp::read_qp_stream(in, name);
}

// A problem with the awkward values: ±inf bounds, -0.0, a subnormal, extremes of the double range, seq.
qp::Problem awkward_problem() {
  qp::Problem p;
  p.name = "awkward_1";
  p.H.resize(3, 3);
  p.H << 4.0, -0.0, 1e-300, -0.0, 2.5, std::numeric_limits<double>::denorm_min(), 1e-300,
      std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::max();
  p.g.resize(3);
  p.g << 0.1, -1.0 / 3.0, std::numeric_limits<double>::lowest();
  p.C.resize(2, 3);
  p.C << 1, 2, 3, 0.30000000000000004, -7e22, 5e-324;
  p.lo.resize(2);
  p.lo << -kInf, 1.0;
  p.hi.resize(2);
  p.hi << 0.0, kInf;
  p.xlo = Eigen::VectorXd::Constant(3, -kInf);
  p.xhi.resize(3);
  p.xhi << kInf, 2.0, -0.0;
  p.c0 = 6915763.0133434907;
  p.fstar = 0.1822356041520834;
  p.xstar = Eigen::VectorXd::LinSpaced(3, -1.0, 1.0) / 3.0;
  p.seq = 7;
  p.step = 49;
  return p;
}

qp::Problem no_rows_problem() {
  qp::Problem p;
  p.name = "unconstrained";
  p.H = Eigen::MatrixXd::Identity(2, 2);
  p.g = Eigen::VectorXd::Ones(2);
  p.C.resize(0, 2);
  p.lo.resize(0);
  p.hi.resize(0);
  p.xlo = Eigen::VectorXd::Constant(2, -kInf);
  p.xhi = Eigen::VectorXd::Constant(2, kInf);
  return p;
}

// The two-variable problem used by the error cases below, written out by hand (line numbers matter).
const std::string kGoodHead =
    "problem a\n"   // 1
    "n 2\n"         // 2
    "m 1\n"         // 3
    "H\n"           // 4
    "1 0\n"         // 5
    "0 1\n"         // 6
    "g 1 -1\n"      // 7
    "C\n"           // 8
    "1 1\n"         // 9
    "lo -inf\n"     // 10
    "hi 1\n"        // 11
    "xlo -1 -1\n"   // 12
    "xhi inf 2\n";  // 13

}  // namespace

BOOST_AUTO_TEST_CASE(round_trip_is_bit_exact) {
  const std::vector<qp::Problem> problems = {awkward_problem(), no_rows_problem(), awkward_problem()};
  const std::vector<qp::Problem> back = round_trip(problems);
  BOOST_TEST_REQUIRE(back.size() == problems.size());
  for (std::size_t i = 0; i < problems.size(); ++i) BOOST_TEST(difference(problems[i], back[i]) == "", "problem " << i);
  BOOST_TEST(std::signbit(back[0].xhi(2)));  // -0.0 survives
  BOOST_TEST(back[0].H(1, 2) == std::numeric_limits<double>::denorm_min());
  BOOST_TEST(back[1].m() == 0);
  BOOST_TEST(back[1].C.cols() == 2);
  BOOST_TEST(!back[1].fstar.has_value());
  BOOST_TEST(!back[1].xstar.has_value());
  BOOST_TEST(back[1].seq == -1);
}

BOOST_AUTO_TEST_CASE(m_zero_omits_rows_in_output) {
  std::ostringstream out;
  qp::write_qp_stream(out, {no_rows_problem()});
  const std::string text = out.str();
  BOOST_TEST(text.find("\nC\n") == std::string::npos);
  BOOST_TEST(text.find("\nlo") == std::string::npos);
  BOOST_TEST(text.find("\nhi") == std::string::npos);
  BOOST_TEST(text.find("\nm 0\n") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(comments_inf_and_seq_are_read) {
  const std::string text =
      "# leading comment\n"
      "problem p1 # trailing comment\n"
      "n 2 m 0   # keys need not be on their own lines\n"
      "H 2 0#glued comment\n"
      "  0 +2e0\n"
      "# comment between numbers\n"
      "g -1 1\n"
      "xlo -inf -INF\n"
      "xhi inf Infinity\n"
      "c0 3.5\n"
      "seq 4 step 12\n"
      "end\n"
      "problem p2 n 1 m 1 H 1 g 0 C 1 lo 0 hi 0 xlo -1 xhi 1 fstar 0 xstar 0 end";
  const std::vector<qp::Problem> ps = parse(text);
  BOOST_TEST_REQUIRE(ps.size() == 2u);
  BOOST_TEST(ps[0].name == "p1");
  BOOST_TEST(ps[0].n() == 2);
  BOOST_TEST(ps[0].m() == 0);
  BOOST_TEST(ps[0].H(1, 1) == 2.0);
  BOOST_TEST(ps[0].H(0, 1) == 0.0);
  BOOST_TEST(ps[0].g(0) == -1.0);
  BOOST_TEST((std::isinf(ps[0].xlo(1)) && ps[0].xlo(1) < 0));
  BOOST_TEST((std::isinf(ps[0].xhi(1)) && ps[0].xhi(1) > 0));
  BOOST_TEST(ps[0].c0 == 3.5);
  BOOST_TEST(ps[0].seq == 4);
  BOOST_TEST(ps[0].step == 12);
  BOOST_TEST(!ps[0].fstar.has_value());
  BOOST_TEST(ps[1].m() == 1);
  BOOST_TEST(ps[1].lo(0) == ps[1].hi(0));
  BOOST_TEST(ps[1].c0 == 0.0);  // default
  BOOST_TEST_REQUIRE(ps[1].fstar.has_value());
  BOOST_TEST_REQUIRE(ps[1].xstar.has_value());
  BOOST_TEST(ps[1].xstar->size() == 1);
  BOOST_TEST(ps[1].seq == -1);
}

BOOST_AUTO_TEST_CASE(row_major_matrices) {
  const std::vector<qp::Problem> ps =
      parse("problem r n 2 m 3 H 1 2 2 5 g 0 0 C 1 2 3 4 5 6 lo 0 0 0 hi 1 1 1 xlo 0 0 xhi 1 1 end");
  BOOST_TEST_REQUIRE(ps.size() == 1u);
  BOOST_TEST(ps[0].H(0, 1) == 2.0);
  BOOST_TEST(ps[0].H(1, 1) == 5.0);
  BOOST_TEST(ps[0].C(0, 1) == 2.0);
  BOOST_TEST(ps[0].C(1, 0) == 3.0);
  BOOST_TEST(ps[0].C(2, 1) == 6.0);
}

BOOST_AUTO_TEST_CASE(parse_errors_name_file_and_line) {
  struct Case {
    std::string text;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"", "t.qp:1: expected 'problem', got end of file"},
      {"# only a comment\n\n", "t.qp:1: expected 'problem', got end of file"},
      {"problm a\n", "t.qp:1: expected 'problem', got 'problm'"},
      {"problem", "t.qp:1: expected a problem name, got end of file"},
      {"problem a\nn 0\n", "t.qp:2: expected a positive integer for n, got '0'"},
      {"problem a\nn -3\n", "t.qp:2: expected a positive integer for n, got '-3'"},
      {"problem a\nn 2.5\n", "t.qp:2: expected a positive integer for n, got '2.5'"},
      {"problem a\nn two\n", "t.qp:2: expected a positive integer for n, got 'two'"},
      {"problem a\nn 99999999999\n", "t.qp:2: expected a positive integer for n, got '99999999999'"},
      {"problem a\nn 2\nm -1\n", "t.qp:3: expected a non-negative integer for m, got '-1'"},
      {"problem a\nm 1\n", "t.qp:2: expected 'n', got 'm'"},
      // missing key
      {"problem a\nn 2\nm 0\nH\n1 0\n0 1\nxlo 0 0\n", "t.qp:7: expected 'g', got 'xlo'"},
      // too few numbers
      {"problem a\nn 2\nm 0\nH\n1 0\n0 1\ng 1\nxlo 0 0\n",
       "t.qp:8: expected a finite number for g (entry 2 of 2), got 'xlo'"},
      // too many numbers
      {"problem a\nn 2\nm 0\nH\n1 0\n0 1\ng 1 2 3\n", "t.qp:7: expected 'xlo', got '3'"},
      // not a number
      {"problem a\nn 2\nm 0\nH\n1 x\n", "t.qp:5: expected a finite number for H (entry 2 of 4), got 'x'"},
      {"problem a\nn 2\nm 0\nH\n1 1.5.2\n", "t.qp:5: expected a finite number for H (entry 2 of 4), got '1.5.2'"},
      {"problem a\nn 2\nm 0\nH\n1 +-1\n", "t.qp:5: expected a finite number for H (entry 2 of 4), got '+-1'"},
      {"problem a\nn 2\nm 0\nH\n1 0x10\n", "t.qp:5: expected a finite number for H (entry 2 of 4), got '0x10'"},
      {"problem a\nn 2\nm 0\nH\n1 1e400\n", "t.qp:5: expected a finite number for H (entry 2 of 4), got '1e400'"},
      // NaN and misplaced inf
      {"problem a\nn 2\nm 0\nH\n1 0\n0 1\ng nan 1\n",
       "t.qp:7: expected a finite number for g (entry 1 of 2; NaN is not allowed), got 'nan'"},
      {kGoodHead.substr(0, kGoodHead.find("lo -inf")) + "lo NaN\n",
       "t.qp:10: expected a number or inf/-inf for lo (entry 1 of 1; NaN is not allowed), got 'NaN'"},
      {"problem a\nn 2\nm 0\nH\ninf 0\n",
       "t.qp:5: expected a finite number for H (entry 1 of 4; inf is only allowed in lo, hi, xlo, xhi), got 'inf'"},
      // rows given although m = 0
      {"problem a\nn 1\nm 0\nH 1\ng 0\nC 1\n", "t.qp:6: expected 'xlo', got 'C'"},
      // rows missing although m > 0
      {"problem a\nn 1\nm 1\nH 1\ng 0\nxlo 0\n", "t.qp:6: expected 'C', got 'xlo'"},
      // unknown key, order of optional keys, seq syntax
      {kGoodHead + "foo 1\nend\n", "t.qp:14: expected 'c0', 'fstar', 'xstar', 'seq' or 'end', got 'foo'"},
      {kGoodHead + "fstar 1\nc0 2\nend\n", "t.qp:15: expected 'xstar', 'seq' or 'end', got 'c0'"},
      {kGoodHead + "c0 1\nc0 2\nend\n", "t.qp:15: expected 'fstar', 'xstar', 'seq' or 'end', got 'c0'"},
      {kGoodHead + "seq 1 2\nend\n", "t.qp:14: expected 'step', got '2'"},
      {kGoodHead + "seq -1 step 2\nend\n", "t.qp:14: expected a non-negative integer for seq, got '-1'"},
      {kGoodHead + "xstar 1\nend\n", "t.qp:15: expected a finite number for xstar (entry 2 of 2), got 'end'"},
      {kGoodHead + "c0 inf\nend\n",
       "t.qp:14: expected a finite number for c0 (entry 1 of 1; inf is only allowed in lo, hi, xlo, xhi), got 'inf'"},
      // missing end
      {kGoodHead, "t.qp:13: expected 'c0', 'fstar', 'xstar', 'seq' or 'end', got end of file"},
      {kGoodHead + "c0 1\n\n\n", "t.qp:14: expected 'fstar', 'xstar', 'seq' or 'end', got end of file"},
      // the second problem's line numbers continue from the first
      {kGoodHead + "end\n" + kGoodHead + "end\nproblem b\nn 1\nm 0\nH 1\ng 1\nxlo 0\nxhi 1 2\n",
       "t.qp:35: expected 'c0', 'fstar', 'xstar', 'seq' or 'end', got '2'"},
      // a corrupt size must not allocate n*n doubles: the short block fails like any other
      {"problem a\nn 2000000000\nm 0\nH\n1 2\n",
       "t.qp:5: expected a finite number for H (entry 3 of 4000000000000000000), got end of file"},
      {"problem a\nn 1\nm 2000000000\nH 1\ng 1\nC 1 2 3\n",
       "t.qp:6: expected a finite number for C (entry 4 of 2000000000), got end of file"},
  };
  for (const Case& c : cases) {
    BOOST_TEST_CONTEXT("input: " << c.text) {
      try {
        (void)parse(c.text);
        BOOST_ERROR("no ParseError; expected: " << c.message);
      } catch (const qp::ParseError& e) {
        BOOST_TEST(std::string(e.what()) == c.message);
        BOOST_TEST(e.file() == "t.qp");
        const std::string prefix = "t.qp:" + std::to_string(e.line()) + ": ";
        BOOST_TEST(std::string(e.what()).rfind(prefix, 0) == 0u);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(a_long_bad_token_is_shortened) {
  const std::string junk(1000, 'x');
  try {
    (void)parse("problem a\nn " + junk);
    BOOST_ERROR("no ParseError");
  } catch (const qp::ParseError& e) {
    BOOST_TEST(std::string(e.what()) == "t.qp:2: expected a positive integer for n, got '" + junk.substr(0, 40) + "...'");
  }
}

BOOST_AUTO_TEST_CASE(file_errors) {
  BOOST_CHECK_THROW((void)qp::read_qp_file("/nonexistent/steepwalk/none.qp"), std::runtime_error);
  try {
    (void)qp::read_qp_file("/nonexistent/steepwalk/none.qp");
  } catch (const qp::ParseError&) {
    BOOST_ERROR("a missing file is not a ParseError");
  } catch (const std::runtime_error& e) {
    BOOST_TEST(std::string(e.what()).find("/nonexistent/steepwalk/none.qp") != std::string::npos);
  }
  // read_qp_file names the path in its messages.
  const std::string path = (std::filesystem::temp_directory_path() / "steepwalk_qp_file_unit_bad.qp").string();
  {
    std::ofstream out(path);
    out << "problem a\nn 1\nm 0\nH 1\ng x\n";
  }
  try {
    (void)qp::read_qp_file(path);
    BOOST_ERROR("no ParseError");
  } catch (const qp::ParseError& e) {
    BOOST_TEST(std::string(e.what()) == path + ":5: expected a finite number for g (entry 1 of 1), got 'x'");
  }
  std::filesystem::remove(path);
}

BOOST_AUTO_TEST_CASE(writer_rejects_unwritable_problems) {
  qp::Problem p = no_rows_problem();
  p.name = "has space";
  BOOST_CHECK_THROW(round_trip({p}), std::invalid_argument);
  p.name = "";
  BOOST_CHECK_THROW(round_trip({p}), std::invalid_argument);
  p = no_rows_problem();
  p.g.resize(3);
  BOOST_CHECK_THROW(round_trip({p}), std::invalid_argument);
  p = no_rows_problem();
  p.seq = 1;  // step missing
  BOOST_CHECK_THROW(round_trip({p}), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(grf_file_has_documented_contents) {
  const std::string path = shared_dir() + "/qp/grf-groove-dev.qp";
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<qp::Problem> ps = qp::read_qp_file(path);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  BOOST_TEST_MESSAGE("read " << ps.size() << " problems in " << seconds << " s");
  BOOST_TEST(ps.size() == 2500u);
  int four_feet = 0, three_feet = 0, with_seq = 0, with_refs = 0;
  std::map<int, int> seq_lengths;
  for (const qp::Problem& p : ps) {
    if (p.n() == 12 && p.m() == 20) ++four_feet;
    if (p.n() == 9 && p.m() == 15) ++three_feet;
    if (p.seq >= 0) {
      ++with_seq;
      // Problems of one sequence come in tick order.
      BOOST_TEST(p.step == seq_lengths[p.seq]);
      ++seq_lengths[p.seq];
    }
    if (p.fstar && p.xstar && p.xstar->size() == p.n()) ++with_refs;
  }
  BOOST_TEST(four_feet == 1674);
  BOOST_TEST(three_feet == 826);
  BOOST_TEST(with_refs == 2500);
  BOOST_TEST(with_seq == 2000);
  BOOST_TEST(seq_lengths.size() == 40u);
  // Everything read can be written and read back unchanged.
  const std::vector<qp::Problem> back = round_trip(ps);
  BOOST_TEST_REQUIRE(back.size() == ps.size());
  std::size_t mismatches = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) mismatches += difference(ps[i], back[i]).empty() ? 0 : 1;
  BOOST_TEST(mismatches == 0u);
#if defined(NDEBUG) && !defined(__SANITIZE_ADDRESS__)
  BOOST_TEST(seconds < 1.0, "reading the GRF file took " << seconds << " s (Release budget: well under 1 s)");
#endif
}

BOOST_AUTO_TEST_CASE(maros_meszaros_files_have_documented_contents) {
  // n and m of each problem, from ../shared/qp/maros-meszaros/README.md.
  const std::map<std::string, std::pair<int, int>> expected = {
      {"HS21", {2, 1}},        {"HS35", {3, 1}},       {"HS35MOD", {3, 1}},   {"HS51", {5, 3}},
      {"HS76", {4, 3}},        {"HS118", {15, 17}},    {"QPTEST", {2, 2}},    {"DUALC1", {9, 215}},
      {"DUALC5", {8, 278}},    {"HS52", {5, 3}},       {"HS53", {5, 3}},      {"HS268", {5, 5}},
      {"GENHS28", {10, 8}},    {"ZECEVIC2", {2, 2}},   {"DUALC2", {7, 229}},  {"DUALC8", {8, 503}},
      {"TAME", {2, 1}},        {"LOTSCHD", {12, 7}},   {"QAFIRO", {32, 27}},  {"KSIP", {20, 1001}},
      {"CVXQP1_S", {100, 50}}, {"CVXQP2_S", {100, 25}}, {"CVXQP3_S", {100, 75}}, {"DUAL1", {85, 1}},
      {"DUAL2", {96, 1}},      {"DUAL4", {75, 1}},     {"QADLITTL", {97, 56}}, {"QPCBLEND", {83, 74}},
  };
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(shared_dir() + "/qp/maros-meszaros")) {
    if (entry.path().extension() != ".qp") continue;
    ++files;
    const std::string stem = entry.path().stem().string();
    BOOST_TEST_CONTEXT(stem) {
      const std::vector<qp::Problem> ps = qp::read_qp_file(entry.path().string());
      BOOST_TEST_REQUIRE(ps.size() == 1u);
      const qp::Problem& p = ps[0];
      BOOST_TEST(p.name == stem);
      const auto it = expected.find(stem);
      BOOST_TEST_REQUIRE((it != expected.end()));
      BOOST_TEST(p.n() == it->second.first);
      BOOST_TEST(p.m() == it->second.second);
      BOOST_TEST(p.fstar.has_value());
      BOOST_TEST(p.xstar.has_value());
      BOOST_TEST(difference(p, round_trip(ps).at(0)) == "");
    }
  }
  BOOST_TEST(files == expected.size());
}

// Random problems, including infinite bounds, -0.0 and extreme magnitudes, survive write → read unchanged.
RC_BOOST_PROP(round_trip_of_random_problems, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  const auto n = *rc::gen::inRange<Eigen::Index>(1, 7);
  const auto m = *rc::gen::inRange<Eigen::Index>(0, 7);
  const auto finite = rc::gen::suchThat(rc::gen::arbitrary<double>(), [](double v) { return std::isfinite(v); });
  const auto bound = rc::gen::oneOf(finite, rc::gen::element(kInf, -kInf, -0.0));
  const auto fill = [](Eigen::MatrixXd& M, Eigen::Index rows, Eigen::Index cols, const auto& gen) {
    M.resize(rows, cols);
    for (Eigen::Index k = 0; k < M.size(); ++k) M.data()[k] = *gen;
  };
  qp::Problem p;
  p.name = "rc_" + std::to_string(*rc::gen::inRange(0, 1000000));
  fill(p.H, n, n, finite);
  Eigen::MatrixXd tmp;
  fill(tmp, n, 1, finite);
  p.g = tmp;
  fill(p.C, m, n, finite);
  fill(tmp, m, 1, bound);
  p.lo = tmp;
  fill(tmp, m, 1, bound);
  p.hi = tmp;
  fill(tmp, n, 1, bound);
  p.xlo = tmp;
  fill(tmp, n, 1, bound);
  p.xhi = tmp;
  p.c0 = *finite;
  if (*rc::gen::arbitrary<bool>()) p.fstar = *finite;
  if (*rc::gen::arbitrary<bool>()) {
    fill(tmp, n, 1, finite);
    p.xstar = Eigen::VectorXd(tmp);
  }
  if (*rc::gen::arbitrary<bool>()) {
    p.seq = *rc::gen::inRange(0, 100000);
    p.step = *rc::gen::inRange(0, 100000);
  }
  const std::vector<qp::Problem> back = round_trip({p, p});
  RC_ASSERT(back.size() == 2u);
  RC_ASSERT(difference(p, back[0]) == "");
  RC_ASSERT(difference(p, back[1]) == "");
}
