#include "support/random_model.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace tipover::test {
namespace {

constexpr double kPi = std::numbers::pi;

int uniformInt(Rng& rng, int low, int high) {
  return std::uniform_int_distribution<int>(low, high)(rng);
}

bool chance(Rng& rng, double probability) { return uniform(rng, 0.0, 1.0) < probability; }

Vec3 uniformVector(Rng& rng, const Vec3& low, const Vec3& high) {
  return {uniform(rng, low.x(), high.x()), uniform(rng, low.y(), high.y()),
          uniform(rng, low.z(), high.z())};
}

Vec3 symmetricVector(Rng& rng, double halfWidth) {
  return uniformVector(rng, Vec3::Constant(-halfWidth), Vec3::Constant(halfWidth));
}

Mat3 randomRotation(Rng& rng) {
  std::normal_distribution<double> normal;
  Eigen::Quaterniond quaternion(normal(rng), normal(rng), normal(rng), normal(rng));
  return quaternion.normalized().toRotationMatrix();
}

Mat3 rotationAboutY(double angle) { return Eigen::AngleAxisd(angle, Vec3::UnitY()).matrix(); }

Vec3 randomUnitVector(Rng& rng) {
  std::normal_distribution<double> normal;
  return Vec3(normal(rng), normal(rng), normal(rng)).normalized();
}

// A box inertia with random edges, turned by `rotation`.
RigidBodyInertia randomBody(Rng& rng, double massLow, double massHigh, double comHalfWidth,
                            const Mat3& rotation) {
  RigidBodyInertia body;
  body.mass = uniform(rng, massLow, massHigh);
  body.com = symmetricVector(rng, comHalfWidth);
  const Mat3 principal =
      boxInertia(body.mass, uniformVector(rng, Vec3::Constant(0.04), Vec3::Constant(0.3)));
  body.inertiaAboutCom = rotation * principal * rotation.transpose();
  return body;
}

ArmJoint makeJoint(int index, JointType type, const Pose& parentToJoint, const Vec3& axis) {
  ArmJoint joint;
  joint.name = "joint" + std::to_string(index + 1);
  joint.type = type;
  joint.parentToJoint = parentToJoint;
  joint.axis = axis;
  joint.lowerLimit = type == JointType::Revolute ? -kPi : -0.3;
  joint.upperLimit = type == JointType::Revolute ? kPi : 0.3;
  return joint;
}

// Names, wheels and payload shared by every random model; then the Model.
Model completeModel(ModelDescription& model) {
  model.name = "random";
  model.platformLink = "base_link";
  model.armRootLink = "arm_base";
  model.toolLink = "tool0";
  model.wheels.clear();
  for (std::size_t j = 0; j < model.polygon.size(); ++j) {
    Wheel wheel;
    wheel.link = "contact" + std::to_string(j);
    wheel.contact = Vec3(model.polygon[j].x(), model.polygon[j].y(), 0.0);
    model.wheels.push_back(wheel);
  }
  model.defaultPayload = {1.0, Vec3(0.0, 0.0, 0.05)};
  return Model(std::move(model));
}

// Sorted angles in [0, span) with every gap (the wrap-around one when `wrap`) at least
// `minGap`.
std::vector<double> spreadAngles(Rng& rng, int count, double span, double minGap, bool wrap) {
  while (true) {
    std::vector<double> angles;
    for (int i = 0; i < count; ++i) angles.push_back(uniform(rng, 0.0, span));
    std::sort(angles.begin(), angles.end());
    bool spread = true;
    for (int i = 0; i + 1 < count; ++i) spread = spread && angles[i + 1] - angles[i] >= minGap;
    if (wrap) spread = spread && angles.front() + span - angles.back() >= minGap;
    if (!wrap) spread = spread && angles.front() >= minGap && span - angles.back() >= minGap;
    if (spread) return angles;
  }
}

}  // namespace

double uniform(Rng& rng, double low, double high) {
  return std::uniform_real_distribution<double>(low, high)(rng);
}

