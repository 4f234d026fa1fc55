#include "Core/Verification/DeviationAccumulator.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "Core/Verification/PhysicalSoundness.h"

namespace spacetime {

void recordBackwardError(const Model& model, const Eigen::VectorXd& needed, const Eigen::VectorXd& tau, double t,
                         VerificationReport& report, Eigen::VectorXd& lacking) {
  const int n = model.numCoordinates();
  lacking.resize(n);
  for (int i = 0; i < n; ++i) {
    lacking[i] = std::abs(model.coordinates()[i].actuated ? needed[i] - tau[i] : needed[i]);
    const double r = lacking[i];
    if (r > report.maxBackwardError || (std::isnan(r) && report.backwardErrorCoordinate < 0)) {
      report.maxBackwardError = std::isnan(r) ? std::numeric_limits<double>::infinity() : r;
      report.timeOfMaxBackwardError = t;
      report.backwardErrorCoordinate = i;
    }
  }
}

DeviationAccumulator::DeviationAccumulator(const Model& model, double maxCoordinateError,
                                           const std::vector<double>& outputTimes, VerificationReport& report)
    : model_(model),
      tolerance_(maxCoordinateError),
      outputTimes_(outputTimes),
      report_(report) {
  const int n = model.numCoordinates();
  for (const auto& info : model.coordinates()) {
    CoordinateDeviation d;
    d.name = info.name;
    d.path = info.path;
    d.rotational = info.rotational;
    d.actuated = info.actuated;
    if (!info.actuated) {
      d.maxResidual = 0;
      d.rmsResidual = 0;
      anyUnactuated_ = true;
    }
    report.coordinates.push_back(d);
  }
  const int K = static_cast<int>(outputTimes.size());
  report.solutionQ.setZero(K, n);
  report.replayedQ.setZero(K, n);
  sumSquares_.assign(n, 0.0);
  residualSquares_.assign(n, 0.0);
  data_ = model.createData();
  segment_.start = outputTimes.front();
}

void DeviationAccumulator::record(int k, const double* y, const MotionSample& solution,
                                  const Eigen::VectorXd& explained, double amplification) {
  const double t = outputTimes_[k];
  const int n = model_.numCoordinates();
  for (int i = 0; i < n; ++i) {
    report_.solutionQ(k, i) = solution.q[i];
    report_.replayedQ(k, i) = y[i];
    const double e = std::abs(y[i] - solution.q[i]);
    CoordinateDeviation& d = report_.coordinates[i];
    sumSquares_[i] += e * e;
    if (e > d.maxError || std::isnan(e)) {
      d.maxError = std::isnan(e) ? std::numeric_limits<double>::infinity() : e;
      d.timeOfMax = t;
      d.explainedAtMax = explained[i];
    }
    d.maxExplained = std::max(d.maxExplained, explained[i]);
    segment_.maxError = std::max(segment_.maxError, std::isnan(e) ? std::numeric_limits<double>::infinity() : e);
    if (!(e <= tolerance_ + explained[i])) {
      segment_.passed = false;
      if (std::isnan(d.firstExceedance)) d.firstExceedance = t;
      if (report_.firstCoordinate < 0) {
        report_.firstCoordinate = i;
        report_.firstTime = t;
        report_.firstError = e;
        report_.firstExplained = explained[i];
      }
    }
  }
  segment_.amplification = std::max(segment_.amplification, amplification);
  report_.maxAmplification = std::max(report_.maxAmplification, amplification);
  model_.inverseDynamics(*data_, solution.q, solution.qd, solution.qdd, solution.markerForces, needed_);
  recordBackwardError(model_, needed_, solution.tau, t, report_, lacking_);
  report_.backwardErrorShare.push_back(lacking_.size() ? lacking_.maxCoeff() : 0.0);  // N, scaled in finish()
  for (int i = 0; i < n; ++i)
    if (model_.coordinates()[i].actuated && std::isfinite(solution.tau[i]))
      largestActuatedForce_ = std::max(largestActuatedForce_, std::abs(solution.tau[i]));
  for (int i = 0; i < n; ++i) {
    CoordinateDeviation& d = report_.coordinates[i];
    if (d.actuated) continue;
    const double r = lacking_[i];
    if (r > d.maxResidual || std::isnan(d.timeOfMaxResidual)) {
      d.maxResidual = r;
      d.timeOfMaxResidual = t;
    }
    residualSquares_[i] += r * r;
  }
  rows_ = k + 1;
}

void DeviationAccumulator::restartAt(int k) {
  segment_.end = outputTimes_[k];
  report_.segments.push_back(segment_);
  segment_ = VerificationSegment();
  segment_.start = outputTimes_[k];
}

void DeviationAccumulator::finish(bool integratorFailed) {
  const int n = model_.numCoordinates();
  segment_.end = outputTimes_[rows_ - 1];
  if (integratorFailed) segment_.passed = false;
  report_.segments.push_back(segment_);
  report_.times.assign(outputTimes_.begin(), outputTimes_.begin() + rows_);
  report_.backwardErrorShare.resize(rows_);
  // Without gravity the weight is no scale: the largest actuated force the motion uses is.
  const bool weighed = model_.gravity().norm() > 0;
  report_.backwardErrorScale = weighed ? residualScale(model_) : largestActuatedForce_ > 0 ? largestActuatedForce_ : 1.0;
  report_.backwardErrorScaleName = weighed ? "the weight M g" : largestActuatedForce_ > 0 ? "the largest actuated force" : "1 N";
  for (double& e : report_.backwardErrorShare) e /= report_.backwardErrorScale;
  report_.solutionQ.conservativeResize(rows_, n);
  report_.replayedQ.conservativeResize(rows_, n);
  for (int i = 0; i < n; ++i) {
    CoordinateDeviation& d = report_.coordinates[i];
    d.rmsError = std::sqrt(sumSquares_[i] / rows_);
    if (!d.actuated) d.rmsResidual = std::sqrt(residualSquares_[i] / rows_);
    report_.maxError = std::max(report_.maxError, d.maxError);
  }
}

}  // namespace spacetime
