#pragma once
/// \file error.hpp  The one exception type the kernel throws.
#include <stdexcept>
#include <string>

namespace runsafe {

/// Every error the kernel reports. The message names what was wrong and, where there is one,
/// the file, line and field ("G3.yaml:14: level L1: 'plateau' must be ...").
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An error located in an input file: formats "file:line: what" (line omitted when 0).
class InputError : public Error {
 public:
  InputError(const std::string& file, std::size_t line, const std::string& what)
      : Error(format(file, line, what)), file_(file), line_(line) {}
  /// File the error is in.
  const std::string& file() const noexcept { return file_; }
  /// 1-based line, or 0 when the error is not tied to a line.
  std::size_t line() const noexcept { return line_; }

 private:
  static std::string format(const std::string& file, std::size_t line, const std::string& what) {
    // Appends piecewise: GCC 12 warns (-Wrestrict, a false positive) on chained operator+.
    std::string s;
    s.reserve(file.size() + what.size() + 24);
    s.append(file);
    if (line > 0) s.append(":").append(std::to_string(line));
    s.append(": ").append(what);
    return s;
  }
  std::string file_;
  std::size_t line_;
};

}  // namespace runsafe