Mat3 boxInertia(double mass, const Vec3& size) {
  const Vec3 s = size.cwiseAbs2();
  return (mass / 12.0 * Vec3(s.y() + s.z(), s.x() + s.z(), s.x() + s.y())).asDiagonal();
}

Model randomModel(Rng& rng) {
  ModelDescription model;

  // Platform: a box lifted above the ground, inertia turned arbitrarily.
  const Vec3 platformSize = uniformVector(rng, Vec3(0.6, 0.4, 0.2), Vec3(1.4, 1.0, 0.5));
  model.platform.mass = uniform(rng, 20.0, 150.0);
  model.platform.com = Vec3(uniform(rng, -0.1, 0.1), uniform(rng, -0.1, 0.1),
                            0.5 * platformSize.z() + uniform(rng, 0.05, 0.2));
  const Mat3 platformAxes = randomRotation(rng);
  model.platform.inertiaAboutCom =
      platformAxes * boxInertia(model.platform.mass, platformSize) * platformAxes.transpose();

  // Arm root on top of the platform.
  model.originR = Vec3(uniform(rng, -0.3, 0.3), uniform(rng, -0.2, 0.2), uniform(rng, 0.3, 0.7));
  model.armRootRotation = randomRotation(rng);
  model.armRoot = randomBody(rng, 1.0, 10.0, 0.1, randomRotation(rng));

  // A serial arm with arbitrary joint placements and axes.
  const int jointCount = uniformInt(rng, 3, 7);
  for (int i = 0; i < jointCount; ++i) {
    const JointType type = chance(rng, 0.75) ? JointType::Revolute : JointType::Prismatic;
    const Pose parentToJoint{randomRotation(rng), symmetricVector(rng, 0.3)};
    model.joints.push_back(makeJoint(i, type, parentToJoint, randomUnitVector(rng)));
    model.armBodies.push_back(randomBody(rng, 0.3, 8.0, 0.15, randomRotation(rng)));
  }
  model.toolInBody = Pose{randomRotation(rng), symmetricVector(rng, 0.15)};

  // Support polygon: points on a turned, offset ellipse are in strictly convex position.
  const int vertexCount = uniformInt(rng, 3, 8);
  const std::vector<double> angles = spreadAngles(rng, vertexCount, 2.0 * kPi, 0.25, true);
  const double semiX = uniform(rng, 0.4, 0.8);
  const double semiY = uniform(rng, 0.3, 0.6);
  const Eigen::Rotation2Dd turn(uniform(rng, -kPi, kPi));
  const Vec2 centre(uniform(rng, -0.1, 0.1), uniform(rng, -0.1, 0.1));
  for (double angle : angles) {
    model.polygon.push_back(centre + turn * Vec2(semiX * std::cos(angle), semiY * std::sin(angle)));
  }

  return completeModel(model);
}

