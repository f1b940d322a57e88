#include "support/kdl_arm.hpp"

#include <kdl/joint.hpp>
#include <kdl/rigidbodyinertia.hpp>
#include <kdl/rotationalinertia.hpp>
#include <kdl/segment.hpp>

namespace tipover {

KDL::Vector kdlVector(const Vec3& v) { return KDL::Vector(v.x(), v.y(), v.z()); }

namespace {

KDL::Rotation toKdl(const Mat3& r) {
  return KDL::Rotation(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1),
                       r(2, 2));
}

KDL::Frame toKdl(const Pose& pose) {
  return KDL::Frame(toKdl(pose.rotation), kdlVector(pose.translation));
}

// KDL::RigidBodyInertia takes the mass, the COM and the rotational inertia about the COM,
// as our RigidBodyInertia holds them.
KDL::RigidBodyInertia toKdl(const RigidBodyInertia& body) {
  const Mat3& i = body.inertiaAboutCom;
  return KDL::RigidBodyInertia(
      body.mass, kdlVector(body.com),
      KDL::RotationalInertia(i(0, 0), i(1, 1), i(2, 2), i(0, 1), i(0, 2), i(1, 2)));
}

}  // namespace

KDL::Chain kdlArmChain(const Model& model, const Payload& payload, bool withVirtualBase) {
  KDL::Chain chain;
  const KDL::Frame rootInR(toKdl(model.armRootRotation()),
                           KDL::Vector::Zero());  // body 0 sits at O_R
  if (withVirtualBase) {
    for (const auto type : {KDL::Joint::TransX, KDL::Joint::TransY, KDL::Joint::TransZ,
                            KDL::Joint::RotX, KDL::Joint::RotY}) {
      chain.addSegment(KDL::Segment(KDL::Joint(type)));
    }
    chain.addSegment(KDL::Segment(model.armRootLink(), KDL::Joint(KDL::Joint::RotZ), rootInR,
                                  toKdl(model.armRoot())));
  } else {
    chain.addSegment(KDL::Segment(model.armRootLink(), KDL::Joint(KDL::Joint::Fixed), rootInR,
                                  toKdl(model.armRoot())));
  }

  // Each arm joint turns (or slides) its body about its axis through the joint frame, placed
  // by parentToJoint in the parent body: the joint's origin and axis go in the parent's frame,
  // the segment's tip is the body frame.
  for (int i = 0; i < model.jointCount(); ++i) {
    const ArmJoint& joint = model.joints()[static_cast<std::size_t>(i)];
    const KDL::Frame parentToJoint = toKdl(joint.parentToJoint);
    const KDL::Joint::JointType type =
        joint.type == JointType::Revolute ? KDL::Joint::RotAxis : KDL::Joint::TransAxis;
    const KDL::Joint kdlJoint(joint.name, parentToJoint.p, parentToJoint.M * kdlVector(joint.axis),
                              type);
    KDL::RigidBodyInertia inertia = toKdl(model.armBodies()[static_cast<std::size_t>(i)]);
    if (i + 1 == model.jointCount()) {
      const Vec3 payloadCom = model.toolInLastBody().apply(payload.com);
      inertia = inertia + KDL::RigidBodyInertia(payload.mass, kdlVector(payloadCom));
    }
    chain.addSegment(KDL::Segment(joint.name, kdlJoint, parentToJoint, inertia));
  }
  return chain;
}

std::vector<KDL::Wrench> kdlExternalWrenches(const KDL::Chain& chain, const Model& model,
                                             const Vec6& toolWrench) {
  std::vector<KDL::Wrench> wrenches(chain.getNrOfSegments(), KDL::Wrench::Zero());
  const KDL::Wrench onTool(kdlVector(toolWrench.head<3>()), kdlVector(toolWrench.tail<3>()));
  wrenches.back() = toKdl(model.toolInLastBody()) * onTool;  // into the last body, about its origin
  return wrenches;
}

}  // namespace tipover
