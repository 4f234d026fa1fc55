#include "Core/Study/SpacetimeStudy.h"

#include <filesystem>
#include <set>

#include "Core/Common/Text.h"
#include "Core/Component/Registry.h"
#include "Core/Component/XmlIO.h"
#include "Core/Study/StudyVariantSetup.h"

namespace spacetime {

namespace {

/// "variant_007": as many digits as the largest index needs, at least three.
std::string variantName(int index, int count) {
  std::string digits = std::to_string(index);
  const size_t width = std::max<size_t>(3, std::to_string(std::max(count - 1, 0)).size());
  return "variant_" + std::string(width > digits.size() ? width - digits.size() : 0, '0') + digits;
}

}  // namespace

void SpacetimeStudy::validate() const {
  if (threads_per_variant < 1) throw threads_per_variant.error("must be at least 1");
  if (sweeps.size() == 0 && !multi_start.has())
    throw error("a study needs at least one <Sweep> in <sweeps> or a <multi_start>");
  if (combination.get() != "grid" && combination.get() != "zip")
    throw combination.error("expected grid or zip, got '" + combination.get() + "'" +
                            didYouMean(combination.get(), {"grid", "zip"}));
  std::set<std::string> paths;
  for (const auto& sweep : sweeps.items()) {
    if (!paths.insert(sweep->path.get()).second) throw sweep->path.error("a second sweep of '" + sweep->path.get() + "'");
    if (combination.get() == "zip" && sweep->valueTexts().size() != sweeps[0].valueTexts().size())
      throw sweep->valuesProperty().error(std::to_string(sweep->valueTexts().size()) + " values, but the first sweep has " +
                                          std::to_string(sweeps[0].valueTexts().size()) +
                                          " (zipped sweeps pair their values one to one)");
  }
  if (continuation && sweeps.size() == 0) throw continuation.error("true, but there is no sweep to continue along");
  if (continuation && multi_start.has())
    throw continuation.error("true together with a <multi_start>: a start's guess and the previous solution exclude each other");
}

std::vector<StudyVariant> SpacetimeStudy::variants() const {
  // The sweep values of each variant: a grid's mixed-radix digits (the last sweep fastest) or
  // the zipped i-th values.
  std::vector<std::vector<std::string>> values;
  for (const auto& sweep : sweeps.items()) values.push_back(sweep->valueTexts());
  std::vector<std::vector<int>> picks;
  if (values.empty()) {
    picks.emplace_back();
  } else if (combination.get() == "zip") {
    for (size_t i = 0; i < values[0].size(); ++i) picks.emplace_back(values.size(), static_cast<int>(i));
  } else {
    size_t total = 1;
    for (const auto& v : values) total *= v.size();
    for (size_t n = 0; n < total; ++n) {
      std::vector<int> digits(values.size());
      size_t rest = n;
      for (size_t s = values.size(); s-- > 0;) {
        digits[s] = static_cast<int>(rest % values[s].size());
        rest /= values[s].size();
      }
      picks.push_back(digits);
    }
  }
  const int starts = multi_start.has() ? multi_start->starts.get() : 1;
  const int count = static_cast<int>(picks.size()) * starts;
  std::vector<StudyVariant> out;
  for (const std::vector<int>& pick : picks)
    for (int start = 0; start < starts; ++start) {
      StudyVariant v;
      v.index = static_cast<int>(out.size());
      v.name = variantName(v.index, count);
      for (size_t s = 0; s < pick.size(); ++s) v.assignments.push_back({&sweeps[static_cast<int>(s)], values[s][pick[s]]});
      v.start = multi_start.has() ? start : -1;
      // Along the last sweep the previous value is the previous variant (no starts with continuation).
      if (continuation && !pick.empty() && (combination.get() == "zip" ? v.index > 0 : pick.back() > 0))
        v.previous = v.index - 1;
      out.push_back(std::move(v));
    }
  return out;
}

std::string SpacetimeStudy::folder() const {
  return (source().file.empty() ? std::filesystem::current_path() : std::filesystem::absolute(source().file).parent_path())
      .string();
}

std::string SpacetimeStudy::resolvedResultsDirectory() const {
  if (!results_directory.text().empty()) return results_directory.resolved();
  return (std::filesystem::path(folder()) / "results" / name()).lexically_normal().string();
}

std::unique_ptr<SpacetimeStudy> readStudy(const std::string& path, Registry& registry) {
  std::unique_ptr<Component> read = readComponentFile(path, SpacetimeStudy::kKind, registry);
  std::unique_ptr<SpacetimeStudy> study(static_cast<SpacetimeStudy*>(read.release()));
  checkStudyAssignments(*study, registry);
  return study;
}

}  // namespace spacetime