namespace {

// Every pose keeps y = 0 and turns about y only; every inertia has I_xy = I_yz = 0. Fills
// `model`'s bodies and arm, and the joints' mirror signs.
void randomSymmetricArm(Rng& rng, ModelDescription& model, std::vector<double>& jointMirrorSign) {
  const Vec3 platformSize = uniformVector(rng, Vec3(0.6, 0.4, 0.2), Vec3(1.4, 1.0, 0.5));
  model.platform.mass = uniform(rng, 20.0, 150.0);
  model.platform.com =
      Vec3(uniform(rng, -0.1, 0.1), 0.0, 0.5 * platformSize.z() + uniform(rng, 0.05, 0.2));
  const Mat3 platformAxes = rotationAboutY(uniform(rng, -kPi, kPi));
  model.platform.inertiaAboutCom =
      platformAxes * boxInertia(model.platform.mass, platformSize) * platformAxes.transpose();

  model.originR = Vec3(uniform(rng, -0.3, 0.3), 0.0, uniform(rng, 0.3, 0.7));
  model.armRootRotation = rotationAboutY(uniform(rng, -kPi, kPi));
  const auto symmetricBody = [&](double massLow, double massHigh) {
    RigidBodyInertia body =
        randomBody(rng, massLow, massHigh, 0.15, rotationAboutY(uniform(rng, -kPi, kPi)));
    body.com.y() = 0.0;
    return body;
  };
  const auto symmetricPose = [&](double halfWidth) {
    return Pose{
        rotationAboutY(uniform(rng, -kPi, kPi)),
        Vec3(uniform(rng, -halfWidth, halfWidth), 0.0, uniform(rng, -halfWidth, halfWidth))};
  };
  model.armRoot = symmetricBody(1.0, 10.0);

  // Axes in the x–z plane flip the sign of a revolute joint and keep a prismatic one; axes
  // along y do the opposite.
  const int jointCount = uniformInt(rng, 3, 7);
  for (int i = 0; i < jointCount; ++i) {
    const JointType type = chance(rng, 0.75) ? JointType::Revolute : JointType::Prismatic;
    const bool alongY = chance(rng, 0.3);
    const double inPlane = uniform(rng, -kPi, kPi);
    const Vec3 axis = alongY ? Vec3(0.0, chance(rng, 0.5) ? 1.0 : -1.0, 0.0)
                             : Vec3(std::cos(inPlane), 0.0, std::sin(inPlane));
    model.joints.push_back(makeJoint(i, type, symmetricPose(0.3), axis));
    model.armBodies.push_back(symmetricBody(0.3, 8.0));
    const bool keepsSign = (type == JointType::Revolute) == alongY;
    jointMirrorSign.push_back(keepsSign ? 1.0 : -1.0);
  }
  model.toolInBody = symmetricPose(0.15);
}

// A polygon on an ellipse centred on the x axis: optional vertices at angles 0 and π, and
// upper vertices mirrored below, in counterclockwise order.
std::vector<Vec2> randomSymmetricPolygon(Rng& rng) {
  int upperCount = 0;
  bool atZero = false;
  bool atPi = false;
  do {
    upperCount = uniformInt(rng, 1, 3);
    atZero = chance(rng, 0.5);
    atPi = chance(rng, 0.5);
  } while (2 * upperCount + int(atZero) + int(atPi) < 3);
  const std::vector<double> upper = spreadAngles(rng, upperCount, kPi, 0.25, false);
  const double semiX = uniform(rng, 0.4, 0.8);
  const double semiY = uniform(rng, 0.3, 0.6);
  const double centreX = uniform(rng, -0.1, 0.1);
  const auto onEllipse = [&](double angle) {
    return Vec2(centreX + semiX * std::cos(angle), semiY * std::sin(angle));
  };
  std::vector<Vec2> polygon;
  if (atZero) polygon.push_back(Vec2(centreX + semiX, 0.0));
  for (double angle : upper) polygon.push_back(onEllipse(angle));
  if (atPi) polygon.push_back(Vec2(centreX - semiX, 0.0));
  for (auto angle = upper.rbegin(); angle != upper.rend(); ++angle) {
    const Vec2 above = onEllipse(*angle);
    polygon.push_back(Vec2(above.x(), -above.y()));
  }
  return polygon;
}

}  // namespace

SymmetricModel randomSymmetricModel(Rng& rng) {
  ModelDescription model;
  std::vector<double> jointMirrorSign;
  randomSymmetricArm(rng, model, jointMirrorSign);
  model.polygon = randomSymmetricPolygon(rng);

  // Vertex j mirrors onto the vertex with the same x and opposite y; the mirror of axis
  // i (vertex i → i+1) runs from mirror(i+1) to mirror(i), which is axis mirror(i+1).
  const int n = static_cast<int>(model.polygon.size());
  std::vector<int> mirroredVertex;
  for (int j = 0; j < n; ++j) {
    int match = 0;
    for (int k = 0; k < n; ++k) {
      const Vec2 mirrored(model.polygon[j].x(), -model.polygon[j].y());
      if ((model.polygon[k] - mirrored).norm() < (model.polygon[match] - mirrored).norm()) {
        match = k;
      }
    }
    mirroredVertex.push_back(match);
  }
  std::vector<int> mirroredAxis;
  for (int i = 0; i < n; ++i) mirroredAxis.push_back(mirroredVertex[(i + 1) % n]);
  return {completeModel(model), jointMirrorSign, mirroredAxis, mirroredVertex};
}

