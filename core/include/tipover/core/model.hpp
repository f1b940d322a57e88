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
  Pose parentToJoint;          // joint frame at q = 0, in the parent arm body's frame
  Vec3 axis = Vec3::UnitZ();   // unit axis in the joint frame
  double lowerLimit = -std::numeric_limits<double>::infinity();  // rad or m
  double upperLimit = std::numeric_limits<double>::infinity();   // rad or m
  double velocityLimit = std::numeric_limits<double>::infinity();  // max |q̇|, rad/s or m/s
  double effortLimit = std::numeric_limits<double>::infinity();    // N·m or N
};

// A wheel and the point where it touches the ground, in frame M.
struct Wheel {
  std::string link;
  double radius = 0.0;     // m; 0 for a contact given as an explicit polygon vertex
  Vec3 contact = Vec3::Zero();
};

// The payload carried by the tool: a point mass (kg) at `com` in the tool link's frame.
struct Payload {
  double mass = 0.0;
  Vec3 com = Vec3::Zero();
};

// Algorithm 1's margins (N·m): avoidance runs while TOM_2 <= TOM_max <= TOM_1, a stop is
// requested past TOM_1.
struct TipOverMargins {
  double tom1 = -10.0;
  double tom2 = -600.0;
};

// Gains and limits of the avoidance law (Eq. 36).
struct AvoidanceParameters {
  std::vector<double> jointGains;                    // k_i, one per arm joint
  Vec3 platformGains = Vec3(0.2, 0.2, 0.6);          // k_m = [k_x, k_y, k_z]
  Vec3 platformVelocityMin = Vec3(-0.4, -0.4, -0.8);  // ξ_min: [v_x, v_y, ω_z], m/s and rad/s
  Vec3 platformVelocityMax = Vec3(0.4, 0.4, 0.8);     // ξ_max
};

// Wheel–terrain contact (Eqs. 19–21).
struct TerrainParameters {
  double rollingFriction = 0.02;     // μ: rolling resistance per unit normal load
  double tractionCoefficient = 0.6;  // peak tangential/normal force ratio the ground supplies
};

// The robot as the evaluation sees it: a platform body and a serial arm on it. Links that
// are not moved by an arm joint are merged into the rigid body they ride on.
struct Model {
  std::string name;
  std::string platformLink;
  std::string armRootLink;  // the link the first arm joint hangs from (the paper's m0)
  std::string toolLink;     // where the payload and the tool wrench act

  Pose platformToM;         // frame M in the platform link's frame
  Vec3 originR = Vec3::Zero();  // O_R in frame M (frame R is parallel to M, Eq. 1)
  Mat3 armRootRotation = Mat3::Identity();  // arm root link's axes in frame M

  RigidBodyInertia platform;  // everything outside the arm subtree, in frame M
  RigidBodyInertia armRoot;   // the arm root link with what rides on it, in its own frame
  std::vector<ArmJoint> joints;
  std::vector<RigidBodyInertia> armBodies;  // body i moves with joint i, in joint i's frame
  Pose toolInLastBody;      // tool link frame in the last arm body's frame

  std::vector<Wheel> wheels;
  std::vector<Vec2> polygon;  // support polygon vertices [x, y] in frame M, counterclockwise
  std::vector<std::string> contactNames;  // a short name per polygon vertex; empty: 1, 2, ...
  // Filled by finalizeModel from the polygon:
  Vec2 polygonCentroid = Vec2::Zero();  // area centroid: the balanced reference point
  std::vector<Vec2> axisDirections;     // o_i: unit vector from vertex i to i+1 (Eq. 31)
  std::vector<double> platformInertiaAboutAxes;  // the platform's moment of inertia about axis i, kg·m²
  // Least-norm map from [normal load, −M_x, −M_y] (applied moment about O_M) to the contacts' normal forces
  // (n × 3): the distribution of a rigid chassis on equal springs.
  Eigen::Matrix<double, Eigen::Dynamic, 3> supportForceMap;
  // Filled by finalizeModel for the evaluation: each arm body re-expressed in a frame whose z
  // is its joint axis, so a joint moves its body by a rotation about, or a translation along, z.
  struct AxisAlignedJoint {
    Mat3 fixedRotation;     // body frame at q = 0 in the parent's axis-aligned frame
    Vec3 offset;            // body origin at q = 0 in the parent's axis-aligned frame
    Mat3 axisFrameInLink;   // the axis-aligned frame's axes in the link frame (z = joint axis)
    RigidBodyInertia body;  // armBodies[i] in the axis-aligned frame
  };
  std::vector<AxisAlignedJoint> axisAlignedJoints;
  Pose toolInAxisFrame;     // toolInLastBody in the last body's axis-aligned frame

  Payload defaultPayload;
  TipOverMargins margins;
  AvoidanceParameters avoidance;
  TerrainParameters terrain;

  [[nodiscard]] int jointCount() const { return static_cast<int>(joints.size()); }
  [[nodiscard]] int axisCount() const { return static_cast<int>(polygon.size()); }
  [[nodiscard]] std::string contactName(int i) const {
    return contactNames.empty() ? std::to_string(i + 1) : contactNames[i];
  }
  // Axis i as the paper names its tip-over axes: "TOA" and its two contacts' names (TOA12).
  [[nodiscard]] std::string axisName(int i) const {
    return "TOA" + contactName(i) + contactName((i + 1) % axisCount());
  }
};

// Checks what the evaluation relies on (sizes agree, polygon convex and counterclockwise,
// masses finite and non-negative, limits ordered, margins ordered), normalizes the joint
// axes, fills the polygon-derived fields and sizes jointGains (default 1e-4 each); throws
// std::invalid_argument naming the offending element.
void finalizeModel(Model& model);

}  // namespace tipover
