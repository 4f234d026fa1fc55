#include "Core/Model/SimbodySystem.h"

#include <string>

#include "Core/Common/Error.h"
#include "Core/Model/Model.h"
#include "Core/Model/ModelDescription.h"
#include "Core/Model/ModelTopology.h"

namespace spacetime {

namespace {

SimTK::Transform transformOf(const BodyFrame& f) {
  SimTK::Mat33 m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = f.rotation(i, j);
  return SimTK::Transform(SimTK::Rotation(m, true), toSimTK(f.translation));
}

/// A body's mass properties as Simbody wants them: the inertia about the body origin.
SimTK::Body::Rigid rigidBody(const BodyDescription& b) {
  const auto& I = b.inertia;
  const SimTK::Inertia aboutCom(I[0], I[1], I[2], I[3], I[4], I[5]);
  return SimTK::Body::Rigid(SimTK::MassProperties(
      b.mass, toSimTK(b.massCenter), aboutCom.shiftFromMassCenter(toSimTK(b.massCenter), b.mass)));
}

/// The mobilized body of one joint, its default q the coordinates' default values.
SimTK::MobilizedBody addMobilizedBody(SimTK::MobilizedBody& parent, const JointDescription& joint,
                                      const SimTK::Body::Rigid& body) {
  const SimTK::Transform X_PF = transformOf(joint.parent);
  const SimTK::Transform X_BM = transformOf(joint.child);
  const auto& c = joint.coordinates;
  switch (joint.type) {
    case JointType::Pin: {
      SimTK::MobilizedBody::Pin pin(parent, X_PF, body, X_BM);
      pin.setDefaultQ(c[0].defaultValue);
      return pin;
    }
    case JointType::Slider: {
      SimTK::MobilizedBody::Slider slider(parent, X_PF, body, X_BM);
      slider.setDefaultQ(c[0].defaultValue);
      return slider;
    }
    case JointType::Planar: {
      SimTK::MobilizedBody::Planar planar(parent, X_PF, body, X_BM);
      planar.setDefaultQ(SimTK::Vec3(c[0].defaultValue, c[1].defaultValue, c[2].defaultValue));
      return planar;
    }
    case JointType::Ball: {
      // Gimbal, not Ball: its q are our body-fixed X-Y-Z angles and its u = q' (Ball's u is the
      // angular velocity; see ModelDescription.h).
      SimTK::MobilizedBody::Gimbal gimbal(parent, X_PF, body, X_BM);
      gimbal.setDefaultQ(SimTK::Vec3(c[0].defaultValue, c[1].defaultValue, c[2].defaultValue));
      return gimbal;
    }
    case JointType::Free: {
      // Bushing, not Free: the Gimbal's angles plus translations in F, u = q' (Free's rotational
      // u is the angular velocity, and it uses quaternions by default).
      SimTK::MobilizedBody::Bushing bushing(parent, X_PF, body, X_BM);
      SimTK::Vec6 q0;
      for (int i = 0; i < 6; ++i) q0[i] = c[i].defaultValue;
      bushing.setDefaultQ(q0);
      return bushing;
    }
    case JointType::Weld:
      break;
  }
  return SimTK::MobilizedBody::Weld(parent, X_PF, body, X_BM);
}

/// Coordinate k's place in Simbody's q and u, checking that every joint has one q and one u per
/// coordinate and that q and u share their order.
void mapCoordinates(const ModelDescription& d, const std::vector<SimTK::MobilizedBody>& mobodOfJoint,
                    SimbodySystem& m) {
  auto fail = [&](const JointDescription& joint, const std::string& message) {
    throw InputError(d.file, joint.where.line, joint.where.elementPath, message);
  };
  const SimTK::State& s = m.defaultState;
  const int qStart = s.getQStart(m.matter.getMySubsystemIndex());
  const int uStart = s.getUStart(m.matter.getMySubsystemIndex());
  for (size_t j = 0; j < d.joints.size(); ++j) {
    const SimTK::MobilizedBody& mobod = mobodOfJoint[j];
    const auto& joint = d.joints[j];
    if (mobod.getNumQ(s) != static_cast<int>(joint.coordinates.size()) || mobod.getNumU(s) != mobod.getNumQ(s))
      fail(joint, "internal error: unexpected Simbody mobilities for joint '" + joint.name + "'");
    for (int i = 0; i < mobod.getNumQ(s); ++i) {
      m.qIndex.push_back(qStart + mobod.getFirstQIndex(s) + i);
      m.uIndex.push_back(mobod.getFirstUIndex(s) + i);
      if (m.qIndex.back() != uStart + m.uIndex.back()) fail(joint, "internal error: Simbody q and u orders differ");
    }
  }
}

}  // namespace

void buildSimbodySystem(const ModelDescription& d, const ModelTopology& topology, SimbodySystem& m) {
  try {
    m.gravityForce = SimTK::Force::Gravity(m.forces, m.matter, toSimTK(d.gravity));
    SimTK::MobilizedBody ground = m.matter.Ground();
    std::vector<SimTK::MobilizedBody> mobodOfBody(d.bodies.size());
    std::vector<SimTK::MobilizedBody> mobodOfJoint(d.joints.size());
    for (const OrderedJoint& o : topology.joints) {
      SimTK::MobilizedBody& parent = o.parentBody < 0 ? ground : mobodOfBody[o.parentBody];
      const SimTK::MobilizedBody mobod = addMobilizedBody(parent, d.joints[o.joint], rigidBody(d.bodies[o.childBody]));
      mobodOfBody[o.childBody] = mobod;
      mobodOfJoint[o.joint] = mobod;
    }
    m.defaultState = m.system.realizeTopology();
    m.system.realizeModel(m.defaultState);
    mapCoordinates(d, mobodOfJoint, m);
    for (const SimTK::MobilizedBody& mobod : mobodOfBody) m.bodyMobod.push_back(mobod.getMobilizedBodyIndex());
    for (size_t k = 0; k < d.markers.size(); ++k) {
      const int body = topology.markerBody[k];
      m.markerMobod.push_back((body < 0 ? ground : mobodOfBody[body]).getMobilizedBodyIndex());
      m.markerStation.push_back(toSimTK(d.markers[k].info.location));
    }
  } catch (const SimTK::Exception::Base& e) {
    throw InputError(d.file, 0, "", std::string("Simbody rejected the model: ") + e.getMessage());
  }
}

void setQ(SimTK::State& s, const std::vector<int>& qIndex, const Eigen::VectorXd& q) {
  SimTK::Vector& Q = s.updQ();
  for (size_t k = 0; k < qIndex.size(); ++k) Q[qIndex[k]] = q[k];
}

void setU(SimTK::State& s, const std::vector<int>& qIndex, const Eigen::VectorXd& qd) {
  SimTK::Vector& U = s.updU();
  for (size_t k = 0; k < qIndex.size(); ++k) U[qIndex[k]] = qd[k];
}

void appliedBodyForces(const SimbodySystem& system, const SimTK::State& s, const std::vector<MarkerForce>& forces,
                       SimTK::Vector_<SimTK::SpatialVec>& bodyForces) {
  // Gravity is not part of Simbody's residual or acceleration operators: it enters as body forces.
  bodyForces = system.gravityForce.getBodyForces(s);
  for (const auto& f : forces)
    system.matter.addInStationForce(s, system.markerMobod[f.marker], system.markerStation[f.marker], toSimTK(f.force),
                                    bodyForces);
}

}  // namespace spacetime
