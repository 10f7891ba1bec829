// The `.qp` text format (../shared/qp/FORMAT.md). The whole input is read into one buffer and tokenised in place
// (string_view tokens, std::from_chars numbers): the 11 MB GRF file has ~1.2 million numbers, and a std::string
// per token would dominate the read time.
#include <steepwalk/qp/qp_file.hpp>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cinttypes>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <istream>
#include <limits>
#include <ostream>
#include <sstream>
#include <string_view>
#include <system_error>

namespace steepwalk::qp {

ParseError::ParseError(const std::string& file, int line, const std::string& what)
    : std::runtime_error(file + ":" + std::to_string(line) + ": " + what), file_(file), line_(line) {}

namespace {

// Which numbers a block accepts: ±inf only where FORMAT.md gives it a meaning (an absent bound).
enum class NumberKind { kFinite, kBound };

class Parser {
 public:
  Parser(std::string_view text, const std::string& name) : text_(text), name_(name) {}

  std::vector<Problem> parse() {
    std::vector<Problem> problems;
    for (;;) {
      const std::string_view tok = next();
      if (tok.empty()) {
        // FORMAT.md: "A file holds one or more problems".
        if (problems.empty()) fail("'problem'");
        return problems;
      }
      if (tok != "problem") fail("'problem'", tok);
      problems.push_back(parse_problem());
    }
  }

 private:
  // One problem after its `problem` keyword, keys in the order of FORMAT.md.
  Problem parse_problem() {
    Problem p;
    const std::string_view name = next();
    if (name.empty()) fail("a problem name");
    p.name.assign(name);

    expect_keyword("n");
    const std::int64_t n = read_integer("a positive integer for n", 1);
    expect_keyword("m");
    const std::int64_t m = read_integer("a non-negative integer for m", 0);
    const auto ni = static_cast<Eigen::Index>(n);
    const auto mi = static_cast<Eigen::Index>(m);

    expect_keyword("H");
    read_matrix(p.H, ni, ni, "H", NumberKind::kFinite);
    expect_keyword("g");
    read_vector(p.g, ni, "g", NumberKind::kFinite);
    if (m > 0) {  // C, lo and hi are omitted when m = 0
      expect_keyword("C");
      read_matrix(p.C, mi, ni, "C", NumberKind::kFinite);
      expect_keyword("lo");
      read_vector(p.lo, mi, "lo", NumberKind::kBound);
      expect_keyword("hi");
      read_vector(p.hi, mi, "hi", NumberKind::kBound);
    } else {
      p.C.resize(0, ni);
      p.lo.resize(0);
      p.hi.resize(0);
    }
    expect_keyword("xlo");
    read_vector(p.xlo, ni, "xlo", NumberKind::kBound);
    expect_keyword("xhi");
    read_vector(p.xhi, ni, "xhi", NumberKind::kBound);

    // Optional keys, each at most once and in this order, then `end`.
    static constexpr std::string_view kOptional[] = {"c0", "fstar", "xstar", "seq", "end"};
    static constexpr const char* kExpected[] = {"'c0', 'fstar', 'xstar', 'seq' or 'end'",
                                                "'fstar', 'xstar', 'seq' or 'end'", "'xstar', 'seq' or 'end'",
                                                "'seq' or 'end'", "'end'"};
    std::size_t first_allowed = 0;
    for (;;) {
      const std::string_view key = next();
      std::size_t k = first_allowed;
      while (k < std::size(kOptional) && key != kOptional[k]) ++k;
      if (k == std::size(kOptional)) fail(kExpected[first_allowed], key);
      first_allowed = k + 1;
      if (key == "c0") {
        p.c0 = read_number("c0", NumberKind::kFinite);
      } else if (key == "fstar") {
        p.fstar = read_number("fstar", NumberKind::kFinite);
      } else if (key == "xstar") {
        Eigen::VectorXd xstar;
        read_vector(xstar, ni, "xstar", NumberKind::kFinite);
        p.xstar = std::move(xstar);
      } else if (key == "seq") {
        p.seq = static_cast<int>(read_integer("a non-negative integer for seq", 0));
        expect_keyword("step");
        p.step = static_cast<int>(read_integer("a non-negative integer for step", 0));
      } else {
        return p;  // end
      }
    }
  }

