// The immutable robot model: what never changes between two evaluations.
//
// Frames (named as in Ding et al. 2019, Fig. 2 and Eq. 1):
//   W  world, z up (gravity along -z_W);
//   S  ground: the slope plane, tilted from W by the pitch θ_m about y (Eq. 1, W_S T);
//   M  vehicle: origin O_M on the ground below the vehicle centre, z normal to the ground,
//      x forward; it yaws by φ_m in S (Eq. 1, S_M T);
//   R  manipulator: origin O_R where the arm's base casting sits on the platform, axes
//      parallel to M (Eq. 1, M_R T).
// Units: SI throughout (m, kg, s, N, N·m, rad).
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

namespace tipover {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;

// A rigid transform: a point p_child in the child frame is rotation * p_child + translation
// in the parent frame.
struct Pose {
  Mat3 rotation = Mat3::Identity();
  Vec3 translation = Vec3::Zero();

  [[nodiscard]] Vec3 apply(const Vec3& p) const { return rotation * p + translation; }
  [[nodiscard]] Pose compose(const Pose& child) const {
    return {rotation * child.rotation, rotation * child.translation + translation};
  }
  [[nodiscard]] Pose inverse() const {
    const Mat3 rt = rotation.transpose();
    return {rt, -(rt * translation)};
  }
};

// Mass properties of one rigid body in its own frame: mass (kg), centre of mass (m) and
// rotational inertia about the COM (kg·m²), both expressed in the body frame.
struct RigidBodyInertia {
  double mass = 0.0;
  Vec3 com = Vec3::Zero();
  Mat3 inertiaAboutCom = Mat3::Zero();

  // The inertia of this body and `other` (given in this body's frame) as one rigid body.
  [[nodiscard]] RigidBodyInertia combinedWith(const RigidBodyInertia& other) const;
  // The same body described in a parent frame, where `pose` places this body's frame.
  [[nodiscard]] RigidBodyInertia expressedIn(const Pose& pose) const;
};

enum class JointType { Revolute, Prismatic };

// One actuated joint of the arm, in state order from the root to the tip.
struct ArmJoint {
  std::string name;
  JointType type = JointType::Revolute;
  Pose parentToJoint;         // joint frame at q = 0, in the parent arm body's frame
  Vec3 axis = Vec3::UnitZ();  // unit axis in the joint frame
  double lowerLimit = -std::numeric_limits<double>::infinity();    // rad or m
  double upperLimit = std::numeric_limits<double>::infinity();     // rad or m
  double velocityLimit = std::numeric_limits<double>::infinity();  // max |q̇|, rad/s or m/s
  double effortLimit = std::numeric_limits<double>::infinity();    // N·m or N
};

// Whether a joint has an effort limit to check a torque against (finite and positive).
[[nodiscard]] bool hasEffortLimit(const ArmJoint& joint);
// |τ| / effort limit for the joint's torque (N·m) or force (N); NaN without a limit.
[[nodiscard]] double effortRatio(const ArmJoint& joint, double torque);

// A joint that follows a state joint (URDF <mimic>): q = multiplier · q_leader + offset, and
// q̇, q̈ the leader's times the multiplier. It moves a body of the tree but is no state joint.
struct MimicJoint {
  ArmJoint joint;  // its geometry and type (its limits are the leader's business)
  int leader = 0;  // index of the state joint it follows
  double multiplier = 1.0;
  double offset = 0.0;  // rad or m
};

// A tool link besides the first: where its payload and tool wrench act.
struct ToolMount {
  std::string link;
  int body = -1;  // the tree joint whose body carries it
  Pose inBody;    // tool link frame in that body's frame
};

// A wheel and the point where it touches the ground, in frame M.
struct Wheel {
  std::string link;
  double radius = 0.0;  // m; 0 for a contact given as an explicit polygon vertex
  Vec3 contact = Vec3::Zero();
};

// The payload carried by the tool: a point mass (kg) at `com` in the tool link's frame.
struct Payload {
  double mass = 0.0;
  Vec3 com = Vec3::Zero();
};

// How the platform drives, which says which platform velocities ξ = [v_x, v_y, ω_z] (frame M)
// it can command: a differential, skid-steer or Ackermann drive has no v_y (Ackermann turns
// only while it moves), an omnidirectional (mecanum, omni-wheel) drive commands all three.
// Unknown (an explicit support polygon, no wheels) is treated as omnidirectional.
enum class DriveType { Unknown, Differential, SkidSteer, Omnidirectional, Ackermann };
[[nodiscard]] const char* toString(DriveType drive);  // "differential", "skid_steer", ...
// Which of v_x, v_y, ω_z the drive can change (the avoidance may change only those).
struct CommandableVelocities {
  bool vx = true, vy = true, wz = true;
};
[[nodiscard]] CommandableVelocities commandableVelocities(DriveType drive);

// What a robot is, as the loader (or a test) writes it down: a platform body and a kinematic
// tree on it (a serial arm is the tree whose joint i hangs from joint i − 1). Tree joints are
// numbered state joints first (0..n−1, the state's order), then mimic joints (n..n+m−1); body
// k moves with tree joint k. Links that are not moved by a tree joint are merged into the
// rigid body they ride on. A Model is made from it once (Model's constructor checks it); the
// description is plain data, the Model immutable.
struct ModelDescription {
  std::string name;
  std::string platformLink;
  std::string armRootLink;  // the link the first arm joint hangs from (the paper's m0)
  std::string toolLink;     // the first tool: where the payload and the tool wrench act

