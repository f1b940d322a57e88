#include "tipover/core/body_loads.hpp"

#include <Eigen/Geometry>

namespace tipover {
namespace {

// Body i's axis-aligned frame B_i in frame M, composed from the joint transforms that
// computeArmKinematics left in the workspace (Eqs. 2–6).
std::vector<Pose> axisFramesInM(const Model& model, const Workspace& ws) {
  std::vector<Pose> frames(ws.jointRotation.size());
  frames[0] = {model.armRootRotation(), model.originR()};
  for (const int k : model.treeOrder()) {
    const auto i = static_cast<std::size_t>(k + 1);
    const auto p = static_cast<std::size_t>(model.axisAlignedJoints()[k].parentBody);
    frames[i] = frames[p].compose({ws.jointRotation[i], ws.jointOffset[i]});
  }
  return frames;
}

// A point mass's (or a body COM's) weight and d'Alembert force at `point` of body i, frame M:
// a_c − g = a_i − g + ω̇ × c + ω × (ω × c) in B_i (Eq. 11).
BodyLoad pointLoad(BodyLoad::Kind kind, int index, double mass, const Vec3& point, std::size_t i,
                   const Pose& frame, const Workspace& ws) {
  const Vec3& w = ws.omega[i];
  const Vec3 accelMinusG =
      ws.accelMinusG[i] + ws.omegaDot[i].cross(point) + w.cross(w.cross(point));
  BodyLoad load;
  load.kind = kind;
  load.index = index;
  load.mass = mass;
  load.point = frame.apply(point);
  load.weight = mass * ws.gravity;
  load.inertialForce = -mass * (frame.rotation * accelMinusG) - load.weight;
  return load;
}

}  // namespace

std::vector<BodyLoad> bodyLoads(const Model& model, const State& state, const Workspace& ws) {
  std::vector<BodyLoad> loads;
  const Report& r = ws.report;

  // The platform: Eq. 33's force m (g − a_c) at its COM and its moment about O_M, split.
  const RigidBodyInertia& platform = model.platform();
  if (platform.mass > 0.0) {
    BodyLoad load;
    load.mass = platform.mass;
    load.point = platform.com;
    load.weight = platform.mass * ws.gravity;
    load.inertialForce = r.platformForce - load.weight;
    load.couple = r.platformMoment - platform.com.cross(r.platformForce);
    loads.push_back(load);
  }

  // The arm root and every tree body, each in its axis-aligned frame (Eqs. 11, 24–25).
  const std::vector<Pose> frames = axisFramesInM(model, ws);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const RigidBodyInertia& body = i == 0 ? model.armRoot() : model.axisAlignedJoints()[i - 1].body;
    if (body.mass <= 0.0) continue;
    BodyLoad load = pointLoad(BodyLoad::Kind::ArmBody, static_cast<int>(i), body.mass, body.com, i,
                              frames[i], ws);
    const Vec3& w = ws.omega[i];
    load.couple = -(frames[i].rotation *
                    (body.inertiaAboutCom * ws.omegaDot[i] + w.cross(body.inertiaAboutCom * w)));
    loads.push_back(load);
  }

  // Each tool: its payload as a point mass, and the environment's wrench (Eq. 26).
  for (int t = 0; t < model.toolCount(); ++t) {
    const Model::Tool& mount = model.tools()[static_cast<std::size_t>(t)];
    const auto i = static_cast<std::size_t>(mount.body + 1);
    const Pose toolInM = frames[i].compose(mount.inAxisFrame);
    const Payload& payload = payloadAt(state, t);
    if (payload.mass > 0.0) {
      loads.push_back(pointLoad(BodyLoad::Kind::Payload, t, payload.mass,
                                mount.inAxisFrame.apply(payload.com), i, frames[i], ws));
    }
    const Vec6& wrench = toolWrenchAt(state, t);
    if (!wrench.isZero(0.0)) {
      BodyLoad load;
      load.kind = BodyLoad::Kind::ToolWrench;
      load.index = t;
      load.point = toolInM.translation;
      load.toolForce = toolInM.rotation * wrench.head<3>();
      load.couple = toolInM.rotation * wrench.tail<3>();
      loads.push_back(load);
    }
  }
  return loads;
}

double momentAboutAxis(const Model& model, int axis, const BodyLoad& load) {
  const Vec2& p = model.polygon()[static_cast<std::size_t>(axis)];
  const Vec2& o = model.axisDirections()[static_cast<std::size_t>(axis)];
  const Vec3 arm = load.point - Vec3(p.x(), p.y(), 0.0);
  return Vec3(o.x(), o.y(), 0.0).dot(load.couple + arm.cross(load.force()));
}

}  // namespace tipover
