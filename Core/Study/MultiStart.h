#pragma once
/// @file Several starts of one setup, to find more than one local optimum.
#include <string>

#include "Core/Component/Component.h"
#include "Core/Model/Model.h"
#include "Core/Trajectory/Trajectory.h"

namespace spacetime {

/// A multi-start: the setup solved from `starts` initial guesses, each made from the generated
/// guess by a seeded random change, so that the study reports which local optima a problem has
/// and how often each is reached (as in the MultiStart of MATLAB's Global Optimization Toolbox,
/// or Ugray et al. 2007, "Scatter search and local NLP solvers", INFORMS J. Computing 19(3)).
///
/// The guesses (guessForStart()):
/// - perturbed: each coordinate's generated motion plus a smooth change that is zero at the ends
///   (the first three sine modes of the time interval, random amplitudes falling as 1/k), of
///   size `perturbation` times the coordinate's range (1 rad or 1 m when it has no finite range);
/// - random: each coordinate at five equally spaced inner times drawn uniformly within its range
///   (the generated guess plus or minus 1 rad or 1 m without one), joined linearly to the
///   generated guess's values at the ends.
/// A clamped coordinate stays within its range. The same seed and start give the same guess on
/// any machine (std::mt19937_64, whose sequence the standard fixes).
class MultiStart : public ComponentOfKind<MultiStart> {
 public:
  static constexpr const char* kKind = "MultiStart";
  std::string typeName() const override { return "MultiStart"; }

  Property<int> starts{this, "starts", 0, "How many starts (at least 1).", Required::Yes};
  Property<int> seed{this, "seed", 1, "Seeds the random guesses; start i of seed s is the same guess everywhere."};
  Property<std::string> guess{this, "guess", "perturbed",
                              "perturbed: the generated guess changed smoothly; random: random within the ranges."};
  Property<double> perturbation{this, "perturbation", 0.25,
                                "perturbed: the change's size, a share of each coordinate's range."};

  /// Throws InputError for starts < 1, an unknown `guess` or a perturbation that is not positive.
  void validate() const override;

  /// The guess of start `start` (0-based): `generated` (a motion with `<coordinate path>/value`
  /// columns) with each coordinate's values replaced as described above; other columns as they are.
  Trajectory guessForStart(const Trajectory& generated, const Model& model, int start) const;
};

}  // namespace spacetime
