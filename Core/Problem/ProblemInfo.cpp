#include "Core/Problem/ProblemInfo.h"

#include "Core/Common/Text.h"

namespace spacetime {

bool TimePoint::parse(const std::string& text, TimePoint& out) {
  const std::string t = trim(text);
  if (t == "start") {
    out = TimePoint{Kind::Start, 0};
    return true;
  }
  if (t == "end") {
    out = TimePoint{Kind::End, 0};
    return true;
  }
  const auto v = parseDouble(t);
  if (!v) return false;
  out = TimePoint{Kind::Seconds, *v};
  return true;
}

std::string TimePoint::text() const {
  switch (kind) {
    case Kind::Start: return "start";
    case Kind::End: return "end";
    default: return formatDouble(seconds);
  }
}

}  // namespace spacetime