  // Next token, or an empty view at end of input. Skips white space and `#` comments, counting lines.
  std::string_view next() noexcept {
    for (;;) {
      while (pos_ < text_.size() && is_space(text_[pos_])) {
        if (text_[pos_] == '\n') ++line_;
        ++pos_;
      }
      if (pos_ < text_.size() && text_[pos_] == '#') {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
        continue;
      }
      break;
    }
    token_line_ = line_;
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_]) && text_[pos_] != '#') ++pos_;
    return text_.substr(start, pos_ - start);
  }

  static bool is_space(char c) noexcept {
    return c == ' ' || c == '\n' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
  }

  void expect_keyword(std::string_view keyword) {
    const std::string_view tok = next();
    if (tok == keyword) return;
    // Built piecewise: g++ 12 raises a false -Wrestrict on "'" + std::string(keyword).
    std::string expected(1, '\'');
    expected.append(keyword);
    expected.push_back('\'');
    fail(expected, tok);
  }

  // An integer token in [min_value, INT32_MAX] (the solver sizes are int).
  std::int64_t read_integer(const char* what, std::int64_t min_value) {
    const std::string_view tok = next();
    std::int64_t value = 0;
    const auto [end, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), value);
    if (tok.empty() || ec != std::errc{} || end != tok.data() + tok.size() || value < min_value ||
        value > std::numeric_limits<std::int32_t>::max()) {
      fail(what, tok);
    }
    return value;
  }

  // One number for a scalar key (c0, fstar).
  double read_number(const char* block, NumberKind kind) {
    double value = 0.0;
    read_numbers(1, block, kind, [&value](std::int64_t, double v) { value = v; });
    return value;
  }

  // The syntax strtod accepts for decimal numbers (optional sign, inf/infinity, nan), parsed with the
  // locale-independent std::from_chars (fast_float in libstdc++ 12), which needs no NUL terminator. Hex floats and
  // values out of the double range are rejected. Callers reject NaN (no QP datum is NaN; the solver would refuse it)
  // and ±inf outside the bounds.
  static bool parse_double(std::string_view tok, double& value) noexcept {
    const char* first = tok.data();
    const char* last = tok.data() + tok.size();
    if (first != last && *first == '+') {  // strtod accepts "+1", from_chars does not
      ++first;
      if (first == last || *first == '+' || *first == '-') return false;
    }
    const auto [end, ec] = std::from_chars(first, last, value, std::chars_format::general);
    return ec == std::errc{} && end == last;
  }

  // `count` numbers, each handed to store(k, value) in file order; the first bad token throws.
  template <class Store>
  void read_numbers(std::int64_t count, const char* block, NumberKind kind, Store store) {
    char what[160];
    for (std::int64_t k = 0; k < count; ++k) {
      const std::string_view tok = next();
      double value = 0.0;
      const bool number = parse_double(tok, value);
      const bool nan = number && std::isnan(value);
      const bool bad_inf = number && kind == NumberKind::kFinite && std::isinf(value);
      if (!number || nan || bad_inf) {
        const char* kind_text = kind == NumberKind::kFinite ? "a finite number" : "a number or inf/-inf";
        const char* reason = nan ? "; NaN is not allowed" : bad_inf ? "; inf is only allowed in lo, hi, xlo, xhi" : "";
        std::snprintf(what, sizeof what, "%s for %s (entry %" PRId64 " of %" PRId64 "%s)", kind_text, block, k + 1,
                      count, reason);
        fail(what, tok);
      }
      store(k, value);
    }
  }

  // A corrupt n or m must not make the reader allocate more than the input could fill: each number takes at
  // least two characters (one for the last), so a block that cannot fit is parsed and discarded, which must
  // fail with the usual message (end of file or the first non-number) before anything is allocated for it.
  void check_fits(std::int64_t count, const char* block, NumberKind kind) {
    const auto remaining = static_cast<std::int64_t>(text_.size() - pos_);
    if (count > (remaining + 1) / 2) read_numbers(count, block, kind, [](std::int64_t, double) {});
  }

  void read_matrix(Eigen::MatrixXd& M, Eigen::Index rows, Eigen::Index cols, const char* block, NumberKind kind) {
    check_fits(static_cast<std::int64_t>(rows) * cols, block, kind);
    M.resize(rows, cols);
    // Row-major in the file, column-major in memory.
    read_numbers(M.size(), block, kind, [&M, cols](std::int64_t k, double v) {
      M(static_cast<Eigen::Index>(k) / cols, static_cast<Eigen::Index>(k) % cols) = v;
    });
  }

  void read_vector(Eigen::VectorXd& v, Eigen::Index size, const char* block, NumberKind kind) {
    check_fits(size, block, kind);
    v.resize(size);
    read_numbers(v.size(), block, kind, [&v](std::int64_t k, double x) { v(static_cast<Eigen::Index>(k)) = x; });
  }

  [[noreturn]] void fail(const std::string& expected) const {
    // End of file is reported on the last line that holds anything, not on the empty "line" after a final newline.
    const std::size_t last = text_.find_last_not_of(" \t\r\n\f\v");
    const int line =
        last == std::string_view::npos
            ? 1
            : 1 + static_cast<int>(std::count(text_.begin(), text_.begin() + static_cast<std::ptrdiff_t>(last), '\n'));
    throw ParseError(name_, line, "expected " + expected + ", got end of file");
  }
  [[noreturn]] void fail(const std::string& expected, std::string_view tok) const {
    if (tok.empty()) fail(expected);
    // Keep the message readable when the offending token is a megabyte of garbage.
    constexpr std::size_t kMaxShown = 40;
    std::string shown(tok.substr(0, kMaxShown));
    if (tok.size() > kMaxShown) shown += "...";
    throw ParseError(name_, token_line_, "expected " + expected + ", got '" + shown + "'");
  }

  std::string_view text_;
  const std::string& name_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int token_line_ = 1;
};

}  // namespace