  Pose platformToM;                         // frame M in the platform link's frame
  Vec3 originR = Vec3::Zero();              // O_R in frame M (frame R is parallel to M, Eq. 1)
  Mat3 armRootRotation = Mat3::Identity();  // arm root link's axes in frame M

  RigidBodyInertia platform;       // everything outside the arm subtree, in frame M
  RigidBodyInertia armRoot;        // the arm root link with what rides on it, in its own frame
  std::vector<ArmJoint> joints;    // the state joints in state order; axes need not be unit length
  std::vector<MimicJoint> mimics;  // tree joints n..n+m−1
  std::vector<RigidBodyInertia> armBodies;  // body k moves with tree joint k, in its frame
  // The tree joint each tree joint hangs from, −1 for the arm root (n + m entries, a parent
  // in any order); empty: a serial arm without mimics (parent of joint i is i − 1).
  std::vector<int> parents;
  int toolBody = -1;  // the tree joint whose body carries the tool; −1: the last state joint
  Pose toolInBody;    // tool link frame in that body's frame
  // The tools after the first (a second arm's), each with its own payload and wrench in the
  // state (State::otherPayloads, otherToolWrenches); the first tool is the one the IK and the
  // tool path move.
  std::vector<ToolMount> otherTools;

  std::vector<Wheel> wheels;
  std::vector<Vec2> polygon;  // support polygon vertices [x, y] in frame M, counterclockwise
  std::vector<std::string> contactNames;  // a short name per polygon vertex; empty: 1, 2, ...

  Payload defaultPayload;
  DriveType drive = DriveType::Unknown;
};

// The robot as the evaluation sees it, immutable once made. The accessors named as
// ModelDescription's fields return them (joint axes normalized); the others return what the
// constructor derives from them.
class Model {
 public:
  // Each tree body re-expressed in a frame whose z is its joint axis, so a joint moves its
  // body by a rotation about, or a translation along, z; with where its q comes from.
  // A tool as the recursion sees it: tool t (0 the first) on the body of tree joint `body`.
  struct Tool {
    std::string link;
    int body = 0;
    Pose inAxisFrame;  // the tool link frame in that body's axis-aligned frame
  };
  // A body's mass, first moment h = m c and rotational inertia I_O = I_c + m ([c]ᵀ[c]) about its
  // frame's origin: the Newton–Euler loads about O (Eqs. 11, 24–25) without the COM's acceleration,
  // f = m a_O + ω̇ × h + ω × (ω × h) and n_O = I_O ω̇ + ω × I_O ω + h × a_O.
  struct SpatialInertia {
    double mass = 0.0;
    Vec3 firstMoment = Vec3::Zero();         // kg·m
    Mat3 inertiaAboutOrigin = Mat3::Zero();  // kg·m²
  };
  struct AxisAlignedJoint {
    Mat3 fixedRotation;      // body frame at q = 0 in the parent's axis-aligned frame
    Vec3 offset;             // body origin at q = 0 in the parent's axis-aligned frame
    Mat3 axisFrameInLink;    // the axis-aligned frame's axes in the link frame (z = joint axis)
    RigidBodyInertia body;   // armBodies[k] in the axis-aligned frame
    SpatialInertia spatial;  // the same body about the axis-aligned frame's origin
    JointType type = JointType::Revolute;
    int parentBody = 0;       // workspace body index of the parent: 0 the arm root, k + 1 joint k
    int stateJoint = 0;       // q = multiplier · q[stateJoint] + qOffset
    double multiplier = 1.0;  // 1 for a state joint
    double qOffset = 0.0;     // 0 for a state joint
  };

  // Checks what the evaluation relies on (at least one joint, sizes agree, the parents form a
  // tree, mimic leaders are state joints, polygon strictly convex and counterclockwise, masses
  // finite and non-negative, limits ordered, positive rate limits) and derives the rest. Throws
  // DescriptionError (errors.hpp) with its kind and the offending element ("support polygon",
  // "joint 'elbow'", "platform", ...).
  explicit Model(ModelDescription description);

