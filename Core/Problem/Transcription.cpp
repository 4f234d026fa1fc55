#include "Core/Problem/Transcription.h"

#include <algorithm>

namespace spacetime {

namespace {

/// What the terms learn at initialize(): the model, the interval and the evaluation times.
ProblemInfo problemInfo(const Model& model, const TrajectoryParameterization& parameterization,
                        const TranscriptionTimes& times) {
  const ProblemTimeSettings& settings = times.settings();
  ProblemInfo info{model, settings.initialTime, settings.finalTime, settings.freeFinalTime};
  for (double s : parameterization.evaluationTimes())
    info.evaluationTimes.push_back(times.pointTime(s, times.fixedDuration()));
  std::sort(info.evaluationTimes.begin(), info.evaluationTimes.end());
  return info;
}

}  // namespace

Transcription::Transcription(const Model& model_, TrajectoryParameterization& parameterization_,
                             std::vector<Objective*> objectives_, std::vector<Constraint*> constraints_,
                             const ProblemTimeSettings& settings)
    : model(model_),
      parameterization(parameterization_),
      objectives(std::move(objectives_)),
      constraints(std::move(constraints_)),
      times(settings),
      n(model_.numCoordinates()) {
  parameterization.initialize(n);
  const ProblemInfo info = problemInfo(model, parameterization, times);
  for (Objective* o : objectives) o->initialize(info);
  for (Constraint* c : constraints) c->initialize(info);
  for (size_t ci = 0, given = constraints.size(); ci < given; ++ci)
    for (Constraint* companion : constraints[ci]->companions()) constraints.push_back(companion);
  layout = VariableLayout(parameterization.numVariables(), times.freeFinalTime(), constraints);
  points = buildPoints(n, parameterization, times, objectives, constraints, layout);
  bindings = ConstraintBindings(constraints, points, n, times.freeFinalTime());
  linear = LinearRows(parameterization, constraints, layout, bindings.numRows());
}

}  // namespace spacetime