std::vector<Problem> read_qp_stream(std::istream& in, const std::string& name) {
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw std::runtime_error("cannot read '" + name + "'");
  const std::string text = std::move(buffer).str();
  return Parser(text, name).parse();
}

std::vector<Problem> read_qp_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open '" + path + "': " + std::strerror(errno));
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0, std::ios::beg);
  std::string text;
  if (size > 0) {
    text.resize(static_cast<std::size_t>(size));
    in.read(text.data(), size);
    if (in.gcount() != size) throw std::runtime_error("cannot read '" + path + "'");
  }
  return Parser(text, path).parse();
}

namespace {

void check_writable(const Problem& p) {
  const Eigen::Index n = p.n();
  const Eigen::Index m = p.m();
  const auto bad = [&p](const std::string& what) {
    throw std::invalid_argument("write_qp_stream: problem '" + p.name + "': " + what);
  };
  if (p.name.empty()) bad("empty name");
  for (const char c : p.name) {
    if (c == '#' || c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v') {
      bad("the name must not contain white space or '#'");
    }
  }
  if (n <= 0) bad("n = " + std::to_string(n) + " (must be positive)");
  if (p.H.rows() != n || p.H.cols() != n) {
    bad("H is " + std::to_string(p.H.rows()) + "x" + std::to_string(p.H.cols()) +
        ", expected n x n = " + std::to_string(n) + "x" + std::to_string(n));
  }
  if (p.C.cols() != n && m > 0)
    bad("C has " + std::to_string(p.C.cols()) + " columns, expected n = " + std::to_string(n));
  if (p.lo.size() != m || p.hi.size() != m) bad("lo/hi sizes differ from m = " + std::to_string(m));
  if (p.xlo.size() != n || p.xhi.size() != n) bad("xlo/xhi sizes differ from n = " + std::to_string(n));
  if (p.xstar && p.xstar->size() != n) bad("xstar has " + std::to_string(p.xstar->size()) + " entries, expected n");
  if (p.seq >= 0 && p.step < 0) bad("seq is set but step = " + std::to_string(p.step));
}

class Writer {
 public:
  explicit Writer(std::ostream& out) : out_(out) {}
  void number(double v) {
    char buf[40];
    // %.17g round-trips every double exactly; it prints inf/-inf for absent bounds.
    const int len = std::snprintf(buf, sizeof buf, "%.17g", v);
    out_.put(' ');
    out_.write(buf, len);
  }
  void line(const char* key, const Eigen::Ref<const Eigen::VectorXd>& v) {
    out_ << key;
    for (Eigen::Index i = 0; i < v.size(); ++i) number(v(i));
    out_.put('\n');
  }
  void matrix(const char* key, const Eigen::MatrixXd& M) {
    out_ << key << '\n';
    for (Eigen::Index i = 0; i < M.rows(); ++i) {
      // One row per line; skip the separator before the first number.
      char buf[40];
      for (Eigen::Index j = 0; j < M.cols(); ++j) {
        const int len = std::snprintf(buf, sizeof buf, "%.17g", M(i, j));
        if (j > 0) out_.put(' ');
        out_.write(buf, len);
      }
      out_.put('\n');
    }
  }

 private:
  std::ostream& out_;
};

}  // namespace

void write_qp_stream(std::ostream& out, const std::vector<Problem>& problems) {
  Writer w(out);
  for (const Problem& p : problems) {
    check_writable(p);
    out << "problem " << p.name << '\n' << "n " << p.n() << '\n' << "m " << p.m() << '\n';
    w.matrix("H", p.H);
    w.line("g", p.g);
    if (p.m() > 0) {
      w.matrix("C", p.C);
      w.line("lo", p.lo);
      w.line("hi", p.hi);
    }
    w.line("xlo", p.xlo);
    w.line("xhi", p.xhi);
    out << "c0";
    w.number(p.c0);
    out << '\n';
    if (p.fstar) {
      out << "fstar";
      w.number(*p.fstar);
      out << '\n';
    }
    if (p.xstar) w.line("xstar", *p.xstar);
    if (p.seq >= 0) out << "seq " << p.seq << " step " << p.step << '\n';
    out << "end\n";
  }
  if (!out) throw std::runtime_error("write_qp_stream: write failed");
}

}  // namespace steepwalk::qp
