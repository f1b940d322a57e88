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
      const Vec3 payloadCom = model.toolInBody().apply(payload.com);
      inertia = inertia + KDL::RigidBodyInertia(payload.mass, kdlVector(payloadCom));
    }
    chain.addSegment(KDL::Segment(joint.name, kdlJoint, parentToJoint, inertia));
  }
  return chain;
}

namespace {

// Tool t's link frame in its body's link frame.
const Pose& toolInBody(const Model& model, int t) {
  return t == 0 ? model.toolInBody()
                : model.description().otherTools[static_cast<std::size_t>(t - 1)].inBody;
}

}  // namespace

KDL::Wrench kdlToolWrench(const Model& model, int tool, const Vec6& toolWrench) {
  const KDL::Wrench onTool(kdlVector(toolWrench.head<3>()), kdlVector(toolWrench.tail<3>()));
  return toKdl(toolInBody(model, tool)) * onTool;
}

std::vector<KDL::Wrench> kdlExternalWrenches(const KDL::Chain& chain, const Model& model,
                                             const Vec6& toolWrench) {
  std::vector<KDL::Wrench> wrenches(chain.getNrOfSegments(), KDL::Wrench::Zero());
  wrenches.back() = kdlToolWrench(model, 0, toolWrench);  // into the last body, about its origin
  return wrenches;
}

const std::string& kdlSegmentName(const Model& model, int k) {
  const int n = model.jointCount();
  return k < n ? model.joints()[static_cast<std::size_t>(k)].name
               : model.mimics()[static_cast<std::size_t>(k - n)].joint.name;
}

KDL::Tree kdlArmTree(const Model& model, const std::vector<Payload>& payloads) {
  KDL::Tree tree("R");
  // The virtual base and the arm root: the chain's first segments.
  const KDL::Chain base = kdlArmChain(model, Payload{}, true);
  std::string hook = "R";
  for (unsigned s = 0; s < kKdlVirtualBaseJoints; ++s) {
    const KDL::Segment& segment = base.getSegment(s);
    // A tree's segments need names; the last is the arm root's.
    const std::string name = segment.getName() == model.armRootLink()
                                 ? model.armRootLink()
                                 : "virtual_base_" + std::to_string(s);
    tree.addSegment(
        KDL::Segment(name, segment.getJoint(), segment.getFrameToTip(), segment.getInertia()),
        hook);
    hook = name;
  }
  const ModelDescription& d = model.description();
  const auto n = static_cast<std::size_t>(model.jointCount());
  std::vector<bool> added(d.armBodies.size(), false);
  // Each segment once its parent's is in (parents need not come first).
  for (std::size_t sweep = 0; sweep < added.size(); ++sweep) {
    for (std::size_t k = 0; k < added.size(); ++k) {
      const int parent = model.parent(static_cast<int>(k));
      if (added[k] || (parent >= 0 && !added[static_cast<std::size_t>(parent)])) continue;
      const ArmJoint& joint = k < n ? d.joints[k] : d.mimics[k - n].joint;
      const KDL::Frame parentToJoint = toKdl(joint.parentToJoint);
      const KDL::Joint kdlJoint(
          joint.name, parentToJoint.p, parentToJoint.M * kdlVector(joint.axis.normalized()),
          joint.type == JointType::Revolute ? KDL::Joint::RotAxis : KDL::Joint::TransAxis);
      KDL::RigidBodyInertia inertia = toKdl(d.armBodies[k]);
      for (int t = 0; t < model.toolCount(); ++t) {
        if (model.tools()[static_cast<std::size_t>(t)].body != static_cast<int>(k)) continue;
        const Payload& payload = payloads[static_cast<std::size_t>(t)];
        const Vec3 payloadCom = toolInBody(model, t).apply(payload.com);
        inertia = inertia + KDL::RigidBodyInertia(payload.mass, kdlVector(payloadCom));
      }
      const std::string& parentSegment =
          parent < 0 ? model.armRootLink() : kdlSegmentName(model, parent);
      tree.addSegment(KDL::Segment(joint.name, kdlJoint, parentToJoint, inertia), parentSegment);
      added[k] = true;
    }
  }
  return tree;
}

}  // namespace tipover
