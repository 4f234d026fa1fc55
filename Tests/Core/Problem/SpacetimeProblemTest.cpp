// SpacetimeProblem's derivatives are the chain rule of per-point local derivatives; these tests
// compare them with differences of the WHOLE decision vector (done here only, never in the code).
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "Core/Component/Registry.h"
#include "Core/Model/Model.h"
#include "Core/Problem/SpacetimeProblem.h"
#include "Plugins/Constraints/ForceMagnitudeLimit.h"
#include "Plugins/Constraints/PoseAtTime.h"
#include "Plugins/Objectives/Effort.h"
#include "Plugins/Parameterizations/PiecewiseLinear.h"
#include "Tests/Support/HessianChecks.h"
#include "Tests/Plugins/TermTestSupport.h"

namespace spacetime {
namespace {

using test::modelPath;
using test::randomPoint;

Eigen::MatrixXd denseJacobian(NonlinearProgram& p, const Eigen::VectorXd& x) {
  std::vector<int> rows, cols;
  p.jacobianStructure(rows, cols);
  Eigen::VectorXd values;
  p.jacobianValues(x, values);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(p.numConstraints(), p.numVariables());
  for (size_t k = 0; k < rows.size(); ++k) J(rows[k], cols[k]) += values[k];
  return J;
}

Eigen::MatrixXd fullDifferenceJacobian(NonlinearProgram& p, Eigen::VectorXd x) {
  Eigen::MatrixXd J(p.numConstraints(), p.numVariables());
  Eigen::VectorXd plus, minus;
  for (int j = 0; j < x.size(); ++j) {
    const double h = 1e-6 * std::max(1.0, std::abs(x[j]));
    const double xj = x[j];
    x[j] = xj + h;
    p.constraints(x, plus);
    x[j] = xj - h;
    p.constraints(x, minus);
    x[j] = xj;
    J.col(j) = (plus - minus) / (2 * h);
  }
  return J;
}

struct ParticleFixture {
  std::unique_ptr<Model> model = Model::load(modelPath("particle.osim"));
  PiecewiseLinear mesh;
  Effort fuel;
  ForceMagnitudeLimit thrust;
  PoseAtTime start, end;
  std::unique_ptr<SpacetimeProblem> problem;
  ParticleFixture() {
    mesh.num_intervals = 8;
    thrust.max_magnitude = 11.0;
    start.coordinates = std::vector<std::string>{"tx", "ty"};
    start.values = std::vector<double>{0, 0};
    start.speeds = std::vector<double>{0, 0};
    end.time = std::string("end");
    end.coordinates = std::vector<std::string>{"tx", "ty"};
    end.values = std::vector<double>{1, 0};
    end.setName("end");
    problem = std::make_unique<SpacetimeProblem>(*model, mesh, std::vector<Objective*>{&fuel},
                                                 std::vector<Constraint*>{&thrust, &start, &end},
                                                 SpacetimeProblem::TimeSettings{});
  }
};

TEST(SpacetimeProblem, ConstraintJacobianEqualsDifferencesOfTheWholeVector) {
  ParticleFixture f;
  const Eigen::VectorXd x = randomPoint(f.problem->numVariables(), 1);
  const Eigen::MatrixXd J = denseJacobian(*f.problem, x);
  const Eigen::MatrixXd Jfd = fullDifferenceJacobian(*f.problem, x);
  EXPECT_LT((J - Jfd).cwiseAbs().maxCoeff(), 1e-5 * std::max(1.0, Jfd.cwiseAbs().maxCoeff()));
}

TEST(SpacetimeProblem, JacobianStructureIsExactAndHasNoDuplicates) {
  ParticleFixture f;
  std::vector<int> rows, cols;
  f.problem->jacobianStructure(rows, cols);
  std::set<std::pair<int, int>> entries;
  for (size_t k = 0; k < rows.size(); ++k) EXPECT_TRUE(entries.insert({rows[k], cols[k]}).second);
  // The pose rows touch only the nodes they constrain: start values -> node 0 (2 entries),
  // start speeds -> nodes 0 and 1 (4 entries), end values -> node N (2 entries).
  const int poseRows = 6;
  const int firstPoseRow = f.problem->numConstraints() - poseRows;
  int poseEntries = 0;
  for (size_t k = 0; k < rows.size(); ++k) poseEntries += rows[k] >= firstPoseRow;
  EXPECT_EQ(poseEntries, 2 + 4 + 2);
  // Every structural entry is really reached by some x (no padding): compare with differences.
  const Eigen::MatrixXd Jfd = fullDifferenceJacobian(*f.problem, randomPoint(f.problem->numVariables(), 2));
  for (int r = 0; r < Jfd.rows(); ++r)
    for (int c = 0; c < Jfd.cols(); ++c)
      if (std::abs(Jfd(r, c)) > 1e-8) EXPECT_TRUE(entries.count({r, c})) << "missing (" << r << ", " << c << ")";
}

TEST(SpacetimeProblem, GradientEqualsDifferencesOfTheObjective) {
  ParticleFixture f;
  Eigen::VectorXd x = randomPoint(f.problem->numVariables(), 3);
  Eigen::VectorXd g;
  f.problem->objectiveGradient(x, g);
  for (int j = 0; j < x.size(); ++j) {
    const double h = 1e-6, xj = x[j];
    x[j] = xj + h;
    const double plus = f.problem->objective(x);
    x[j] = xj - h;
    const double minus = f.problem->objective(x);
    x[j] = xj;
    EXPECT_NEAR(g[j], (plus - minus) / (2 * h), 1e-4 * std::max(1.0, std::abs(g[j]))) << "variable " << j;
  }
}

TEST(SpacetimeProblem, HessianOfTheLagrangianIsExactForTheParticle) {
  // Inverse dynamics of a particle is linear in the motion, so the per-point Hessian is exact.
  ParticleFixture f;
  NonlinearProgram& p = *f.problem;
  Eigen::VectorXd x = randomPoint(p.numVariables(), 4);
  const Eigen::VectorXd lambda = randomPoint(p.numConstraints(), 5);
  const double sigma = 0.7;
  const Eigen::MatrixXd H = test::denseLagrangianHessian(p, x, sigma, lambda);
  const Eigen::MatrixXd reference = test::lagrangianHessianByDifferences(p, x, sigma, lambda, 1e-6);
  for (int j = 0; j < x.size(); ++j) {
    const Eigen::VectorXd column = reference.col(j);
    EXPECT_LT((H.col(j) - column).cwiseAbs().maxCoeff(), 1e-3 * std::max(1.0, column.cwiseAbs().maxCoeff()))
        << "column " << j;
  }
}

TEST(SpacetimeProblem, GeneratedGuessInterpolatesThePoseConstraints) {
  ParticleFixture f;
  const Eigen::VectorXd x = f.problem->initialGuess();
  // Node j of 8: tx goes linearly 0 -> 1, ty stays 0.
  for (int j = 0; j <= 8; ++j) {
    EXPECT_NEAR(x[2 * j], j / 8.0, 1e-12);
    EXPECT_NEAR(x[2 * j + 1], 0, 1e-12);
  }
}

TEST(SpacetimeProblem, PointConstraintTimesOutsideTheRangeAreInputErrors) {
  auto model = Model::load(modelPath("particle.osim"));
  PiecewiseLinear mesh;
  Effort fuel;
  PoseAtTime late;
  late.time = std::string("1.5");
  late.coordinates = std::vector<std::string>{"tx"};
  late.values = std::vector<double>{0};
  EXPECT_THROW(SpacetimeProblem(*model, mesh, {&fuel}, {&late}, SpacetimeProblem::TimeSettings{}), InputError);
}

TEST(SpacetimeProblem, UnknownCoordinateNamesSayWhatWasMeant) {
  auto model = Model::load(modelPath("particle.osim"));
  PiecewiseLinear mesh;
  Effort fuel;
  PoseAtTime pose;
  pose.coordinates = std::vector<std::string>{"tz"};
  pose.values = std::vector<double>{0};
  try {
    SpacetimeProblem(*model, mesh, {&fuel}, {&pose}, SpacetimeProblem::TimeSettings{});
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace spacetime

namespace spacetime {
namespace {

TEST(SpacetimeProblem, ResultsAreIdenticalForAnyThreadCount) {
  ParticleFixture f;
  const Eigen::VectorXd x = randomPoint(f.problem->numVariables(), 7);
  Eigen::VectorXd g1, c1, j1, h1, g3, c3, j3, h3;
  const Eigen::VectorXd lambda = randomPoint(f.problem->numConstraints(), 8);
  f.problem->setHessianKind(NonlinearProgram::HessianKind::Exact);
  f.problem->setNumThreads(1);
  const double f1 = f.problem->objective(x);
  f.problem->objectiveGradient(x, g1);
  f.problem->constraints(x, c1);
  f.problem->jacobianValues(x, j1);
  f.problem->hessianValues(x, 0.5, lambda, h1);
  f.problem->setNumThreads(3);
  Eigen::VectorXd y = x;
  y[0] += 1;  // defeat the evaluation cache
  f.problem->objective(y);
  const double f3 = f.problem->objective(x);
  f.problem->objectiveGradient(x, g3);
  f.problem->constraints(x, c3);
  f.problem->jacobianValues(x, j3);
  f.problem->hessianValues(x, 0.5, lambda, h3);
  EXPECT_EQ(f1, f3);
  EXPECT_EQ(h1, h3);
  EXPECT_EQ(g1, g3);
  EXPECT_EQ(c1, c3);
  EXPECT_EQ(j1, j3);
}

}  // namespace
}  // namespace spacetime

#include "Plugins/Constraints/GeneralizedForceBounds.h"
#include "Plugins/Parameterizations/HermiteSimpsonCollocation.h"

namespace spacetime {
namespace {

TEST(SpacetimeProblem, ExactHessianIncludesTheCurvatureOfInverseDynamics) {
  // The double pendulum's inverse dynamics is nonlinear: the Gauss-Newton Hessian misses its
  // curvature, the exact one must not (compared with differences of the Lagrangian's gradient).
  auto model = Model::load(modelPath("double_pendulum.osim"));
  HermiteSimpsonCollocation mesh;
  mesh.num_intervals = 3;
  Effort effort;
  GeneralizedForceBounds limits;
  limits.coordinates = std::vector<std::string>{"q1", "q2"};
  limits.lower = std::vector<double>{-200, -200};
  limits.upper = std::vector<double>{200, 200};
  PoseAtTime start;
  start.coordinates = std::vector<std::string>{"q1", "q2"};
  start.values = std::vector<double>{-1.5, 0};
  SpacetimeProblem problem(*model, mesh, {&effort}, {&limits, &start}, SpacetimeProblem::TimeSettings{});
  NonlinearProgram& p = problem;
  Eigen::VectorXd x = randomPoint(p.numVariables(), 21);
  const Eigen::VectorXd lambda = randomPoint(p.numConstraints(), 22);
  const double sigma = 0.5;
  p.setHessianKind(NonlinearProgram::HessianKind::Exact);
  const Eigen::MatrixXd exact = test::denseLagrangianHessian(p, x, sigma, lambda);
  p.setHessianKind(NonlinearProgram::HessianKind::GaussNewton);
  const Eigen::MatrixXd gaussNewton = test::denseLagrangianHessian(p, x, sigma, lambda);
  const Eigen::MatrixXd reference = test::lagrangianHessianByDifferences(p, x, sigma, lambda, 1e-5);
  const double scale = reference.cwiseAbs().maxCoeff();
  EXPECT_LT((exact - reference).cwiseAbs().maxCoeff(), 1e-6 * scale);
  EXPECT_GT((gaussNewton - reference).cwiseAbs().maxCoeff(), 1e-2 * scale);  // the test can tell them apart
}

}  // namespace
}  // namespace spacetime

#include "Plugins/Objectives/FinalTime.h"

namespace spacetime {
namespace {

TEST(SpacetimeProblem, HessianIncludesTheFreeFinalTimeRowAndColumn) {
  // Minimum time on a slider: linear dynamics, so with tf's row the Hessian is exact.
  auto model = Model::load(modelPath("sliding_mass.osim"));
  HermiteSimpsonCollocation mesh;
  mesh.num_intervals = 4;
  FinalTime time;
  Effort effort;
  effort.weight = 1e-3;
  GeneralizedForceBounds limits;
  limits.coordinates = std::vector<std::string>{"x"};
  limits.lower = std::vector<double>{-50};
  limits.upper = std::vector<double>{50};
  PoseAtTime start, end;
  start.coordinates = std::vector<std::string>{"x"};
  start.values = std::vector<double>{0};
  start.speeds = std::vector<double>{0};
  end.setName("end");
  end.time = std::string("end");
  end.coordinates = std::vector<std::string>{"x"};
  end.values = std::vector<double>{1};
  end.speeds = std::vector<double>{0};
  SpacetimeProblem::TimeSettings times;
  times.freeFinalTime = true;
  times.finalTimeLower = 0.1;
  times.finalTimeUpper = 2;
  SpacetimeProblem problem(*model, mesh, {&time, &effort}, {&limits, &start, &end}, times);
  NonlinearProgram& p = problem;
  Eigen::VectorXd x = p.initialGuess() + 0.1 * randomPoint(p.numVariables(), 31);
  const Eigen::VectorXd lambda = randomPoint(p.numConstraints(), 32);
  const Eigen::MatrixXd H = test::denseLagrangianHessian(p, x, 0.8, lambda);
  const Eigen::MatrixXd reference = test::lagrangianHessianByDifferences(p, x, 0.8, lambda, 1e-6);
  for (int j = 0; j < x.size(); ++j) {
    const Eigen::VectorXd column = reference.col(j);
    EXPECT_LT((H.col(j) - column).cwiseAbs().maxCoeff(), 1e-4 * std::max(1.0, column.cwiseAbs().maxCoeff()))
        << "column " << j << (j == p.numVariables() - 1 ? " (tf)" : "");
  }
}

TEST(SpacetimeProblem, RowsAreDescribedByNameAndByTimesOnTheFinalTimeOfX) {
  // A free final time guessed at 1 s and solved at 3 s: the rows' times are x's, not the guess's.
  auto model = Model::load(modelPath("sliding_mass.osim"));
  HermiteSimpsonCollocation mesh;
  mesh.setName("mesh");
  mesh.num_intervals = 4;
  FinalTime time;
  PoseAtTime end;
  end.setName("end");
  end.time = std::string("end");
  end.coordinates = std::vector<std::string>{"x"};
  end.values = std::vector<double>{1};
  SpacetimeProblem::TimeSettings times;
  times.freeFinalTime = true;
  times.finalTimeLower = 0.1;
  times.finalTimeUpper = 5;
  SpacetimeProblem problem(*model, mesh, {&time}, {&end}, times);
  Eigen::VectorXd x = problem.initialGuess();
  Eigen::VectorXd lower, upper;
  problem.variableBounds(lower, upper);
  const int tf = static_cast<int>(x.size()) - 1;
  ASSERT_EQ(problem.variableName(tf), "final time");
  x[tf] = 3;
  const ConstraintRowInfo pose = problem.describeConstraint(0, x);
  EXPECT_EQ(pose.component, "PoseAtTime 'end'");
  EXPECT_EQ(pose.quantity, "x value");
  ASSERT_EQ(pose.times.size(), 1u);
  EXPECT_DOUBLE_EQ(pose.times[0], 3.0);
  EXPECT_FALSE(pose.ofParameterization);
  EXPECT_EQ(constraintRowText(pose), "PoseAtTime 'end' at t = 3 s: x value");
  // The first defect row: the first interval, a quarter of the way, by the coordinate's name.
  const ConstraintRowInfo defect = problem.describeConstraint(1, x);
  EXPECT_TRUE(defect.ofParameterization);
  EXPECT_EQ(constraintRowText(defect), "HermiteSimpsonCollocation 'mesh' on t = 0 to 0.75 s: Simpson defect of q "
                                       "(from dq/ds) of x");
}

/// A pose whose guess hook lifts every coordinate by 0.5 after the hints placed it.
class LiftingPose : public PoseAtTime {
 public:
  void shapeGuess(const GuessContext& context, GuessMotion& motion) const override {
    motion = [placed = std::move(motion)](double s) { return Eigen::VectorXd(placed(s).array() + 0.5); };
  }
};

TEST(SpacetimeProblem, TheGeneratedGuessIsReshapedByTheConstraintsGuessHooks) {
  auto model = Model::load(modelPath("particle.osim"));
  PiecewiseLinear mesh;
  Effort fuel;
  LiftingPose pose;
  pose.coordinates = std::vector<std::string>{"tx"};
  pose.values = std::vector<double>{0};
  SpacetimeProblem problem(*model, mesh, {&fuel}, {&pose}, SpacetimeProblem::TimeSettings{});
  const Trajectory guess = problem.solution(problem.initialGuess());
  const int tx = guess.columnIndex(model->coordinates()[model->coordinateIndex("tx")].path + "/value");
  for (int k = 0; k < guess.numRows(); ++k) EXPECT_NEAR(guess.value(k, tx), 0.5, 1e-12);
}

/// A pose that also pushes on the particle with a constant force of its own: three variables.
class PushingPose : public PoseAtTime, public ForceVariables {
 public:
  void initialize(const ProblemInfo& info) override {
    PoseAtTime::initialize(info);
    marker_ = info.model.markerIndex("particle_point");
  }
  const ForceVariables* forceVariables() const override { return this; }
  int numOwnVariables() const override { return 3; }
  Eigen::VectorXd ownInitialGuess() const override { return Eigen::Vector3d(1, 2, 3); }
  void markerForces(double time, Side, std::vector<MarkerForceMap>& forces) const override {
    forces.push_back({marker_, Eigen::Matrix3d::Identity()});
  }
  std::string forceColumnGroup() const override { return "/pushers/" + name(); }

 private:
  int marker_ = 0;
};

TEST(SpacetimeProblem, AConstraintsForceVariablesJoinTheVariablesAndItsForcesTheSolutionUnderItsGroup) {
  auto model = Model::load(modelPath("particle.osim"));
  PiecewiseLinear mesh;
  Effort fuel;
  PushingPose pose;
  pose.setName("push");
  pose.coordinates = std::vector<std::string>{"tx"};
  pose.values = std::vector<double>{0};
  SpacetimeProblem problem(*model, mesh, {&fuel}, {&pose}, SpacetimeProblem::TimeSettings{});
  const int first = problem.numVariables() - 3;
  EXPECT_EQ(problem.variableName(first), "PoseAtTime 'push': variable 0");
  const Trajectory guess = problem.solution(problem.initialGuess());
  for (int axis = 0; axis < 3; ++axis) {
    const std::string label = std::string("/pushers/push/particle_point/force_") + "xyz"[axis];
    ASSERT_TRUE(guess.hasColumn(label)) << label;
    EXPECT_EQ(guess.value(0, guess.columnIndex(label)), axis + 1.0) << label;
  }
}

}  // namespace
}  // namespace spacetime