State mirroredState(const SymmetricModel& symmetric, const State& state) {
  const Eigen::VectorXd sign = Eigen::Map<const Eigen::VectorXd>(
      symmetric.jointMirrorSign.data(),
      static_cast<Eigen::Index>(symmetric.jointMirrorSign.size()));
  const Vec3 reflect(1.0, -1.0, 1.0);  // a polar vector's components under y → −y
  State mirrored = state;
  mirrored.q = sign.cwiseProduct(state.q);
  mirrored.qd = sign.cwiseProduct(state.qd);
  mirrored.qdd = sign.cwiseProduct(state.qdd);
  // [v_x, v_y, ω_z]: v_y is polar, ω_z axial (it keeps its sign along the unchanged z).
  const Vec3 platformReflect(1.0, -1.0, -1.0);
  mirrored.platform.velocity = platformReflect.cwiseProduct(state.platform.velocity);
  mirrored.platform.acceleration = platformReflect.cwiseProduct(state.platform.acceleration);
  mirrored.heading = -state.heading;
  mirrored.payload.com = reflect.cwiseProduct(state.payload.com);
  // A force is polar; a moment is axial (−reflect), in the mirrored tool frame.
  mirrored.toolWrench.head<3>() = reflect.cwiseProduct(state.toolWrench.head<3>());
  mirrored.toolWrench.tail<3>() = -reflect.cwiseProduct(state.toolWrench.tail<3>());
  return mirrored;
}

Eigen::VectorXd randomConfiguration(const Model& model, Rng& rng) {
  Eigen::VectorXd q(model.jointCount());
  for (int i = 0; i < model.jointCount(); ++i) {
    const ArmJoint& joint = model.joints()[i];
    const double open = joint.type == JointType::Revolute ? 3.0 : 0.25;
    const double low = std::isfinite(joint.lowerLimit) ? joint.lowerLimit : -open;
    const double high = std::isfinite(joint.upperLimit) ? joint.upperLimit : open;
    q[i] = uniform(rng, low, high);
  }
  return q;
}

State randomStateAtRest(const Model& model, Rng& rng) {
  State state = makeState(model);
  state.q = randomConfiguration(model, rng);
  state.payload = {uniform(rng, 0.0, 5.0), symmetricVector(rng, 0.1)};
  for (Payload& payload : state.otherPayloads)
    payload = {uniform(rng, 0.0, 5.0), symmetricVector(rng, 0.1)};
  return state;
}

State randomStateAtRestOnASlope(const Model& model, Rng& rng) {
  State state = randomStateAtRest(model, rng);
  state.slope = uniform(rng, -0.4, 0.4);
  state.heading = uniform(rng, -std::numbers::pi, std::numbers::pi);
  return state;
}

State randomMovingState(const Model& model, Rng& rng) {
  State state = randomStateAtRest(model, rng);
  for (int i = 0; i < model.jointCount(); ++i) {
    const bool revolute = model.joints()[i].type == JointType::Revolute;
    state.qd[i] = revolute ? uniform(rng, -2.0, 2.0) : uniform(rng, -0.3, 0.3);
    state.qdd[i] = revolute ? uniform(rng, -4.0, 4.0) : uniform(rng, -0.5, 0.5);
  }
  state.platform.velocity = uniformVector(rng, Vec3(-0.5, -0.5, -1.0), Vec3(0.5, 0.5, 1.0));
  state.platform.acceleration = uniformVector(rng, Vec3(-1.0, -1.0, -2.0), Vec3(1.0, 1.0, 2.0));
  state.slope = uniform(rng, -0.3, 0.3);
  state.heading = uniform(rng, -kPi, kPi);
  state.toolWrench.head<3>() = symmetricVector(rng, 30.0);
  state.toolWrench.tail<3>() = symmetricVector(rng, 5.0);
  for (Vec6& wrench : state.otherToolWrenches) {
    wrench.head<3>() = symmetricVector(rng, 30.0);
    wrench.tail<3>() = symmetricVector(rng, 5.0);
  }
  return state;
}

}  // namespace tipover::test