  [[nodiscard]] const ModelDescription& description() const { return d_; }
  [[nodiscard]] const std::string& name() const { return d_.name; }
  [[nodiscard]] const std::string& platformLink() const { return d_.platformLink; }
  [[nodiscard]] const std::string& armRootLink() const { return d_.armRootLink; }
  [[nodiscard]] const std::string& toolLink() const { return d_.toolLink; }
  [[nodiscard]] const Pose& platformToM() const { return d_.platformToM; }
  [[nodiscard]] const Vec3& originR() const { return d_.originR; }
  [[nodiscard]] const Mat3& armRootRotation() const { return d_.armRootRotation; }
  [[nodiscard]] const RigidBodyInertia& platform() const { return d_.platform; }
  [[nodiscard]] const RigidBodyInertia& armRoot() const { return d_.armRoot; }
  [[nodiscard]] const std::vector<ArmJoint>& joints() const { return d_.joints; }
  [[nodiscard]] const std::vector<RigidBodyInertia>& armBodies() const { return d_.armBodies; }
  [[nodiscard]] const std::vector<MimicJoint>& mimics() const { return d_.mimics; }
  [[nodiscard]] const Pose& toolInBody() const { return d_.toolInBody; }
  [[nodiscard]] const std::vector<Wheel>& wheels() const { return d_.wheels; }
  [[nodiscard]] const std::vector<Vec2>& polygon() const { return d_.polygon; }
  [[nodiscard]] const std::vector<std::string>& contactNames() const { return d_.contactNames; }
  [[nodiscard]] const Payload& defaultPayload() const { return d_.defaultPayload; }
  [[nodiscard]] DriveType drive() const { return d_.drive; }

  // Derived from the polygon.
  [[nodiscard]] const Vec2& polygonCentroid() const { return polygonCentroid_; }  // area centroid
  // o_i: unit vector from vertex i to i+1 (Eq. 31).
  [[nodiscard]] const std::vector<Vec2>& axisDirections() const { return axisDirections_; }
  // The platform's moment of inertia about axis i, kg·m² (moment-height).
  [[nodiscard]] const std::vector<double>& platformInertiaAboutAxes() const {
    return platformInertiaAboutAxes_;
  }
  // Least-norm map from [normal load, −M_x, −M_y] (applied moment about O_M) to the contacts'
  // normal forces (n × 3): the distribution of a rigid chassis on equal springs.
  [[nodiscard]] const Eigen::Matrix<double, Eigen::Dynamic, 3>& supportForceMap() const {
    return supportForceMap_;
  }
  // Derived from the tree: tree joint k's body in its axis-aligned frame, and the tool in its.
  [[nodiscard]] const std::vector<AxisAlignedJoint>& axisAlignedJoints() const {
    return axisAlignedJoints_;
  }
  [[nodiscard]] const Pose& toolInAxisFrame() const { return tools_.front().inAxisFrame; }
  // The arm root (armRoot()) about its link frame's origin.
  [[nodiscard]] const SpatialInertia& armRootSpatial() const { return armRootSpatial_; }
  // Every tool, the first (toolLink) first; a payload and a tool wrench act at each.
  [[nodiscard]] const std::vector<Tool>& tools() const { return tools_; }
  [[nodiscard]] int toolCount() const { return static_cast<int>(tools_.size()); }
  // The index of the tool on link `link`, or −1.
  [[nodiscard]] int toolIndex(const std::string& link) const;
  // Tree joint k hangs from parent(k) (−1: the arm root).
  [[nodiscard]] int parent(int k) const { return parents_[static_cast<std::size_t>(k)]; }
  // The tree joints, every parent before its children (the order the recursions run in).
  [[nodiscard]] const std::vector<int>& treeOrder() const { return treeOrder_; }
  [[nodiscard]] int toolBody() const { return tools_.front().body; }  // carrying the first tool
  // The tree joints between the arm root and the tool, root first.
  [[nodiscard]] const std::vector<int>& toolPath() const { return toolPath_; }

  [[nodiscard]] int jointCount() const { return static_cast<int>(d_.joints.size()); }
  [[nodiscard]] int treeJointCount() const { return static_cast<int>(parents_.size()); }
  [[nodiscard]] int axisCount() const { return static_cast<int>(d_.polygon.size()); }
  [[nodiscard]] std::string contactName(int i) const {
    return d_.contactNames.empty() ? std::to_string(i + 1) : d_.contactNames[i];
  }
  // Axis i as the paper names its tip-over axes: "TOA" and its two contacts' names (TOA12).
  [[nodiscard]] std::string axisName(int i) const {
    return "TOA" + contactName(i) + contactName((i + 1) % axisCount());
  }

 private:
  void derivePolygonData();
  void deriveTree();
  void alignJointAxes();

  ModelDescription d_;
  Vec2 polygonCentroid_ = Vec2::Zero();
  std::vector<Vec2> axisDirections_;
  std::vector<double> platformInertiaAboutAxes_;
  Eigen::Matrix<double, Eigen::Dynamic, 3> supportForceMap_;
  std::vector<AxisAlignedJoint> axisAlignedJoints_;
  SpatialInertia armRootSpatial_;
  std::vector<Tool> tools_;
  std::vector<int> parents_;
  std::vector<int> treeOrder_;
  std::vector<int> toolPath_;
};

}  // namespace tipover
