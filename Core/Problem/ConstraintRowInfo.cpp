#include "Core/Problem/ConstraintRowInfo.h"

#include "Core/Common/Text.h"

namespace spacetime {

namespace {

// Four digits: a time on a solved axis (s times a free duration) has no short round-trip form.
std::string timeText(double t) { return formatShort(t, 4); }

}  // namespace

std::string constraintRowText(const ConstraintRowInfo& row) {
  std::string text = row.component;
  if (row.spansInterval && row.times.size() == 2) {
    text += " on t = " + timeText(row.times[0]) + " to " + timeText(row.times[1]) + " s";
  } else if (!row.times.empty()) {
    std::string at;
    for (double t : row.times) at += (at.empty() ? "" : ", ") + timeText(t);
    text += " at t = " + at + " s";
  }
  if (!row.quantity.empty()) text += ": " + row.quantity;
  return text;
}

}  // namespace spacetime
