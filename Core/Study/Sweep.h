#pragma once
/// @file One varied property of a study.
#include <string>
#include <vector>

#include "Core/Component/Component.h"

namespace spacetime {

/// One property of a study's base setup, or of its model, varied over a list of values (as in
/// Dakota's list and grid parameter studies). Each value is the property's own XML text, so a
/// list-valued property (a ContactPhase's ground_points) is swept as whole lists.
///
///     <Sweep name="distance">
///         <path>constraints/landing/ground_points</path>
///         <from>0.1 0 0.3 0</from> <to>0.5 0 0.7 0</to> <count>9</count>
///     </Sweep>
class Sweep : public ComponentOfKind<Sweep> {
 public:
  static constexpr const char* kKind = "Sweep";
  std::string typeName() const override { return "Sweep"; }

  Property<std::string> path{
      this, "path", "",
      "What varies: a setup property by the path of its component and its name (constraints/landing/ground_points, "
      "solver/max_iterations, time_range), or a property of the model file after 'model:', by the names of the "
      "OpenSim components down to it and the property's element (model:bodyset/head/mass).",
      Required::Yes};
  Property<std::string> values{
      this, "values", "",
      "The values, separated by ';', each written as the property's XML text (0.3 0 0.5 0 for a list of four)."};
  Property<std::vector<double>> from{
      this, "from", {}, "Instead of values: the first of `count` values spaced evenly up to `to` (a number or a list)."};
  Property<std::vector<double>> to{this, "to", {}, "The last value of from/to/count (as many numbers as `from`)."};
  Property<int> count{this, "count", 0, "How many values from/to/count gives (at least 2)."};

  /// Throws InputError unless exactly one of `values` and from/to/count is given, consistently.
  void validate() const override;

  /// The values as XML texts, in order.
  std::vector<std::string> valueTexts() const;
  /// Where to locate an error about one value: `values` or `from`.
  const PropertyBase& valuesProperty() const;
};

}  // namespace spacetime
