#include "Core/Common/InputLimits.h"

#include <optional>
#include <vector>

#include "Core/Common/Error.h"
#include "Core/Common/Text.h"

namespace spacetime {

InputLimits& inputLimits() {
  static InputLimits limits;
  return limits;
}

void setInputLimit(const std::string& assignment) {
  const auto equals = assignment.find('=');
  const std::string name = trim(assignment.substr(0, equals));
  const std::vector<std::string> names{"intervals", "list-length", "bodies"};
  int* target = name == "intervals"     ? &inputLimits().intervals
                : name == "list-length" ? &inputLimits().listLength
                : name == "bodies"      ? &inputLimits().bodies
                                        : nullptr;
  if (!target)
    throw Error("--limit " + assignment + ": unknown limit '" + name + "'; expected intervals, list-length or bodies" +
                didYouMean(name, names));
  const auto value = equals == std::string::npos ? std::nullopt : parseInt(trim(assignment.substr(equals + 1)));
  if (!value || *value < 1)
    throw Error("--limit " + assignment + ": expected " + name + "=N with N a positive integer");
  *target = *value;
}

std::string limitText(int limit, const char* unit, const char* name) {
  return "above the limit of " + std::to_string(limit) + " " + unit + " (raise it with --limit " + name + "=N)";
}

}  // namespace spacetime
