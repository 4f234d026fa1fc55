#include "Core/Common/Error.h"

namespace spacetime {
namespace {
std::string format(const std::string& file, int line, const std::string& path,
                   const std::string& message) {
  std::string s = file.empty() ? std::string("<input>") : file;
  if (line > 0) s += ":" + std::to_string(line);
  s += ": error: ";
  if (!path.empty()) s += path + ": ";
  return s + message;
}
}  // namespace

InputError::InputError(std::string file, int line, std::string elementPath, std::string message)
    : Error(format(file, line, elementPath, message)),
      file_(std::move(file)),
      line_(line),
      elementPath_(std::move(elementPath)),
      message_(std::move(message)) {}

}  // namespace spacetime
