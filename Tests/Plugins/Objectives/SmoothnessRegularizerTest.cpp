// SmoothnessRegularizer: a pair term over adjacent evaluation points.
#include <gtest/gtest.h>

#include <random>

#include "Core/Model/Model.h"
#include "Core/Problem/SpacetimeProblem.h"
#include "Plugins/Constraints/PoseAtTime.h"
#include "Plugins/Objectives/Effort.h"
#include "Plugins/Objectives/SmoothnessRegularizer.h"
#include "Plugins/Parameterizations/HermiteSimpsonCollocation.h"
#include "Plugins/Solvers/IpoptSolver.h"
#include "Tests/Plugins/TermTestSupport.h"

namespace spacetime {
namespace {

using test::modelPath;

/// The block move (1 kg, x 0 -> 1 in 1 s at rest at both ends) with effort plus a force-rate term.
struct BlockMove {
  std::unique_ptr<Model> model = Model::load(modelPath("block.osim"));
  HermiteSimpsonCollocation mesh;
  Effort effort;
  SmoothnessRegularizer smooth;
  PoseAtTime start, end;
  std::unique_ptr<SpacetimeProblem> problem;
  BlockMove(double smoothWeight, const std::string& quantity = "force_rate") {
    mesh.num_intervals = 10;
    smooth.weight = smoothWeight;
    smooth.quantity = quantity;
    smooth.setName("smooth");
    start.coordinates = std::vector<std::string>{"x"};
    start.values = std::vector<double>{0};
    start.speeds = std::vector<double>{0};
    end.setName("end");
    end.time = std::string("end");
    end.coordinates = std::vector<std::string>{"x"};
    end.values = std::vector<double>{1};
    end.speeds = std::vector<double>{0};
    problem = std::make_unique<SpacetimeProblem>(*model, mesh, std::vector<Objective*>{&effort, &smooth},
                                                 std::vector<Constraint*>{&start, &end},
                                                 SpacetimeProblem::TimeSettings{});
  }
};

TEST(SmoothnessRegularizer, AnalyticDerivativesEqualTheDefaultDifferences) {
  for (const std::string quantity : {"force_rate", "jerk"}) {
    auto model = Model::load(modelPath("double_pendulum.osim"));
    auto data = model->createData();
    SmoothnessRegularizer r;
    r.quantity = quantity;
    r.initialize(ProblemInfo{*model, 0, 1, false});
    Eigen::VectorXd q(2), qd(2), qdda(2), qddb(2), taua(2), taub(2);
    q << 0.3, -0.2;
    qd << 0.1, 0.4;
    qdda << 1, 2;
    qddb << -1, 3;
    taua << 5, -6;
    taub << 7, 8;
    const PointState a{0.1, q, qd, qdda, taua, *model, *data}, b{0.2, q, qd, qddb, taub, *model, *data};
    const double dt = 0.1;
    PointJacobian ga, gb, fa, fb;
    double gdt, fdt;
    r.pairGradient(a, b, dt, ga, gb, gdt);
    r.Objective::pairGradient(a, b, dt, fa, fb, fdt);
    EXPECT_LT((ga.tau - fa.tau).cwiseAbs().maxCoeff(), 1e-5) << quantity;
    EXPECT_LT((gb.qdd - fb.qdd).cwiseAbs().maxCoeff(), 1e-5) << quantity;
    EXPECT_NEAR(gdt, fdt, 1e-4 * std::abs(fdt)) << quantity;
    Eigen::MatrixXd H, F;
    r.pairHessian(a, b, dt, H);
    r.Objective::pairHessian(a, b, dt, F);
    EXPECT_LT((H - F).cwiseAbs().maxCoeff(), 1e-3) << quantity;
    const double expected = quantity == "force_rate" ? ((taub - taua).squaredNorm() / dt) : ((qddb - qdda).squaredNorm() / dt);
    EXPECT_DOUBLE_EQ(r.pairCost(a, b, dt), expected);
  }
}

TEST(SmoothnessRegularizer, GradientAndHessianOfTheProblemAreExactForTheBlock) {
  BlockMove f(0.01);
  NonlinearProgram& p = *f.problem;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::VectorXd x = p.initialGuess();
  for (int i = 0; i < x.size(); ++i) x[i] += 0.2 * u(rng);
  Eigen::VectorXd g;
  p.objectiveGradient(x, g);
  std::vector<int> rows, cols;
  p.hessianStructure(rows, cols);
  Eigen::VectorXd values;
  p.hessianValues(x, 1.0, Eigen::VectorXd::Zero(p.numConstraints()), values);
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(p.numVariables(), p.numVariables());
  for (size_t k = 0; k < rows.size(); ++k) {
    H(rows[k], cols[k]) += values[k];
    if (rows[k] != cols[k]) H(cols[k], rows[k]) += values[k];
  }
  Eigen::VectorXd gp, gm;
  for (int j = 0; j < x.size(); ++j) {
    const double h = 1e-6, xj = x[j];
    x[j] = xj + h;
    const double fp = p.objective(x);
    p.objectiveGradient(x, gp);
    x[j] = xj - h;
    const double fm = p.objective(x);
    p.objectiveGradient(x, gm);
    x[j] = xj;
    EXPECT_NEAR(g[j], (fp - fm) / (2 * h), 1e-5 * std::max(1.0, std::abs(g[j]))) << "gradient " << j;
    const Eigen::VectorXd column = (gp - gm) / (2 * h);
    EXPECT_LT((H.col(j) - column).cwiseAbs().maxCoeff(), 1e-4 * std::max(1.0, column.cwiseAbs().maxCoeff()))
        << "Hessian column " << j;
  }
}

TEST(SmoothnessRegularizer, AWeightTradesEffortForSmootherForces) {
  // Effort alone: F = 6 - 12 t, whose force rate integrates to 144.
  BlockMove plain(0.0), smoothed(0.1);
  IpoptSolver solver;
  const SolverResult a = solver.solve(*plain.problem);
  const SolverResult b = solver.solve(*smoothed.problem);
  ASSERT_TRUE(a.success && b.success) << a.status << " " << b.status;
  const auto rateA = plain.problem->objectiveBreakdown(a.x);
  EXPECT_NEAR(rateA[0].second, 12, 1e-6);  // effort optimum
  // The regularizer at the plain optimum (weight 0 gives 0, so evaluate with the smoothed problem).
  const double rateAtPlain = smoothed.problem->objectiveBreakdown(a.x)[1].second / 0.1;
  const double rateAtSmoothed = smoothed.problem->objectiveBreakdown(b.x)[1].second / 0.1;
  EXPECT_NEAR(rateAtPlain, 144, 1.0);
  EXPECT_LT(rateAtSmoothed, rateAtPlain);
  EXPECT_GT(smoothed.problem->objectiveBreakdown(b.x)[0].second, 12);  // effort pays for it
}

TEST(SmoothnessRegularizer, BadQuantityIsAnInputErrorWithASuggestion) {
  auto model = Model::load(modelPath("block.osim"));
  SmoothnessRegularizer r;
  r.quantity = std::string("forcerate");
  try {
    r.initialize(ProblemInfo{*model, 0, 1, false});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'force_rate'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace spacetime
