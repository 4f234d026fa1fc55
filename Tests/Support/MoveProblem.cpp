#include "Tests/Support/MoveProblem.h"

#include "Core/Model/Model.h"
#include "Core/Problem/SpacetimeProblem.h"
#include "Plugins/Constraints/PoseAtTime.h"
#include "Plugins/Objectives/Effort.h"
#include "Plugins/Solvers/IpoptSolver.h"

namespace spacetime::test {

MoveResult solveMove(TrajectoryParameterization& parameterization, const std::string& model,
                     const std::string& coordinate, double from, double to, double duration, double tolerance) {
  const auto m = Model::load(std::string(SPACETIME_SOURCE_DIR) + "/Models/" + model);
  Effort effort;
  effort.setName("effort");
  PoseAtTime start, end;
  start.setName("start");
  start.coordinates = std::vector<std::string>{coordinate};
  start.values = std::vector<double>{from};
  start.speeds = std::vector<double>{0};
  end.setName("end");
  end.time = std::string("end");
  end.coordinates = std::vector<std::string>{coordinate};
  end.values = std::vector<double>{to};
  end.speeds = std::vector<double>{0};
  SpacetimeProblem::TimeSettings times;
  times.finalTime = duration;
  SpacetimeProblem problem(*m, parameterization, {&effort}, {&start, &end}, times);
  IpoptSolver solver;
  solver.setName("ipopt");
  solver.tolerance = tolerance;
  const SolverResult r = solver.solve(problem);
  MoveResult out;
  out.success = r.success;
  out.status = r.status;
  out.iterations = r.iterations;
  out.objective = r.objective;
  SparseRows A;
  Eigen::VectorXd lower, upper;
  parameterization.linearConstraints(A, lower, upper);
  if (A.rows() > 0 && r.x.size() > 0)
    out.maxLinearViolation = (A * r.x.head(parameterization.numVariables())).cwiseAbs().maxCoeff();
  return out;
}

}  // namespace spacetime::test
