#include "Core/Study/Sweep.h"

#include "Core/Common/Text.h"

namespace spacetime {

void Sweep::validate() const {
  const bool listed = values.isSet();
  const bool ranged = from.isSet() || to.isSet() || count.isSet();
  if (listed == ranged)
    throw error(listed ? "give either <values> or <from>, <to> and <count>, not both"
                       : "needs <values> (separated by ';') or <from>, <to> and <count>");
  if (listed) {
    for (const std::string& value : valueTexts())
      if (value.empty()) throw values.error("an empty value (two ';' in a row, or one at an end)");
    return;
  }
  if (!from.isSet() || !to.isSet() || !count.isSet()) throw error("<from>, <to> and <count> go together");
  if (from.get().empty()) throw from.error("needs at least one number");
  if (to.get().size() != from.get().size())
    throw to.error(std::to_string(to.get().size()) + " numbers, but <from> has " + std::to_string(from.get().size()));
  if (count < 2) throw count.error("must be at least 2 (a single value is a <values>)");
}

std::vector<std::string> Sweep::valueTexts() const {
  std::vector<std::string> out;
  if (values.isSet()) {
    std::string rest = values.get();
    for (size_t semicolon; (semicolon = rest.find(';')) != std::string::npos; rest = rest.substr(semicolon + 1))
      out.push_back(trim(rest.substr(0, semicolon)));
    out.push_back(trim(rest));
    return out;
  }
  for (int i = 0; i < count; ++i) {
    const double share = static_cast<double>(i) / (count - 1);
    std::string text;
    for (size_t k = 0; k < from.get().size(); ++k) {
      // The last value is `to` exactly, not from + 1 * (to - from) rounded.
      const double value = i == count - 1 ? to.get()[k] : from.get()[k] + share * (to.get()[k] - from.get()[k]);
      // 15 digits: 0.15, not the 0.15000000000000002 that from + share * (to - from) rounds to.
      text += (k ? " " : "") + formatShort(value, 15);
    }
    out.push_back(text);
  }
  return out;
}

const PropertyBase& Sweep::valuesProperty() const { return values.isSet() ? static_cast<const PropertyBase&>(values) : from; }

}  // namespace spacetime
