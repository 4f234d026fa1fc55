#include "Core/Verification/SolutionMotion.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>

#include "Core/Common/Error.h"
#include "Core/Common/Text.h"
#include "Core/Trajectory/SolutionColumns.h"

namespace spacetime {

namespace interpolation {

namespace {

/// The interval [x_i, x_{i+1}] holding t (t inside [x_0, x_n]).
int intervalOf(const std::vector<double>& x, double t) {
  const auto it = std::upper_bound(x.begin(), x.end(), t);
  const int i = static_cast<int>(it - x.begin()) - 1;
  return std::clamp(i, 0, static_cast<int>(x.size()) - 2);
}

void checkKnots(const std::vector<double>& x, size_t ySize, const char* what) {
  if (x.empty() || x.size() != ySize) throw Error(std::string(what) + ": expected as many values as knots, at least one");
  for (size_t i = 1; i < x.size(); ++i)
    if (!(x[i] > x[i - 1])) throw Error(std::string(what) + ": knots must be strictly increasing");
}

}  // namespace

NaturalCubicSpline::NaturalCubicSpline(std::vector<double> x, std::vector<double> y)
    : x_(std::move(x)), y_(std::move(y)) {
  checkKnots(x_, y_.size(), "NaturalCubicSpline");
  const int n = static_cast<int>(x_.size());
  m_.assign(n, 0.0);
  if (n < 3) return;
  // Tridiagonal system for the interior second derivatives (Thomas algorithm).
  std::vector<double> diag(n, 0.0), upper(n, 0.0), rhs(n, 0.0);
  for (int i = 1; i < n - 1; ++i) {
    const double h0 = x_[i] - x_[i - 1], h1 = x_[i + 1] - x_[i];
    diag[i] = 2 * (h0 + h1);
    upper[i] = h1;
    rhs[i] = 6 * ((y_[i + 1] - y_[i]) / h1 - (y_[i] - y_[i - 1]) / h0);
    if (i > 1) {
      const double lower = h0, factor = lower / diag[i - 1];
      diag[i] -= factor * upper[i - 1];
      rhs[i] -= factor * rhs[i - 1];
    }
  }
  for (int i = n - 2; i >= 1; --i) m_[i] = (rhs[i] - (i < n - 2 ? upper[i] * m_[i + 1] : 0.0)) / diag[i];
}

double NaturalCubicSpline::value(double t) const {
  if (x_.size() == 1 || t <= x_.front()) return y_.front();
  if (t >= x_.back()) return y_.back();
  const int i = intervalOf(x_, t);
  const double h = x_[i + 1] - x_[i], a = (x_[i + 1] - t) / h, b = (t - x_[i]) / h;
  return a * y_[i] + b * y_[i + 1] + ((a * a * a - a) * m_[i] + (b * b * b - b) * m_[i + 1]) * h * h / 6;
}

double NaturalCubicSpline::derivative(double t) const {
  if (x_.size() == 1 || t < x_.front() || t > x_.back()) return 0;
  const int i = intervalOf(x_, t);
  const double h = x_[i + 1] - x_[i], a = (x_[i + 1] - t) / h, b = (t - x_[i]) / h;
  return (y_[i + 1] - y_[i]) / h - (3 * a * a - 1) * h * m_[i] / 6 + (3 * b * b - 1) * h * m_[i + 1] / 6;
}

double NaturalCubicSpline::secondDerivative(double t) const {
  if (x_.size() == 1 || t < x_.front() || t > x_.back()) return 0;
  const int i = intervalOf(x_, t);
  const double h = x_[i + 1] - x_[i], a = (x_[i + 1] - t) / h, b = (t - x_[i]) / h;
  return a * m_[i] + b * m_[i + 1];
}

CubicHermite::CubicHermite(std::vector<double> x, std::vector<double> y, std::vector<double> slopes)
    : x_(std::move(x)), y_(std::move(y)), d_(std::move(slopes)) {
  checkKnots(x_, y_.size(), "CubicHermite");
  if (d_.size() != x_.size()) throw Error("CubicHermite: expected as many slopes as knots");
}

double CubicHermite::value(double t) const {
  if (x_.size() == 1 || t <= x_.front()) return y_.front();
  if (t >= x_.back()) return y_.back();
  const int i = intervalOf(x_, t);
  const double h = x_[i + 1] - x_[i], s = (t - x_[i]) / h, s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * y_[i] + (s3 - 2 * s2 + s) * h * d_[i] + (-2 * s3 + 3 * s2) * y_[i + 1] +
         (s3 - s2) * h * d_[i + 1];
}

double CubicHermite::derivative(double t) const {
  if (x_.size() == 1 || t < x_.front() || t > x_.back()) return 0;
  const int i = intervalOf(x_, t);
  const double h = x_[i + 1] - x_[i], s = (t - x_[i]) / h, s2 = s * s;
  return (6 * s2 - 6 * s) * (y_[i] - y_[i + 1]) / h + (3 * s2 - 4 * s + 1) * d_[i] + (3 * s2 - 2 * s) * d_[i + 1];
}

double CubicHermite::secondDerivative(double t) const {
  if (x_.size() == 1 || t < x_.front() || t > x_.back()) return 0;
  const int i = intervalOf(x_, t);
  const double h = x_[i + 1] - x_[i], s = (t - x_[i]) / h;
  return ((12 * s - 6) * (y_[i] - y_[i + 1]) / h + (6 * s - 4) * d_[i] + (6 * s - 2) * d_[i + 1]) / h;
}

PiecewiseLinear::PiecewiseLinear(std::vector<double> x, std::vector<double> y) : x_(std::move(x)), y_(std::move(y)) {
  checkKnots(x_, y_.size(), "PiecewiseLinear");
}

double PiecewiseLinear::value(double t) const {
  if (x_.size() == 1 || t <= x_.front()) return y_.front();
  if (t >= x_.back()) return y_.back();
  const int i = intervalOf(x_, t);
  const double w = (t - x_[i]) / (x_[i + 1] - x_[i]);
  return (1 - w) * y_[i] + w * y_[i + 1];
}

AccelerationInterpolant::AccelerationInterpolant(std::vector<double> x, std::vector<double> accelerations,
                                                 const std::vector<double>& speeds)
    : x_(std::move(x)), a_(std::move(accelerations)) {
  checkKnots(x_, a_.size(), "AccelerationInterpolant");
  if (speeds.size() != x_.size()) throw Error("AccelerationInterpolant: expected as many speeds as knots");
  c_.assign(x_.size(), 0.0);
  for (size_t k = 0; k + 1 < x_.size(); ++k) {
    const double h = x_[k + 1] - x_[k];
    c_[k] = 6 * ((speeds[k + 1] - speeds[k]) / h - (a_[k] + a_[k + 1]) / 2);
  }
}

double AccelerationInterpolant::value(double t) const {
  if (x_.size() == 1 || t <= x_.front()) return a_.front();
  if (t >= x_.back()) return a_.back();
  const int i = intervalOf(x_, t);
  const double s = (t - x_[i]) / (x_[i + 1] - x_[i]);
  return (1 - s) * a_[i] + s * a_[i + 1] + c_[i] * s * (1 - s);
}

CubicHermite monotoneCubic(const std::vector<double>& x, const std::vector<double>& y) {
  checkKnots(x, y.size(), "monotoneCubic");
  const int n = static_cast<int>(x.size());
  std::vector<double> d(n, 0.0);
  if (n == 2) d[0] = d[1] = (y[1] - y[0]) / (x[1] - x[0]);
  if (n > 2) {
    std::vector<double> h(n - 1), delta(n - 1);
    for (int k = 0; k < n - 1; ++k) {
      h[k] = x[k + 1] - x[k];
      delta[k] = (y[k + 1] - y[k]) / h[k];
    }
    for (int k = 1; k < n - 1; ++k) {
      if (delta[k - 1] * delta[k] <= 0) continue;  // an extremum or a flat piece: slope 0
      const double w1 = 2 * h[k] + h[k - 1], w2 = h[k] + 2 * h[k - 1];
      d[k] = (w1 + w2) / (w1 / delta[k - 1] + w2 / delta[k]);
    }
    // One-sided three-point ends, kept shape-preserving.
    auto end = [](double h0, double h1, double m0, double m1) {
      double s = ((2 * h0 + h1) * m0 - h0 * m1) / (h0 + h1);
      if (s * m0 <= 0) return 0.0;
      if (m0 * m1 <= 0 && std::abs(s) > 3 * std::abs(m0)) s = 3 * m0;
      return s;
    };
    d[0] = end(h[0], h[1], delta[0], delta[1]);
    d[n - 1] = end(h[n - 2], h[n - 3], delta[n - 2], delta[n - 3]);
  }
  return CubicHermite(x, y, d);
}

}  // namespace interpolation

std::vector<ContactForceColumns> findContactForceColumns(const Trajectory& trajectory, const Model& model) {
  std::vector<ContactForceColumns> out;
  std::map<std::pair<std::string, std::string>, int> index;  // (group, marker) -> entry
  const auto& labels = trajectory.labels();
  for (int j = 0; j < static_cast<int>(labels.size()); ++j) {
    MarkerForceColumn column;
    if (!parseMarkerForceColumn(labels[j], column)) continue;
    auto found = index.find({column.group, column.marker});
    if (found == index.end()) {
      ContactForceColumns c;
      c.group = column.group;
      c.marker = column.marker;
      try {
        c.markerIndex = model.markerIndex(column.marker);
      } catch (const Error& e) {
        throw Error("column '" + labels[j] + "': " + e.what());
      }
      found = index.emplace(std::make_pair(column.group, column.marker), static_cast<int>(out.size())).first;
      out.push_back(c);
    }
    out[found->second].columns[column.axis] = j;
  }
  for (const auto& c : out)
    for (int k = 0; k < 3; ++k)
      if (c.columns[k] < 0)
        throw Error("the force at marker '" + c.marker + "' of " + c.group + " has no column '" +
                    markerForceColumn(c.group, c.marker, k) + "'");
  return out;
}

std::function<void(double, std::vector<MarkerForce>&)> interpolateContactForces(const Trajectory& trajectory,
                                                                                const Model& model) {
  struct Force {
    int marker;
    interpolation::CubicHermite component[3];
  };
  auto forces = std::make_shared<std::vector<Force>>();
  for (const auto& c : findContactForceColumns(trajectory, model)) {
    Force f;
    f.marker = c.markerIndex;
    for (int k = 0; k < 3; ++k) {
      const Eigen::VectorXd column = trajectory.column(c.columns[k]);
      f.component[k] = interpolation::monotoneCubic(trajectory.times(),
                                                    std::vector<double>(column.data(), column.data() + column.size()));
    }
    forces->push_back(std::move(f));
  }
  return [forces](double t, std::vector<MarkerForce>& out) {
    out.resize(forces->size());
    for (size_t i = 0; i < forces->size(); ++i) {
      out[i].marker = (*forces)[i].marker;
      for (int k = 0; k < 3; ++k) out[i].force[k] = (*forces)[i].component[k].value(t);
    }
  };
}

namespace {

using ContactForcesOfTime = std::function<void(double, std::vector<MarkerForce>&)>;

/// One coordinate's interpolants, as far as the file's columns allow them.
struct InterpolatedCoordinate {
  interpolation::CubicHermite hermite;       // q, q' from value and speed
  interpolation::NaturalCubicSpline spline;  // q, q' from the values alone
  bool hasSpeed = false;
  interpolation::AccelerationInterpolant accel;   // from accel and speed
  interpolation::NaturalCubicSpline accelSpline;  // from accel alone
  bool hasAccel = false;
  interpolation::NaturalCubicSpline tau;    // the samples' generalized forces (without accel/speed)
  interpolation::PiecewiseLinear residual;  // tau_k - inverse dynamics at sample k
  bool hasTau = false;
};

/// The interpolants of coordinate `info` from its columns. Throws Error if its `/value` column is
/// missing, or the `/generalized_force` column of an actuated coordinate.
InterpolatedCoordinate interpolateCoordinate(const Trajectory& trajectory, const CoordinateInfo& info) {
  const auto& times = trajectory.times();
  auto columnOf = [&](const std::string& label) {
    const Eigen::VectorXd c = trajectory.column(label);
    return std::vector<double>(c.data(), c.data() + c.size());
  };
  InterpolatedCoordinate c;
  const std::string value = info.path + "/value", speed = info.path + "/speed", accel = info.path + "/accel",
                    force = info.path + "/generalized_force";
  if (!trajectory.hasColumn(value)) throw Error("the solution has no column '" + value + "'");
  c.hasSpeed = trajectory.hasColumn(speed);
  c.hasAccel = trajectory.hasColumn(accel);
  if (c.hasSpeed)
    c.hermite = interpolation::CubicHermite(times, columnOf(value), columnOf(speed));
  else
    c.spline = interpolation::NaturalCubicSpline(times, columnOf(value));
  if (c.hasAccel && c.hasSpeed)
    c.accel = interpolation::AccelerationInterpolant(times, columnOf(accel), columnOf(speed));
  else if (c.hasAccel)
    c.accelSpline = interpolation::NaturalCubicSpline(times, columnOf(accel));
  c.hasTau = trajectory.hasColumn(force);
  if (!c.hasTau && info.actuated)
    throw Error("the solution has no column '" + force + "' (coordinate " + info.name +
                " is actuated; the verifier applies its generalized force)");
  if (c.hasTau) c.tau = interpolation::NaturalCubicSpline(times, columnOf(force));
  return c;
}

/// Sets each coordinate's residual: the file's generalized force (0 without the column) minus
/// inverse dynamics of the file's q, q', q'' and contact forces at each sample, so that the
/// interpolated motion's inverse dynamics plus it meets the file's tau at the samples. Needs
/// value, speed and accel of every coordinate.
void fitGeneralizedForceResiduals(const Trajectory& trajectory, const Model& model, ModelData& data,
                                  const ContactForcesOfTime& contact, std::vector<InterpolatedCoordinate>& coordinates) {
  const int n = model.numCoordinates();
  const auto& times = trajectory.times();
  std::vector<std::vector<double>> residual(n);
  std::vector<MarkerForce> forces;
  Eigen::VectorXd q(n), qd(n), qdd(n), id;
  std::vector<int> value(n), speed(n), accel(n), force(n, -1);
  for (int i = 0; i < n; ++i) {
    const std::string& path = model.coordinates()[i].path;
    value[i] = trajectory.columnIndex(path + "/value");
    speed[i] = trajectory.columnIndex(path + "/speed");
    accel[i] = trajectory.columnIndex(path + "/accel");
    if (coordinates[i].hasTau) force[i] = trajectory.columnIndex(path + "/generalized_force");
  }
  for (int k = 0; k < trajectory.numRows(); ++k) {
    for (int i = 0; i < n; ++i) {
      q[i] = trajectory.value(k, value[i]);
      qd[i] = trajectory.value(k, speed[i]);
      qdd[i] = trajectory.value(k, accel[i]);
    }
    contact(times[k], forces);
    model.inverseDynamics(data, q, qd, qdd, forces, id);
    for (int i = 0; i < n; ++i) residual[i].push_back((force[i] >= 0 ? trajectory.value(k, force[i]) : 0.0) - id[i]);
  }
  for (int i = 0; i < n; ++i) coordinates[i].residual = interpolation::PiecewiseLinear(times, residual[i]);
}

/// The interpolated motion at t (inside the samples' range): q, q', q'' of each coordinate, the
/// contact forces, and tau (inverse dynamics plus the residuals when `data`, else the splines of
/// the file's generalized forces).
void evaluateInterpolated(const std::vector<InterpolatedCoordinate>& coordinates, const ContactForcesOfTime& contact,
                          const Model& model, ModelData* data, double t, MotionSample& out) {
  const int n = static_cast<int>(coordinates.size());
  out.q.resize(n);
  out.qd.resize(n);
  out.qdd.resize(n);
  for (int i = 0; i < n; ++i) {
    const InterpolatedCoordinate& c = coordinates[i];
    out.q[i] = c.hasSpeed ? c.hermite.value(t) : c.spline.value(t);
    out.qd[i] = c.hasSpeed ? c.hermite.derivative(t) : c.spline.derivative(t);
    if (c.hasAccel)
      out.qdd[i] = c.hasSpeed ? c.accel.value(t) : c.accelSpline.value(t);
    else
      out.qdd[i] = c.hasSpeed ? c.hermite.secondDerivative(t) : c.spline.secondDerivative(t);
  }
  contact(t, out.markerForces);
  if (data) {
    model.inverseDynamics(*data, out.q, out.qd, out.qdd, out.markerForces, out.tau);
    for (int i = 0; i < n; ++i) out.tau[i] += coordinates[i].residual.value(t);
  } else {
    out.tau.resize(n);
    for (int i = 0; i < n; ++i) out.tau[i] = coordinates[i].hasTau ? coordinates[i].tau.value(t) : 0.0;
  }
}

}  // namespace

SolutionMotion interpolateSolution(const Trajectory& trajectory, const Model& model) {
  if (trajectory.inDegrees)
    throw Error("the solution is in degrees (inDegrees=yes) and its rotational columns were not converted");
  if (trajectory.numRows() < 2)
    throw Error("the solution has " + std::to_string(trajectory.numRows()) + " row(s); the verifier needs at least 2");
  auto coordinates = std::make_shared<std::vector<InterpolatedCoordinate>>();
  bool complete = true;  // value, speed and accel of every coordinate
  for (const auto& info : model.coordinates()) {
    coordinates->push_back(interpolateCoordinate(trajectory, info));
    complete = complete && coordinates->back().hasSpeed && coordinates->back().hasAccel;
  }
  const ContactForcesOfTime contact = interpolateContactForces(trajectory, model);

  // With q, q', q'' of every coordinate: tau(t) is inverse dynamics of the interpolated motion
  // plus the file's own departure from it at the samples, interpolated linearly.
  std::shared_ptr<ModelData> data;
  if (complete) {
    data = model.createData();
    fitGeneralizedForceResiduals(trajectory, model, *data, contact, *coordinates);
  }

  SolutionMotion motion;
  motion.initialTime = trajectory.times().front();
  motion.finalTime = trajectory.times().back();
  motion.breakpoints = trajectory.times();
  motion.interpolated = true;
  if (const auto k = trajectory.metadata.find("kinematics"); k != trajectory.metadata.end()) {
    if (k->second != "integrated" && k->second != "central_differences")
      throw Error("the solution's header has kinematics=" + k->second + "; expected integrated or central_differences");
    motion.kinematics = k->second;
  }
  motion.source = complete ? "interpolated samples (inverse dynamics of the interpolated motion, corrected to the "
                             "file's generalized forces at the samples)"
                           : "interpolated samples (cubic splines of the generalized forces)";
  const double t0 = motion.initialTime, tf = motion.finalTime;
  const Model* modelPointer = &model;
  // A file has one row per time: the limit from before a phase boundary is the row just before
  // it (rowTimeOnSide), so a replay that ends a segment there sees the jump.
  auto times = std::make_shared<std::vector<double>>(trajectory.times());
  motion.evaluate = [coordinates, contact, t0, tf, data, modelPointer, times](double t, Side side, MotionSample& out) {
    evaluateInterpolated(*coordinates, contact, *modelPointer, data.get(),
                         std::clamp(rowTimeOnSide(*times, t, side), t0, tf), out);
  };
  return motion;
}

}  // namespace spacetime
