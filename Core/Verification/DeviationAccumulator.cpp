#include "Core/Verification/DeviationAccumulator.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "Core/Verification/PhysicalSoundness.h"

namespace spacetime {

BackwardErrorScales backwardErrorScales(const Model& model, const SolutionMotion& motion,
                                        const std::vector<double>& times) {
  const int n = model.numCoordinates();
  double largest = 0;
  MotionSample sample;
  for (double t : times) {
    motion.evaluate(t, Side::After, sample);
    for (int i = 0; i < n && i < sample.tau.size(); ++i)
      if (model.coordinates()[i].actuated && std::isfinite(sample.tau[i]))
        largest = std::max(largest, std::abs(sample.tau[i]));
  }
  const double actuated = largest > 0 ? largest : 1.0;
  const std::string actuatedName = largest > 0 ? "the largest actuated force" : "1 N";
  const bool weighed = model.gravity().norm() > 0;
  BackwardErrorScales scales;
  scales.perCoordinate.resize(n);
  for (int i = 0; i < n; ++i) {
    const bool byWeight = !model.coordinates()[i].actuated && weighed;
    scales.perCoordinate[i] = byWeight ? residualScale(model) : actuated;
    scales.names.push_back(byWeight ? "the weight M g" : actuatedName);
  }
  return scales;
}

void recordBackwardError(const Model& model, const Eigen::VectorXd& needed, const Eigen::VectorXd& tau, double t,
                         const BackwardErrorScales& scales, VerificationReport& report, Eigen::VectorXd& lacking) {
  const int n = model.numCoordinates();
  lacking.resize(n);
  for (int i = 0; i < n; ++i) {
    const double r = std::abs(model.coordinates()[i].actuated ? needed[i] - tau[i] : needed[i]);
    lacking[i] = r / scales.perCoordinate[i];
    const double share = lacking[i];
    const double largest = report.backwardErrorCoordinate < 0 ? 0 : report.maxBackwardError / report.backwardErrorScale;
    if (share > largest || (std::isnan(share) && report.backwardErrorCoordinate < 0)) {
      report.maxBackwardError = std::isnan(r) ? std::numeric_limits<double>::infinity() : r;
      report.timeOfMaxBackwardError = t;
      report.backwardErrorCoordinate = i;
      report.backwardErrorScale = scales.perCoordinate[i];
      report.backwardErrorScaleName = scales.names[i];
    }
  }
}

DeviationAccumulator::DeviationAccumulator(const Model& model, double maxCoordinateError,
                                           const std::vector<double>& outputTimes, const BackwardErrorScales& scales,
                                           VerificationReport& report)
    : model_(model),
      tolerance_(maxCoordinateError),
      outputTimes_(outputTimes),
      report_(report),
      scales_(scales) {
  report.backwardErrorScale = scales.perCoordinate.size() ? scales.perCoordinate.maxCoeff() : 1.0;
  report.backwardErrorScaleName = scales.names.empty() ? "1 N" : scales.names.front();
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
  recordBackwardError(model_, needed_, solution.tau, t, scales_, report_, lacking_);
  report_.backwardErrorShare.push_back(lacking_.size() ? lacking_.maxCoeff() : 0.0);
  for (int i = 0; i < n; ++i) {
    CoordinateDeviation& d = report_.coordinates[i];
    if (d.actuated) continue;
    const double r = lacking_[i] * scales_.perCoordinate[i];  // N or N m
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
