#include "Core/Common/Text.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>

namespace spacetime {

std::string trim(const std::string& text) {
  const auto begin = text.find_first_not_of(" \t\r\n");
  if (begin == std::string::npos) return "";
  const auto end = text.find_last_not_of(" \t\r\n");
  return text.substr(begin, end - begin + 1);
}

std::optional<double> parseDouble(const std::string& text) {
  const std::string t = trim(text);
  if (t.empty()) return std::nullopt;
  std::string lower = t;
  std::transform(lower.begin(), lower.end(), lower.begin(), ::tolower);
  if (lower == "inf" || lower == "+inf" || lower == "infinity") return std::numeric_limits<double>::infinity();
  if (lower == "-inf" || lower == "-infinity") return -std::numeric_limits<double>::infinity();
  if (lower == "nan") return std::numeric_limits<double>::quiet_NaN();
  // strtod, not from_chars: it is locale-free for "C" and handles every form OpenSim writes.
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(t.c_str(), &end);
  if (end != t.c_str() + t.size()) return std::nullopt;
  // ERANGE on underflow (e.g. 5e-324) still gives the nearest double: keep it. Overflow is junk.
  if (errno == ERANGE && std::isinf(value)) return std::nullopt;
  return value;
}

std::optional<int> parseInt(const std::string& text) {
  const std::string t = trim(text);
  if (t.empty()) return std::nullopt;
  int value = 0;
  const char* first = t.c_str();
  if (*first == '+') ++first;
  const auto [ptr, ec] = std::from_chars(first, t.c_str() + t.size(), value);
  if (ec != std::errc() || ptr != t.c_str() + t.size()) return std::nullopt;
  return value;
}

std::optional<bool> parseBool(const std::string& text) {
  const std::string t = trim(text);
  if (t == "true" || t == "1") return true;
  if (t == "false" || t == "0") return false;
  return std::nullopt;
}

std::vector<std::string> splitWhitespace(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string word; in >> word;) out.push_back(word);
  return out;
}

std::string formatShort(double value, int significantDigits) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*g", significantDigits, value);
  return buffer;
}

std::string formatDouble(double value) {
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  if (std::isnan(value)) return "nan";
  char buffer[64];
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, ptr);
}

int editDistance(const std::string& a, const std::string& b) {
  std::vector<int> previous(b.size() + 1), current(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) previous[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    current[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      const int substitution = previous[j - 1] + (std::tolower(a[i - 1]) == std::tolower(b[j - 1]) ? 0 : 1);
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
    }
    std::swap(previous, current);
  }
  return previous[b.size()];
}

namespace {
/// The longest name didYouMean looks for a near miss of.
constexpr size_t kLongestHintedName = 256;
}  // namespace

std::string didYouMean(const std::string& name, const std::vector<std::string>& candidates) {
  // No one mistypes a name this long, and the edit distance costs the product of the lengths: a
  // file's long link or frame names would make one hint take seconds.
  if (name.size() > kLongestHintedName) return "";
  // The name in another case is the likeliest meaning (poseattime for PoseAtTime), however far
  // the letters' cases put it.
  auto lower = [](std::string text) {
    for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return text;
  };
  for (const auto& candidate : candidates)
    if (candidate != name && lower(candidate) == lower(name)) return " (did you mean '" + candidate + "'?)";
  // A near miss: a few edits, relative to the length of the name.
  const int allowed = std::max<int>(2, static_cast<int>(name.size()) / 3);
  const std::string* best = nullptr;
  int bestDistance = std::numeric_limits<int>::max();
  for (const auto& candidate : candidates) {
    // Lengths further apart than `allowed` are more edits apart than that (and not a near miss).
    if (std::abs(static_cast<long>(candidate.size()) - static_cast<long>(name.size())) > allowed) continue;
    const int d = editDistance(name, candidate);
    if (d < bestDistance) {
      bestDistance = d;
      best = &candidate;
    }
  }
  if (best && bestDistance > 0 && bestDistance <= allowed) return " (did you mean '" + *best + "'?)";
  return "";
}

std::string joinNames(const std::vector<std::string>& names, const std::string& sep) {
  std::string out;
  for (size_t i = 0; i < names.size(); ++i) out += (i ? sep : "") + names[i];
  return out;
}

}  // namespace spacetime
