// Specification of the forward-dynamics verifier (Core/Verification): the interpolants of a
// solution file, the replay of hand-made motions with known forces (actuated: the block move
// with its analytic force; unactuated: a pendulum and a particle held by a contact force at a
// marker, the path contact forces take), failures naming the coordinate and the time,
// restarts for an unstable motion, integrator failures, and the report's files.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>

#include "Core/Common/Error.h"
#include "Core/Model/Model.h"
#include "Core/Verification/ForwardDynamicsVerifier.h"
#include "Core/Verification/SolutionMotion.h"
#include "Tests/Core/Model/ModelTestSupport.h"
#include "Tests/Support/HeldMotions.h"
#include "Tests/Support/TrajectoryTestHelpers.h"
#include "Tests/Support/Expectations.h"

namespace spacetime {
namespace {
namespace fs = std::filesystem;

using test::shippedModel;

fs::path modelCopyFolder() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::temp_directory_path() /
                       ("spacetime_verifier_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// A model with every actuator removed (its coordinates free), loaded from a temporary copy.
std::unique_ptr<Model> unactuated(const std::string& file) {
  const fs::path copy = modelCopyFolder() / file;
  test::writeUnactuatedCopy(shippedModel(file), copy.string());
  return Model::load(copy.string());
}

/// A motion given by functions, with its forces (tau, marker forces) computed by `forces`.
SolutionMotion functionMotion(double t0, double tf, const test::GivenMotion& given,
                              std::function<void(double, const Eigen::VectorXd&, const Eigen::VectorXd&,
                                                 const Eigen::VectorXd&, MotionSample&)> forces) {
  SolutionMotion m;
  m.initialTime = t0;
  m.finalTime = tf;
  m.source = "test functions";
  m.evaluate = [given, forces](double t, Side, MotionSample& out) {
    given.at(t, out.q, out.qd, out.qdd);
    forces(t, out.q, out.qd, out.qdd, out);
  };
  return m;
}

// ---------------------------------------------------------------------------------------------
// Interpolants.

TEST(SolutionInterpolation, NaturalSplineIsExactForLinesAndCubicHermiteForCubics) {
  std::vector<double> x{0, 0.1, 0.25, 0.4, 0.7, 1.0}, line, cubic, slope;
  for (double t : x) {
    line.push_back(2 - 3 * t);
    cubic.push_back(3 * t * t - 2 * t * t * t);
    slope.push_back(6 * t - 6 * t * t);
  }
  const interpolation::NaturalCubicSpline s(x, line);
  const interpolation::CubicHermite h(x, cubic, slope);
  for (double t = 0; t <= 1; t += 0.013) {
    EXPECT_NEAR(s.value(t), 2 - 3 * t, 1e-14);
    EXPECT_NEAR(s.derivative(t), -3, 1e-13);
    EXPECT_NEAR(h.value(t), 3 * t * t - 2 * t * t * t, 1e-14);
    EXPECT_NEAR(h.derivative(t), 6 * t - 6 * t * t, 1e-13);
    EXPECT_NEAR(h.secondDerivative(t), 6 - 12 * t, 1e-11);
  }
  // Clamped outside.
  EXPECT_DOUBLE_EQ(s.value(-1), 2);
  EXPECT_DOUBLE_EQ(h.value(2), 1);
}

TEST(SolutionInterpolation, MonotoneCubicNeitherOvershootsAJumpNorLeavesZero) {
  // A contact force: zero, then on during [0.3, 0.6], then zero again.
  std::vector<double> x, y;
  for (int k = 0; k <= 20; ++k) {
    x.push_back(0.05 * k);
    y.push_back(x.back() >= 0.3 - 1e-12 && x.back() <= 0.6 + 1e-12 ? 10 + 5 * x.back() : 0);
  }
  const auto f = interpolation::monotoneCubic(x, y);
  for (double t = 0; t <= 1; t += 0.001) {
    EXPECT_GE(f.value(t), -1e-12) << t;
    EXPECT_LE(f.value(t), 13 + 1e-12) << t;
    if (t < 0.25 || t > 0.65) EXPECT_EQ(f.value(t), 0.0) << t;
  }
  for (size_t k = 0; k < x.size(); ++k) EXPECT_DOUBLE_EQ(f.value(x[k]), y[k]);
}

TEST(SolutionInterpolation, AccelerationsConsistentWithSpeedsAreExactForLinearAndHermiteSimpsonQuadratics) {
  // Hermite-Simpson: a quadratic acceleration sampled at a node, the midpoint and the next node,
  // speeds its integral.
  auto a = [](double t) { return 1 + 2 * t - 7 * t * t; };
  auto v = [](double t) { return 0.5 + t + t * t - 7 * t * t * t / 3; };
  const std::vector<double> x{0, 0.05, 0.1};
  const interpolation::AccelerationInterpolant quadratic(x, {a(0), a(0.05), a(0.1)}, {v(0), v(0.05), v(0.1)});
  for (double t = 0; t <= 0.1; t += 0.001) EXPECT_NEAR(quadratic.value(t), a(t), 1e-12) << t;
  // Linear between samples (a cubic B-spline sampled at its knots and more).
  const interpolation::AccelerationInterpolant linear({0, 1, 3}, {1, 3, -1}, {0, 2, 4});
  EXPECT_NEAR(linear.value(0.5), 2, 1e-14);
  EXPECT_NEAR(linear.value(2), 1, 1e-14);
}

TEST(SolutionInterpolation, MissingColumnsAndBadContactColumnsAreNamed) {
  const auto model = Model::load(shippedModel("pendulum.osim"));
  Trajectory noForce({"/jointset/pin/q/value", "/jointset/pin/q/speed"});
  noForce.appendRow(0, test::vec({0, 0}));
  noForce.appendRow(1, test::vec({0, 0}));
  try {
    interpolateSolution(noForce, *model);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_CONTAINS(e.what(), "'/jointset/pin/q/generalized_force'");
  }
  Trajectory badContact({"/jointset/pin/q/value", "/jointset/pin/q/generalized_force", "/contactset/hold/toe/force_x",
                         "/contactset/hold/toe/force_y", "/contactset/hold/toe/force_z"});
  badContact.appendRow(0, Eigen::VectorXd::Zero(5));
  badContact.appendRow(1, Eigen::VectorXd::Zero(5));
  try {
    interpolateSolution(badContact, *model);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_CONTAINS(e.what(), "toe");
    EXPECT_CONTAINS(e.what(), "did you mean 'tip'");
  }
  Trajectory incomplete({"/jointset/pin/q/value", "/jointset/pin/q/generalized_force", "/contactset/hold/tip/force_x"});
  incomplete.appendRow(0, Eigen::VectorXd::Zero(3));
  incomplete.appendRow(1, Eigen::VectorXd::Zero(3));
  EXPECT_THROW(interpolateSolution(incomplete, *model), Error);
}

// ---------------------------------------------------------------------------------------------
// Replays.

/// The block move's analytic optimum, x = 3 t^2 - 2 t^3, F = 6 - 12 t (1 kg, no gravity along x).
SolutionMotion blockMove(double forceScale) {
  test::GivenMotion given{[](double t, Eigen::VectorXd& q, Eigen::VectorXd& qd, Eigen::VectorXd& qdd) {
    q = test::vec({3 * t * t - 2 * t * t * t});
    qd = test::vec({6 * t - 6 * t * t});
    qdd = test::vec({6 - 12 * t});
  }};
  return functionMotion(0, 1, given,
                        [forceScale](double, const Eigen::VectorXd&, const Eigen::VectorXd&, const Eigen::VectorXd& qdd,
                                     MotionSample& out) { out.tau = forceScale * qdd; });
}

TEST(ForwardDynamicsVerifier, TheBlockMoveWithItsAnalyticForceReplaysToTheIntegratorsTolerance) {
  const auto model = Model::load(shippedModel("block.osim"));
  for (const char* method : {"bdf", "adams"}) {
    ForwardDynamicsVerifier v;
    v.integrator = method;
    const VerificationReport r = v.verify(*model, blockMove(1.0));
    EXPECT_TRUE(r.passed) << method << ": " << verificationSummaryLine(r);
    EXPECT_LT(r.maxError, 1e-7) << method;
    ASSERT_EQ(r.coordinates.size(), 1u);
    EXPECT_FALSE(r.coordinates[0].rotational);
    EXPECT_TRUE(std::isnan(r.coordinates[0].firstExceedance));
    EXPECT_GT(r.statistics.steps, 0);
    EXPECT_GT(r.statistics.rhsEvaluations, r.statistics.steps);
    // The fine grid: t0, t0 + step, ..., tf.
    ASSERT_EQ(r.times.size(), 1001u);
    EXPECT_DOUBLE_EQ(r.times.back(), 1.0);
  }
}

TEST(ForwardDynamicsVerifier, ABumpInTheForceBetweenTwoSampleTimesWhereItIsEqualIsNotSteppedOver) {
  // The block (1 kg) pushed by 10 N, plus 50 sin^2(10 pi (t - 0.5)) N on [0.5, 0.6] only: the
  // force is 10 N at both sample times 0.5 and 0.6 and up to 60 N between. After half a second
  // of constant force an adaptive integrator's step is long; one step from 0.5 to 0.6 would see
  // 10 N at both ends and miss the bump (2.5 N s: 1.1 m behind by t = 1, measured). (The sliding mass's
  // replay once did that between a node and a midpoint, depending on rounding in the solution.)
  const auto model = Model::load(shippedModel("block.osim"));
  const double w = 20 * M_PI;
  test::GivenMotion given{[w](double t, Eigen::VectorXd& q, Eigen::VectorXd& qd, Eigen::VectorXd& qdd) {
    if (t <= 0.5) {
      q = test::vec({5 * t * t});
      qd = test::vec({10 * t});
      qdd = test::vec({10});
    } else if (t <= 0.6) {
      const double u = t - 0.5;
      q = test::vec({1.25 + 5 * u + 17.5 * u * u + 25 * (std::cos(w * u) - 1) / (w * w)});
      qd = test::vec({5 + 35 * u - 25 * std::sin(w * u) / w});
      qdd = test::vec({35 - 25 * std::cos(w * u)});
    } else {
      const double u = t - 0.6;
      q = test::vec({1.925 + 8.5 * u + 5 * u * u});
      qd = test::vec({8.5 + 10 * u});
      qdd = test::vec({10});
    }
  }};
  SolutionMotion motion = functionMotion(0, 1, given,
                                         [](double, const Eigen::VectorXd&, const Eigen::VectorXd&,
                                            const Eigen::VectorXd& qdd, MotionSample& out) { out.tau = qdd; });
  motion.breakpoints = {0, 0.5, 0.6, 1};
  for (const char* method : {"bdf", "adams"}) {
    ForwardDynamicsVerifier v;
    v.integrator = method;
    const VerificationReport r = v.verify(*model, motion);
    EXPECT_TRUE(r.passed) << method << ": " << verificationSummaryLine(r);
    EXPECT_LT(r.maxError, 1e-6) << method;
  }
}

TEST(ForwardDynamicsVerifier, AForceFivePercentTooLargeFailsOnItsBackwardErrorAndTheReplaysDriftIsTheOneItExplains) {
  const auto model = Model::load(shippedModel("block.osim"));
  ForwardDynamicsVerifier v;
  const VerificationReport r = v.verify(*model, blockMove(1.05));
  EXPECT_FALSE(r.passed);
  EXPECT_CONTAINS(verificationSummaryLine(r), "the motion lacks a generalized force of 0.3");
  EXPECT_CONTAINS(verificationSummaryLine(r), " on x (/jointset/slider/x) at t = ");
  // The replay drifts by 0.05 x(t), 0.05 m at t = 1; the force's excess 0.05 |x''| integrated
  // twice explains int_0^1 (1 - s) 0.05 |6 - 12 s| ds = 0.075 m of it, times max_amplification 2
  // (the most a window allows): 0.15 m.
  EXPECT_EQ(r.firstCoordinate, -1);
  EXPECT_NEAR(r.coordinates[0].maxError, 0.05, 1e-6);
  EXPECT_NEAR(r.coordinates[0].explainedAtMax, 0.15, 2e-4);
}

/// The block move as a solution file of 101 samples (value, speed, accel, generalized force),
/// its values raised by `bump(t)`.
Trajectory blockMoveFile(const std::function<double(double)>& bump) {
  Trajectory file({"/jointset/slider/x/value", "/jointset/slider/x/speed", "/jointset/slider/x/accel",
                   "/jointset/slider/x/generalized_force"});
  for (int k = 0; k <= 100; ++k) {
    const double t = k / 100.0;
    file.appendRow(t, test::vec({3 * t * t - 2 * t * t * t + bump(t), 6 * t - 6 * t * t, 6 - 12 * t, 6 - 12 * t}));
  }
  return file;
}

TEST(ForwardDynamicsVerifier, AFilesValuesEditedSmoothlyApartFromItsSpeedsFailOnTheirSumOverTheEdit) {
  // A bump of 5 % of the span, sin^2 over [0.4, 0.6]: at most 0.8 % of the span in any one sample
  // interval, 5 % over the run of them.
  const auto model = Model::load(shippedModel("block.osim"));
  const ForwardDynamicsVerifier v;
  const VerificationReport clean = v.verify(*model, interpolateSolution(blockMoveFile([](double) { return 0.0; }), *model));
  EXPECT_TRUE(clean.passed) << verificationSummaryLine(clean);
  EXPECT_LT(clean.maxKinematicDefectShare, 1e-9);
  const VerificationReport bumped = v.verify(*model, interpolateSolution(blockMoveFile([](double t) {
                                                                           return t > 0.4 && t < 0.6
                                                                                      ? 0.05 * std::pow(std::sin(M_PI * (t - 0.4) / 0.2), 2)
                                                                                      : 0.0;
                                                                         }),
                                                                         *model));
  EXPECT_FALSE(bumped.passed);
  EXPECT_NEAR(bumped.maxKinematicDefectShare, 0.05, 1e-3);
  // The run up the bump or the one down it (each 5 %).
  const double from = bumped.timeOfMaxKinematicDefect;
  EXPECT_TRUE(std::abs(from - 0.4) < 0.011 || std::abs(from - 0.5) < 0.011) << from;
  EXPECT_CONTAINS(verificationSummaryLine(bumped), "the values of x (/jointset/slider/x) depart from its speeds (integrated) between t = ");
}

TEST(ForwardDynamicsVerifier, TheBackwardErrorOfAnActuatedCoordinateIsAShareOfTheLargestActuatedForce) {
  // The block's slider is actuated: its 5 % excess is 5 % of its force, whatever the block weighs.
  const auto model = Model::load(shippedModel("block.osim"));
  ForwardDynamicsVerifier v;
  v.max_coordinate_error = 1.0;  // the replay would let it pass
  const VerificationReport exact = v.verify(*model, blockMove(1.0));
  EXPECT_TRUE(exact.passed) << verificationSummaryLine(exact);
  EXPECT_LT(exact.maxBackwardError, 1e-12);
  // 5% too much force: it lacks -0.05 F, largest at t = 0 and 1 (|F| = 6 N).
  const VerificationReport r = v.verify(*model, blockMove(1.05));
  EXPECT_FALSE(r.passed);
  EXPECT_NEAR(r.maxBackwardError, 0.3, 1e-9);
  EXPECT_EQ(r.backwardErrorCoordinate, 0);
  EXPECT_NEAR(r.backwardErrorScale, 6.3, 1e-9);  // 1.05 * 6 N at t = 0 and 1
  EXPECT_CONTAINS(verificationSummaryLine(r), "the motion lacks a generalized force of 0.3");
  EXPECT_CONTAINS(verificationSummaryLine(r), "% of the largest actuated force");
  EXPECT_CONTAINS(verificationSummaryLine(r), "> max_backward_error 1%");
  v.max_backward_error = 0;  // not checked
  EXPECT_TRUE(v.verify(*model, blockMove(1.05)).passed);
  v.max_backward_error = -1;
  EXPECT_THROW(v.validate(), InputError);
}

TEST(ForwardDynamicsVerifier, WithoutGravityTheBackwardErrorIsAShareOfTheLargestActuatedForce) {
  // The 2 kg sliding mass (no gravity) on the block's move with 5 % too much force: it lacks
  // 0.05 * 2 * 6 = 0.6 N at t = 0, of a largest force of 1.05 * 12 = 12.6 N: 4.8 %.
  const auto model = Model::load(shippedModel("sliding_mass.osim"));
  ASSERT_EQ(model->gravity().norm(), 0.0);
  const VerificationReport r = ForwardDynamicsVerifier().verify(*model, blockMove(1.05 * 2));
  EXPECT_FALSE(r.passed);
  EXPECT_NEAR(r.backwardErrorScale, 12.6, 1e-9);
  EXPECT_NEAR(r.maxBackwardError, 0.6, 1e-9);
  EXPECT_CONTAINS(verificationSummaryLine(r), "% of the largest actuated force > max_backward_error 1%");
}

TEST(ForwardDynamicsVerifier, OnlyActuatedCoordinatesGetTheirGeneralizedForce) {
  // The pendulum without its actuator, with the swing's torque in its tau column: nothing
  // applies it, so the pendulum falls away from the motion.
  const auto free = unactuated("pendulum.osim");
  ASSERT_FALSE(free->coordinates()[0].actuated);
  auto data = free->createData();
  const SolutionMotion m = functionMotion(
      0, 1, test::pendulumSwing(),
      [&](double, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd, MotionSample& out) {
        free->inverseDynamics(*data, q, qd, qdd, {}, out.tau);
      });
  const VerificationReport r = ForwardDynamicsVerifier().verify(*free, m);
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(r.backwardErrorCoordinate, 0);
  // An unactuated coordinate's backward error is a share of the weight.
  EXPECT_DOUBLE_EQ(r.backwardErrorScale, free->totalMass() * free->gravity().norm());
  EXPECT_EQ(r.backwardErrorScaleName, "the weight M g");
  // The residual of the physical law: the torque the motion needs at the free pin.
  EXPECT_GT(r.coordinates[0].maxResidual, 1.0);

  // The same torque on the actuated pendulum replays.
  const auto driven = Model::load(shippedModel("pendulum.osim"));
  auto drivenData = driven->createData();
  const SolutionMotion d = functionMotion(
      0, 1, test::pendulumSwing(),
      [&](double, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd, MotionSample& out) {
        driven->inverseDynamics(*drivenData, q, qd, qdd, {}, out.tau);
      });
  const VerificationReport ok = ForwardDynamicsVerifier().verify(*driven, d);
  EXPECT_TRUE(ok.passed) << verificationSummaryLine(ok);
  EXPECT_LT(ok.maxError, 1e-6);
  EXPECT_TRUE(std::isnan(ok.coordinates[0].maxResidual));  // reported for unactuated coordinates only
}

TEST(ForwardDynamicsVerifier, APendulumHeldByAForceAtItsTipReplaysAndFallsWithoutIt) {
  const auto model = unactuated("pendulum.osim");
  auto data = model->createData();
  const int tip = model->markerIndex("tip");
  auto held = [&](bool withForce) {
    return functionMotion(0, 1, test::pendulumSwing(),
                          [&, withForce](double, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                         const Eigen::VectorXd& qdd, MotionSample& out) {
                            out.tau = Eigen::VectorXd::Zero(1);
                            out.markerForces.clear();
                            if (withForce)
                              out.markerForces.push_back({tip, test::holdingForce(*model, *data, tip, q, qd, qdd)});
                          });
  };
  const VerificationReport r = ForwardDynamicsVerifier().verify(*model, held(true));
  EXPECT_TRUE(r.passed) << verificationSummaryLine(r);
  EXPECT_LT(r.maxError, 1e-6);
  EXPECT_LT(r.coordinates[0].maxResidual, 1e-9);  // the motion's law holds everywhere

  const VerificationReport dropped = ForwardDynamicsVerifier().verify(*model, held(false));
  EXPECT_FALSE(dropped.passed);
  EXPECT_CONTAINS(verificationSummaryLine(dropped), "the motion lacks a generalized force of ");
  EXPECT_CONTAINS(verificationSummaryLine(dropped), " on q (/jointset/pin/q) at t = ");
  EXPECT_GT(dropped.coordinates[0].maxResidual, 1.0);
}

TEST(ForwardDynamicsVerifier, ContactForceColumnsOfASolutionFileAreAppliedAtTheirMarkers) {
  // The solution-file path of contact forces: /contactset/<phase>/<marker>/force_{x,y,z}.
  struct Case {
    const char* model;
    test::GivenMotion motion;
    const char* marker;
  };
  for (const Case& c : {Case{"pendulum.osim", test::pendulumSwing(), "tip"},
                        Case{"particle.osim", test::particleLoop(), "particle_point"}}) {
    const auto model = unactuated(c.model);
    const Trajectory file = test::heldSolution(*model, c.motion, "hold", c.marker);
    const auto contacts = findContactForceColumns(file, *model);
    ASSERT_EQ(contacts.size(), 1u);
    EXPECT_EQ(contacts[0].group, "/contactset/hold");
    EXPECT_EQ(contacts[0].markerIndex, model->markerIndex(c.marker));

    const VerificationReport r = ForwardDynamicsVerifier().verify(*model, interpolateSolution(file, *model));
    EXPECT_TRUE(r.passed) << c.model << ": " << verificationSummaryLine(r);
    EXPECT_LT(r.maxError, 1e-5) << c.model;
    // The residual of the law between samples: the forces' monotone interpolation (made for
    // their jumps at phase boundaries) against forces of up to 25 N.
    for (const auto& d : r.coordinates) EXPECT_LT(d.maxResidual, 1e-2) << c.model << " " << d.name;

    // One contact force dropped (its columns removed): the motion is no longer carried.
    std::vector<std::string> kept;
    for (const auto& label : file.labels())
      if (label.rfind("/contactset/", 0) != 0) kept.push_back(label);
    Trajectory without(kept);
    for (int k = 0; k < file.numRows(); ++k) {
      Eigen::VectorXd row(kept.size());
      for (size_t j = 0; j < kept.size(); ++j) row[j] = file.value(k, file.columnIndex(kept[j]));
      without.appendRow(file.times()[k], row);
    }
    const VerificationReport dropped = ForwardDynamicsVerifier().verify(*model, interpolateSolution(without, *model));
    EXPECT_FALSE(dropped.passed) << c.model;
    EXPECT_GE(dropped.backwardErrorCoordinate, 0) << c.model;
    EXPECT_CONTAINS(verificationSummaryLine(dropped), "the motion lacks a generalized force of ");
  }
}

/// The pendulum swaying about upright for 6 s, q = pi/2 + 0.1 sin t, driven by `scale` times
/// the torque that motion needs (inverse dynamics on `data`).
SolutionMotion uprightBalance(const Model& model, ModelData& data, double scale) {
  const test::GivenMotion upright{[](double t, Eigen::VectorXd& q, Eigen::VectorXd& qd, Eigen::VectorXd& qdd) {
    q = test::vec({M_PI / 2 + 0.1 * std::sin(t)});
    qd = test::vec({0.1 * std::cos(t)});
    qdd = test::vec({-0.1 * std::sin(t)});
  }};
  return functionMotion(0, 6, upright,
                        [&model, &data, scale](double, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                               const Eigen::VectorXd& qdd, MotionSample& out) {
                          model.inverseDynamics(data, q, qd, qdd, {}, out.tau);
                          out.tau *= scale;
                        });
}

TEST(ForwardDynamicsVerifier, RestartsMakeAnUnstableBalanceVerifiableSegmentBySegment) {
  // The pendulum swaying about upright for 6 s, q = pi/2 + 0.1 sin t, driven by exactly the
  // torque that motion needs: unstable (rate sqrt(g / l) = 3.1 / s), so the integrator's own
  // errors grow by e^19 over the whole replay.
  const auto model = Model::load(shippedModel("pendulum.osim"));
  auto data = model->createData();
  const SolutionMotion m = uprightBalance(*model, *data, 1.0);
  ForwardDynamicsVerifier v;
  v.relative_tolerance = 1e-6;
  v.absolute_tolerance = 1e-8;
  v.max_amplification = 0;  // the restarts by hand only
  // In one window the replay leaves the balance, by the integrator's own errors amplified: the
  // verdict passes and the report says how much the motion amplified them.
  const VerificationReport whole = v.verify(*model, m);
  EXPECT_TRUE(whole.passed) << verificationSummaryLine(whole);
  EXPECT_EQ(whole.segments.size(), 1u);
  EXPECT_GT(whole.maxAmplification, 1e6);
  EXPECT_GT(whole.maxError, 0.01);

  v.restart_times = std::vector<double>{1, 2, 3, 4, 5};
  const VerificationReport restarted = v.verify(*model, m);
  EXPECT_TRUE(restarted.passed) << verificationSummaryLine(restarted);
  ASSERT_EQ(restarted.segments.size(), 6u);
  for (int s = 0; s < 6; ++s) {
    EXPECT_DOUBLE_EQ(restarted.segments[s].start, s);
    EXPECT_DOUBLE_EQ(restarted.segments[s].end, s + 1);
    EXPECT_TRUE(restarted.segments[s].passed);
  }
  EXPECT_EQ(restarted.restartTimes, (std::vector<double>{1, 2, 3, 4, 5}));
  EXPECT_CONTAINS(verificationSummaryLine(restarted), "5 restart(s)");

  // Phase boundaries restart it only when asked to.
  ForwardDynamicsVerifier phases;
  phases.relative_tolerance = 1e-6;
  phases.absolute_tolerance = 1e-8;
  phases.max_amplification = 0;
  EXPECT_EQ(phases.verify(*model, m, {1, 2, 3, 4, 5}).segments.size(), 1u);
  phases.restart_at_phase_boundaries = true;
  EXPECT_EQ(phases.verify(*model, m, {1, 2, 3, 4, 5}).segments.size(), 6u);
}

TEST(ForwardDynamicsVerifier, TheWindowsOfAnUnstableMotionFollowItsInstability) {
  // The same balance about upright (rate 3.1 / s: a deviation doubles in about 0.22 s), with the
  // default automatic restarts and no restart_times: it passes, each window at most about one
  // doubling time long; a torque 20 % short fails all the same, on its backward error.
  const auto model = Model::load(shippedModel("pendulum.osim"));
  auto data = model->createData();
  ForwardDynamicsVerifier v;
  const VerificationReport exact = v.verify(*model, uprightBalance(*model, *data, 1.0));
  EXPECT_TRUE(exact.passed) << verificationSummaryLine(exact);
  EXPECT_GT(exact.restartTimes.size(), 10u);
  double previous = 0;
  for (double t : exact.restartTimes) {
    EXPECT_LT(t - previous, 0.5) << "a window ends at " << t << " s";
    previous = t;
  }
  const VerificationReport shortTorque = v.verify(*model, uprightBalance(*model, *data, 0.8));
  EXPECT_FALSE(shortTorque.passed);
  EXPECT_CONTAINS(verificationSummaryLine(shortTorque), "the motion lacks a generalized force of ");
}

TEST(ForwardDynamicsVerifier, ANegativeOrInfiniteAmplificationIsAnErrorAtTheProperty) {
  for (double bad : {-1.0, std::numeric_limits<double>::infinity()}) {
    ForwardDynamicsVerifier v;
    v.max_amplification = bad;
    EXPECT_THROW(v.validate(), InputError) << bad;
  }
}

TEST(ForwardDynamicsVerifier, AnIntegratorFailureIsAFailedReportWithItsTime) {
  const auto model = Model::load(shippedModel("block.osim"));
  SolutionMotion m = blockMove(1.0);
  const auto inner = m.evaluate;
  m.evaluate = [inner](double t, Side side, MotionSample& out) {
    inner(t, side, out);
    if (t > 0.5) out.tau[0] = std::numeric_limits<double>::quiet_NaN();  // forward dynamics refuses
  };
  const VerificationReport r = ForwardDynamicsVerifier().verify(*model, m);
  EXPECT_FALSE(r.passed);
  EXPECT_FALSE(r.integratorFailure.empty());
  EXPECT_NEAR(r.integratorFailureTime, 0.5, 0.01);
  EXPECT_LT(r.times.back(), 0.51);
  EXPECT_CONTAINS(verificationSummaryLine(r), "the replay stopped at t = ");
}

TEST(ForwardDynamicsVerifier, TheReportsFilesHoldTheGridTheJsonTheTolerancesAndStatistics) {
  const auto model = Model::load(shippedModel("block.osim"));
  ForwardDynamicsVerifier v;
  v.output_step = 0.01;
  const VerificationReport r = v.verify(*model, blockMove(1.05));
  const Trajectory t = verificationTrajectory(r);
  EXPECT_EQ(t.labels(), (std::vector<std::string>{"/jointset/slider/x/value", "/jointset/slider/x/replayed_value",
                                                  "backward_error_share"}));
  // 5 % too much force: it lacks 0.05 |x''| = 0.3 N at t = 1, of the largest force 6.3 N.
  EXPECT_NEAR(t.value(100, 2), 0.3 / 6.3, 1e-3);
  EXPECT_EQ(t.numRows(), 101);
  EXPECT_NEAR(t.value(100, 0), 1.0, 1e-12);
  EXPECT_NEAR(t.value(100, 1), 1.05, 1e-6);

  const auto j = nlohmann::json::parse(verificationJson(r));
  EXPECT_EQ(j["passed"], false);
  EXPECT_EQ(j["integrator"], "bdf");
  EXPECT_EQ(j["max_coordinate_error"], 1e-3);
  EXPECT_EQ(j["relative_tolerance"], 1e-8);
  EXPECT_EQ(j["output_step"], 0.01);
  EXPECT_TRUE(j["first_exceedance"].is_null());  // the drift is what the force's excess explains
  EXPECT_NEAR(j["backward_error"]["max"].get<double>(), 0.3, 1e-9);
  EXPECT_EQ(j["backward_error"]["passed"], false);  // 4.8% of the largest force > 1%
  const auto& x = j["coordinates"]["/jointset/slider/x"];
  EXPECT_NEAR(x["explained_at_max"].get<double>(), 0.15, 2e-3);
  EXPECT_EQ(x["unit"], "m");
  EXPECT_NEAR(x["max_error"].get<double>(), 0.05, 1e-6);
  EXPECT_GT(x["rms_error"].get<double>(), 0.0);
  EXPECT_LT(x["rms_error"].get<double>(), x["max_error"].get<double>());
  for (const char* key : {"steps", "rhs_evaluations", "jacobian_evaluations", "seconds"})
    EXPECT_TRUE(j["statistics"].contains(key)) << key;
  EXPECT_EQ(j["segments"].size(), 1u);
}

TEST(ForwardDynamicsVerifier, PropertiesAreValidated) {
  ForwardDynamicsVerifier v;
  EXPECT_NO_THROW(v.validate());
  v.integrator = "rk4";
  EXPECT_THROW(v.validate(), InputError);
  v.integrator = "adams";
  v.relative_tolerance = -1;
  EXPECT_THROW(v.validate(), InputError);
  v.relative_tolerance = 1e-8;
  v.output_step = 0;
  EXPECT_THROW(v.validate(), InputError);
  v.output_step = 1e-3;
  v.restart_times = std::vector<double>{0.5, 0.2};
  EXPECT_THROW(v.validate(), InputError);
  v.restart_times = std::vector<double>{};
  v.max_kinematic_defect = -0.01;
  EXPECT_THROW(v.validate(), InputError);
  v.max_kinematic_defect = 0.01;
  v.max_penetration = std::numeric_limits<double>::infinity();
  EXPECT_THROW(v.validate(), InputError);
}

TEST(ForwardDynamicsVerifier, APenetratingMarkerAPullingContactForceOrOneOutsideItsConeFailsTheVerdictNamingWhereAndWhen) {
  ForwardDynamicsVerifier v;
  PhysicalSoundness sound;
  sound.hasContact = true;
  sound.residualScale = 16.7;
  sound.minNormalForce = -1e-9;     // within the solver's tolerance
  sound.maxPenetration = 0.9e-3;    // within 1 mm
  sound.penetratingMarker = "heel";
  VerificationReport passed;
  passed.passed = true;
  v.checkContactConditions(sound, passed);
  EXPECT_TRUE(passed.passed);
  EXPECT_TRUE(passed.problems.empty());

  sound.maxPenetration = 2e-3;
  sound.timeOfMaxPenetration = 0.8;
  sound.minNormalForce = -0.5;
  sound.timeOfMinNormalForce = 0.41;
  VerificationReport failed;
  failed.passed = true;
  v.checkContactConditions(sound, failed);
  EXPECT_FALSE(failed.passed);
  ASSERT_EQ(failed.problems.size(), 2u);
  EXPECT_CONTAINS(failed.problems[0], "marker heel is 0.002 m below the ground at t = 0.8 s > max_penetration 0.001 m");
  EXPECT_CONTAINS(failed.problems[1], "a contact force pulls on the ground at t = 0.41 s: normal force -0.5 N");

  // Outside its cone by 1e-3 of mu is still the solver's tolerance; by 0.05, a failure.
  sound.maxPenetration = 0;
  sound.minNormalForce = 0;
  sound.maxFrictionConeExcess = 1e-3;
  VerificationReport cone;
  cone.passed = true;
  v.checkContactConditions(sound, cone);
  EXPECT_TRUE(cone.passed);
  sound.maxFrictionConeExcess = 0.05;
  sound.timeOfMaxFrictionConeExcess = 0.39;
  sound.frictionMarker = "toe";
  v.checkContactConditions(sound, cone);
  EXPECT_FALSE(cone.passed);
  ASSERT_EQ(cone.problems.size(), 1u);
  EXPECT_CONTAINS(cone.problems[0], "the contact force at toe leaves its friction cone at t = 0.39 s: |F_t| / F_n exceeds mu by 0.05");
}

}  // namespace
}  // namespace spacetime
