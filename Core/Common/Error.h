#pragma once
/// @file Error types. Every failure a user can cause is reported as one of these, never as a
/// crash: the tool catches them at the top level, prints the message on one line and exits
/// non-zero.
#include <stdexcept>
#include <string>

namespace spacetime {

/// Any error spacetime reports to its user.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An error in an input file (setup, model, trajectory), located at a file, a line and an
/// element path such as `SpacetimeTool/objectives/Effort[name=effort]/weight`.
/// what() reads `FILE:LINE: error: PATH: MESSAGE` (path omitted when empty; line 0 = unknown).
class InputError : public Error {
 public:
  InputError(std::string file, int line, std::string elementPath, std::string message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& elementPath() const { return elementPath_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  std::string elementPath_;
  std::string message_;
};

}  // namespace spacetime
