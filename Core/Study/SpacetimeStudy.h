#pragma once
/// @file A study: many solves of one setup, its properties varied, and the variants it makes.
#include <memory>
#include <string>
#include <vector>

#include "Core/Component/Component.h"
#include "Core/Study/MultiStart.h"
#include "Core/Study/Sweep.h"

namespace spacetime {

class Registry;

/// One variant's value of one sweep.
struct StudyAssignment {
  const Sweep* sweep = nullptr;
  std::string text;  ///< the property's new XML text
};

/// One solve of a study: its base setup with `assignments` applied, from start `start` of the
/// multi-start (-1: the setup's own guess), or from the solution of variant `previous`
/// (continuation; -1: none).
struct StudyVariant {
  int index = 0;
  std::string name;  ///< its results folder below the study's: variant_000, variant_001, ...
  std::vector<StudyAssignment> assignments;
  int start = -1;
  int previous = -1;
};

/// A study of a setup (a parameter study in Dakota's sense; Adams et al., "Dakota User's
/// Manual", Sandia): its sweeps, combined as a grid (every combination, the last sweep varying
/// fastest) or zipped (the i-th values together), times the starts of a multi-start. Each variant
/// is one ordinary run of the setup, into its own folder; `spacetime-tool study` runs them as
/// tasks on Dask (Bindings/python/spacetime/study.py) and gathers study.csv and study.html.
/// With `continuation`, each variant of the last sweep starts from the solution of the one
/// before it along that sweep (a natural-parameter continuation), so those run in order.
class SpacetimeStudy : public ComponentOfKind<SpacetimeStudy> {
 public:
  static constexpr const char* kKind = "Study";
  std::string typeName() const override { return "SpacetimeStudy"; }

  PathProperty setup_file{this, "setup_file", "", "The setup every variant starts from, relative to this file.",
                          Required::Yes};
  PathProperty results_directory{
      this, "results_directory", "",
      "Folder of study.csv, study.html and one folder per variant, relative to this file (default results/<name>)."};
  ComponentListProperty<Sweep> sweeps{this, "sweeps", "The properties that vary (each a <Sweep>)."};
  Property<std::string> combination{this, "combination", "grid",
                                    "grid: every combination of the sweeps' values; zip: their i-th values together "
                                    "(equal counts)."};
  ComponentProperty<MultiStart> multi_start{this, "multi_start",
                                            "Each variant solved from several guesses (absent: the setup's own).",
                                            Required::No};
  Property<int> threads_per_variant{this, "threads_per_variant", 1,
                                    "Threads each variant's solve uses (its setup's num_threads is replaced; results do "
                                    "not depend on it): the workers run variants side by side, one per core."};
  Property<bool> continuation{this, "continuation", false,
                              "Each variant starts from the solution of the one before it along the last sweep "
                              "(instead of the setup's guess); those then run one after another."};

  /// Throws InputError: threads_per_variant below 1, no sweep and no multi_start, an unknown combination, zipped sweeps of
  /// unequal counts, two sweeps of one path, continuation without a sweep or with a multi-start.
  void validate() const override;

  /// Every variant, in order (grid: the last sweep fastest, then the starts).
  std::vector<StudyVariant> variants() const;
  /// The folder of the study file (the working directory for a study not read from a file):
  /// what its relative paths and sweep values that are paths resolve against.
  std::string folder() const;
  /// The study's results folder: results_directory, or results/<name> in folder().
  std::string resolvedResultsDirectory() const;
};

/// Reads a study file strictly, then checks every sweep's path and values against its setup
/// (studyAssignmentsHold()), so that a bad study fails here, at its file and line, before any
/// variant runs. Throws Error (a file that cannot be read) and InputError.
std::unique_ptr<SpacetimeStudy> readStudy(const std::string& path, Registry& registry);

}  // namespace spacetime
