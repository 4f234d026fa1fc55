#include "Core/Verification/ExplainedDrift.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace spacetime {

ExplainedDrift::ExplainedDrift(const Model& model, const SolutionMotion& motion, double relativeTolerance,
                               double absoluteTolerance)
    : model_(model),
      motion_(motion),
      data_(model.createData()),
      relativeTolerance_(relativeTolerance),
      absoluteTolerance_(absoluteTolerance),
      time_(motion.initialTime) {
  restartAt(motion.initialTime);
}

void ExplainedDrift::restartAt(double t) {
  const int n = model_.numCoordinates();
  time_ = t;
  MotionSample s;
  motion_.evaluate(t, Side::After, s);
  windowPosition_ = s.q;
  windowSpeed_ = s.qd;
  for (Eigen::VectorXd* v : {&mismatchIntegral_, &fromForces_, &speedIntegral_, &accelerationIntegral_,
                             &positionDefect_, &speedDefectIntegral_, &fromIntegrator_})
    v->setZero(n);
  nextBreak_ = 0;
  endReusable_ = false;
  while (nextBreak_ < motion_.breakpoints.size() && motion_.breakpoints[nextBreak_] <= t) ++nextBreak_;
}

void ExplainedDrift::sampleAt(double t, Side side, MotionSample& sample, Eigen::VectorXd& mismatch) {
  motion_.evaluate(t, side, sample);
  const int n = model_.numCoordinates();
  tau_.resize(n);
  for (int i = 0; i < n; ++i) tau_[i] = model_.coordinates()[i].actuated ? sample.tau[i] : 0.0;
  model_.forwardDynamics(*data_, sample.q, sample.qd, tau_, sample.markerForces, qdd_);
  mismatch = (qdd_ - sample.qdd).cwiseAbs();
  // A NaN anywhere explains nothing, and must not hide behind a comparison.
  for (int i = 0; i < n; ++i)
    if (std::isnan(mismatch[i])) mismatch[i] = std::numeric_limits<double>::infinity();
}

void ExplainedDrift::integratePiece(double a, double b) {
  const double h = b - a;
  // The previous piece's end is this one's start unless a breakpoint (a jump) lies between them.
  if (endReusable_ && endTime_ == a) {
    std::swap(start_, end_);
    std::swap(startMismatch_, endMismatch_);
  } else {
    sampleAt(a, Side::After, start_, startMismatch_);
  }
  sampleAt(b, Side::Before, end_, endMismatch_);
  endTime_ = b;
  const Eigen::VectorXd speedDefectBefore = (start_.qd - windowSpeed_ - accelerationIntegral_).cwiseAbs();
  const Eigen::VectorXd mismatchBefore = mismatchIntegral_;
  mismatchIntegral_ += h / 2 * (startMismatch_ + endMismatch_);
  fromForces_ += h / 2 * (mismatchBefore + mismatchIntegral_);
  accelerationIntegral_ += h / 2 * (start_.qdd + end_.qdd);
  // The corrected trapezoidal rule: exact for a cubic q.
  speedIntegral_ += h / 2 * (start_.qd + end_.qd) + h * h / 12 * (start_.qdd - end_.qdd);
  const Eigen::VectorXd speedDefectAfter = (end_.qd - windowSpeed_ - accelerationIntegral_).cwiseAbs();
  speedDefectIntegral_ += h / 2 * (speedDefectBefore + speedDefectAfter);
  positionDefect_ = end_.q - windowPosition_ - speedIntegral_;
}

void ExplainedDrift::advanceTo(double t) {
  const std::vector<double>& breaks = motion_.breakpoints;
  if (!(time_ < t)) return;
  while (time_ < t) {
    while (nextBreak_ < breaks.size() && breaks[nextBreak_] <= time_) ++nextBreak_;
    const double end = nextBreak_ < breaks.size() ? std::min(t, breaks[nextBreak_]) : t;
    integratePiece(time_, end);
    endReusable_ = !(nextBreak_ < breaks.size() && end == breaks[nextBreak_]);
    time_ = end;
  }
  fromIntegrator_ += relativeTolerance_ * end_.q.cwiseAbs() + Eigen::VectorXd::Constant(end_.q.size(), absoluteTolerance_);
}

}  // namespace spacetime
