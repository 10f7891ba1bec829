// Reading and writing the `.qp` text format of ../shared/qp/FORMAT.md. Configuration-time code: it allocates and
// throws; never call it from the control tick.
#pragma once

#include <steepwalk/qp/problem.hpp>

#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

namespace steepwalk::qp {

/// A malformed file. what() reads "FILE:LINE: expected <what>, got '<token>'" (or "... end of file").
class ParseError : public std::runtime_error {
 public:
  ParseError(const std::string& file, int line, const std::string& what);
  [[nodiscard]] const std::string& file() const noexcept { return file_; }
  [[nodiscard]] int line() const noexcept { return line_; }

 private:
  std::string file_;
  int line_;
};

/// All problems of a file, in file order. Throws ParseError (bad content) or std::runtime_error (cannot open).
[[nodiscard]] std::vector<Problem> read_qp_file(const std::string& path);
/// Same, from a stream; `name` is used in error messages.
[[nodiscard]] std::vector<Problem> read_qp_stream(std::istream& in, const std::string& name);
/// Writes problems in the same format (%.17g), so that read_qp_stream(write_qp_stream(p)) == p.
void write_qp_stream(std::ostream& out, const std::vector<Problem>& problems);

}  // namespace steepwalk::qp
