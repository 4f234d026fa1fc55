#include "Core/Problem/Transcription.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include <spdlog/spdlog.h>

#include "Core/Common/Text.h"
#include "Core/Constraints/ActuatorForceDefinition.h"

namespace spacetime {

namespace {

/// What the terms learn at initialize(): the model, the interval and the evaluation times.
ProblemInfo problemInfo(const Model& model, const TrajectoryParameterization& parameterization,
                        const TranscriptionTimes& times) {
  const ProblemTimeSettings& settings = times.settings();
  ProblemInfo info{model, settings.initialTime, settings.finalTime, settings.freeFinalTime};
  for (double s : parameterization.evaluationTimes())
    info.evaluationTimes.push_back(times.pointTime(s, times.fixedDuration()));
  info.evaluationSides = parameterization.evaluationSides();
  info.interpolationControlPoints = parameterization.interpolationControlPoints();
  info.pointInterpolation = [&parameterization, times](double time, Side side) {
    return parameterization.pointInterpolation(times.normalized(time), side);
  };
  return info;
}

/// The normalized times at which the constraints' accelerations or forces may jump (their
/// discontinuityTimes()): the phase boundaries of the mesh. None with a free final time, whose
/// phases in seconds have no fixed place in normalized time.
std::vector<double> phaseBoundaries(const TranscriptionTimes& times, const std::vector<Constraint*>& constraints) {
  std::vector<double> out;
  if (times.freeFinalTime()) return out;
  auto add = [&](const Constraint& c) {
    for (double t : c.discontinuityTimes()) out.push_back(times.normalized(t));
  };
  for (const Constraint* c : constraints) {
    add(*c);
    for (const Constraint* companion : c->companions()) add(*companion);
  }
  return out;
}

/// A sentence for every time a constraint says its forces or accelerations may jump at that falls
/// strictly inside a mesh interval: there the motion is one polynomial, which smears the jump over
/// the interval (a contact then breaks between the points). Only with a fixed final time, where
/// the knots' times are known before solving.
std::vector<std::string> discontinuitiesInsideIntervals(const TrajectoryParameterization& parameterization,
                                                        const TranscriptionTimes& times,
                                                        const std::vector<Constraint*>& constraints) {
  std::vector<std::string> out;
  if (times.freeFinalTime()) return out;
  const std::vector<double> knots = parameterization.meshKnots();
  const double D = times.fixedDuration();
  for (const Constraint* c : constraints)
    for (double t : c->discontinuityTimes()) {
      const double s = times.normalized(t);
      const auto above = std::lower_bound(knots.begin(), knots.end(), s);
      if (above == knots.begin() || above == knots.end()) continue;  // at or outside the ends
      const double before = *(above - 1), after = *above;
      const double tolerance = 1e-9 * (after - before);
      if (s - before <= tolerance || after - s <= tolerance) continue;
      out.push_back("constraint '" + c->name() + "' lets forces or accelerations jump at " + formatDouble(t) +
                    " s, inside the mesh interval [" + formatDouble(times.pointTime(before, D)) + ", " +
                    formatDouble(times.pointTime(after, D)) + "] s, where the motion is one polynomial: choose a mesh size "
                    "whose knots include " + formatDouble(t) + " s");
    }
  return out;
}

/// The actuated coordinates, when the options make their forces variables and the evaluation
/// points need tau; else none.
ForceVariableCoordinates forceVariableCoordinates(const Model& model, const TranscriptionOptions& options,
                                                  bool evaluationPointsNeedTau, int numEvaluationPoints) {
  ForceVariableCoordinates out;
  if (!options.actuatorForceVariables || !evaluationPointsNeedTau) return out;
  for (int i = 0; i < model.numCoordinates(); ++i)
    if (model.coordinates()[i].actuated) {
      out.coordinates.push_back(i);
      out.names.push_back(model.coordinates()[i].name);
    }
  out.numPoints = out.coordinates.empty() ? 0 : numEvaluationPoints;
  return out;
}

}  // namespace

Transcription::~Transcription() = default;

Transcription::Transcription(const Model& model_, TrajectoryParameterization& parameterization_,
                             std::vector<Objective*> objectives_, std::vector<Constraint*> constraints_,
                             const ProblemTimeSettings& settings, const TranscriptionOptions& options)
    : model(model_),
      parameterization(parameterization_),
      objectives(std::move(objectives_)),
      constraints(std::move(constraints_)),
      times(settings),
      n(model_.numCoordinates()) {
  // Twice when there are phases: the constraints say where their forces jump and which markers
  // they hold on the ground only once initialized, and then the mesh that makes those times knots
  // changes their evaluation times.
  parameterization.setPhaseBoundaries({});
  parameterization.initialize(n);
  std::optional<ProblemInfo> info(problemInfo(model, parameterization, times));
  for (Constraint* c : constraints) c->initialize(*info);
  const std::vector<double> boundaries = phaseBoundaries(times, constraints);
  std::vector<GroundContact> contacts;
  for (const Constraint* c : constraints)
    for (const GroundContact& g : c->groundContacts()) contacts.push_back(g);
  if (!boundaries.empty() || !contacts.empty()) {
    if (!boundaries.empty()) {
      parameterization.setPhaseBoundaries(boundaries);
      parameterization.initialize(n);
    }
    info.emplace(problemInfo(model, parameterization, times));
    info->groundContacts = std::move(contacts);
    for (Constraint* c : constraints) c->initialize(*info);
  }
  for (Objective* o : objectives) o->initialize(*info);
  for (size_t ci = 0, given = constraints.size(); ci < given; ++ci)
    for (Constraint* companion : constraints[ci]->companions()) constraints.push_back(companion);
  ForceVariableCoordinates forces =
      forceVariableCoordinates(model, options, evaluationPointsNeedTau(n, objectives, constraints),
                               static_cast<int>(parameterization.evaluationTimes().size()));
  if (!forces.coordinates.empty()) {
    forceDefinition = std::make_unique<ActuatorForceDefinition>(forces.coordinates);
    forceDefinition->initialize(*info);
    constraints.push_back(forceDefinition.get());
  }
  layout = VariableLayout(parameterization.numVariables(), times.freeFinalTime(), constraints, std::move(forces));
  points = buildPoints(n, parameterization, times, objectives, constraints, layout);
  bindings = ConstraintBindings(constraints, points, n, times.freeFinalTime());
  linear = LinearRows(parameterization, constraints, layout, bindings.numRows());
  warnings = discontinuitiesInsideIntervals(parameterization, times, constraints);
  for (const std::string& w : warnings) spdlog::warn("{}", w);
}

}  // namespace spacetime
