#include "Core/Model/ModelTesting.h"

#include <string>

#include "Core/Common/Error.h"
#include "Core/Model/ModelInternals.h"

namespace spacetime {

const SimTK::MultibodySystem& ModelTesting::system(const Model& model) { return model.impl_->simbody.system; }

int ModelTesting::simbodyQIndex(const Model& model, int k) {
  if (k < 0 || k >= model.numCoordinates())
    throw Error("ModelTesting::simbodyQIndex: coordinate index " + std::to_string(k) + " out of range");
  return model.impl_->simbody.qIndex[k];
}

void ModelTesting::simbodyInverseDynamics(const Model& model, ModelData& data, const Eigen::VectorXd& q,
                                          const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                          const std::vector<MarkerForce>& forces, Eigen::VectorXd& tau) {
  const SimbodySystem& m = model.impl_->simbody;
  auto& ws = model.workspace(data, "inverseDynamics");
  const int n = model.numCoordinates();
  checkInverseDynamicsArguments(q, qd, qdd, forces, n, model.impl_->markers.size());
  setQ(ws.state, m.qIndex, q);
  setU(ws.state, m.qIndex, qd);
  m.system.realize(ws.state, SimTK::Stage::Velocity);
  appliedBodyForces(m, ws.state, forces, ws.bodyForces);
  for (int k = 0; k < n; ++k) ws.udot[m.uIndex[k]] = qdd[k];
  m.matter.calcResidualForceIgnoringConstraints(ws.state, ws.zeroMobilityForces, ws.bodyForces,
                                                ws.udot, ws.residual);
  tau.resize(n);
  for (int k = 0; k < n; ++k) tau[k] = ws.residual[m.uIndex[k]];
}

void ModelTesting::simbodyMassMatrix(const Model& model, ModelData& data, const Eigen::VectorXd& q,
                                     Eigen::MatrixXd& M) {
  const SimbodySystem& m = model.impl_->simbody;
  auto& ws = model.workspace(data, "massMatrix");
  const int n = model.numCoordinates();
  checkSize(q, n, "q", "massMatrix");
  setQ(ws.state, m.qIndex, q);
  m.system.realize(ws.state, SimTK::Stage::Position);
  m.matter.calcM(ws.state, ws.M);
  M.resize(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) M(i, j) = ws.M(m.uIndex[i], m.uIndex[j]);
}

}  // namespace spacetime
