// The model description, its parameters and the drawing from the choices the builder made;
// loadRobot, which runs it and makes the Model.
#include <algorithm>
#include <filesystem>

#include "robot_builder.hpp"

namespace tipover {

ModelError::ModelError(ErrorKind kind, std::string file, std::string element,
                       const std::string& problem)
    : std::runtime_error(file + ": " + (element.empty() ? std::string() : element + ": ") +
                         problem),
      kind_(kind),
      file_(std::move(file)),
      element_(std::move(element)) {}

namespace detail {

BuiltRobot RobotBuilder::build() {
  computeLinkPoses();
  choosePlatform();
  chooseContacts();
  chooseDrive();
  chooseArm();
  assignBodies();
  checkContactsRideOnPlatform();
  chooseTools();
  chooseFrameM();
  fillModel();
  fillParameters();
  fillDrawing();
  return std::move(result_);
}

// The frame each body's inertia and children are expressed in, as placed in the root frame.
Pose RobotBuilder::bodyFrame(int body) const {
  if (body == kPlatformBody) return linkInRoot_[platform_].compose(platformToM_);
  if (body == kArmRootBody) return linkInRoot_[armRoot_];
  return linkInRoot_[joint(treeJoint(body - 1)).child];
}

Pose RobotBuilder::inBody(int body, int linkIndex) const {
  return bodyFrame(body).inverse().compose(linkInRoot_[linkIndex]);
}

void RobotBuilder::fillModel() {
  ModelDescription& model = result_.model;
  const int n = static_cast<int>(arm_.size());
  const int tree = n + static_cast<int>(mimics_.size());
  model.name = robot_.name;
  model.platformLink = link(platform_).name;
  model.armRootLink = link(armRoot_).name;
  model.toolLink = link(tools_.front()).name;

  // Frames.
  model.platformToM = platformToM_;
  const Pose armRootInM = inBody(kPlatformBody, armRoot_);
  model.originR = armRootInM.translation;
  model.armRootRotation = armRootInM.rotation;
  model.toolBody = bodyOf_[tools_.front()] - 1;
  model.toolInBody = inBody(bodyOf_[tools_.front()], tools_.front());
  for (std::size_t t = 1; t < tools_.size(); ++t) {
    const int tool = tools_[t];
    model.otherTools.push_back({link(tool).name, bodyOf_[tool] - 1, inBody(bodyOf_[tool], tool)});
  }

  // Mass properties: each link added to the body it rides on, in that body's frame.
  model.armBodies.assign(static_cast<std::size_t>(tree), RigidBodyInertia{});
  for (int l = 0; l < linkCount(); ++l) {
    if (!link(l).hasInertial) continue;
    const int body = bodyOf_[l];
    const RigidBodyInertia inertia = link(l).inertia.expressedIn(inBody(body, l));
    RigidBodyInertia& total = body == kPlatformBody  ? model.platform
                              : body == kArmRootBody ? model.armRoot
                                                     : model.armBodies[body - 1];
    total = total.combinedWith(inertia);
  }

  // Tree joints at q = 0 in the frame of the body they hang from.
  for (int i = 0; i < n; ++i) model.joints.push_back(armJoint(i));
  for (int k = n; k < tree; ++k) {
    const MimicSource source = resolveMimic(treeJoint(k));
    model.mimics.push_back(
        {armJoint(k), armIndexOf(source.leader), source.multiplier, source.offset});
  }
  model.parents = treeParent_;
  applyProfileLimits(model);

  // Contacts in frame M.
  const Pose mInPlatform = platformToM_.inverse();
  for (const Contact& c : contacts_) {
    const Vec3 contact = mInPlatform.apply(c.point);
    model.wheels.push_back({c.link, c.radius, contact});
    if (c.onHull) {
      model.polygon.push_back(contact.head<2>());
      if (!c.name.empty()) model.contactNames.push_back(c.name);
    }
  }
  if (profile_ && profile_->payload) model.defaultPayload = *profile_->payload;
}

// The profile's margins, gains, limits and terrain over the defaults.
void RobotBuilder::fillParameters() {
  const int n = static_cast<int>(arm_.size());
  Parameters& parameters = result_.parameters;
  parameters.jointGains.assign(static_cast<std::size_t>(n), kDefaultJointGain);
  if (!profile_) return;
  if (profile_->margins) parameters.margins = *profile_->margins;
  if (profile_->jointGains) parameters.jointGains = perJoint(*profile_->jointGains, n);
  if (profile_->avoidanceJoints) {
    // The joints Eq. 36 may not move get the gain k_i = 0: their rates stay as the task
    // gives them.
    const std::vector<bool> listed = stateJointMask("avoidance_joints", *profile_->avoidanceJoints);
    for (std::size_t i = 0; i < listed.size(); ++i)
      if (!listed[i]) parameters.jointGains[i] = 0.0;
  }
  if (profile_->ikJoints) parameters.ikJoints = stateJointMask("ik_joints", *profile_->ikJoints);
  if (profile_->platformGains) parameters.platformGains = *profile_->platformGains;
  if (profile_->platformVelocityLimits) {
    parameters.platformVelocityMin = profile_->platformVelocityLimits->first;
    parameters.platformVelocityMax = profile_->platformVelocityLimits->second;
  }
  if (profile_->platformAccelerationLimits)
    parameters.platformAccelerationLimit = *profile_->platformAccelerationLimits;
  if (profile_->platformJerkLimits) parameters.platformJerkLimit = *profile_->platformJerkLimits;
  if (profile_->jointAccelerationLimit)
    parameters.avoidanceAccelerationLimit = *profile_->jointAccelerationLimit;
  if (profile_->terrain) parameters.terrain = *profile_->terrain;
}

// The state joints a profile's list names (avoidance_joints, ik_joints), one flag per state
// joint; a wheel, a mimic or another joint off the state is refused, naming the key.
std::vector<bool> RobotBuilder::stateJointMask(const std::string& key,
                                               const std::vector<std::string>& names) const {
  std::vector<bool> listed(arm_.size(), false);
  for (std::size_t i = 0; i < names.size(); ++i) {
    const int j = robot_.jointIndex.at(names[i]);
    const int k = armIndexOf(j);
    if (k >= 0) {
      listed[static_cast<std::size_t>(k)] = true;
      continue;
    }
    const std::string element = key + "[" + std::to_string(i) + "]";
    const std::string name = "joint " + inQuotes(names[i]);
    if (joint(j).mimic)
      failInProfile(ErrorKind::Structure, element,
                    name + " is a mimic joint: it follows its leader");
    const bool wheel = rollsOnPlatform(j) || std::find(wheelLinks_.begin(), wheelLinks_.end(),
                                                       joint(j).child) != wheelLinks_.end();
    failInProfile(ErrorKind::Structure, element,
                  name + (wheel ? " is a wheel, no state joint" : " is no state joint"));
  }
  return listed;
}

ModelError RobotBuilder::refused(const DescriptionError& error) const {
  if (error.kind() == ErrorKind::NoSupportPolygon) {
    return ModelError(error.kind(), polygonFile_, polygonElement_, error.what());
  }
  return ModelError(error.kind(), profile_ ? profileFile() : urdfFile(), "model", error.what());
}

ArmJoint RobotBuilder::armJoint(int i) const {
  const UrdfJoint& source = joint(treeJoint(i));
  const std::string element = "joint " + inQuotes(source.name);
  ArmJoint result;
  result.name = source.name;
  result.type =
      source.kind == UrdfJointKind::Prismatic ? JointType::Prismatic : JointType::Revolute;
  result.parentToJoint = inBody(treeParent_[static_cast<std::size_t>(i)] + 1, source.child);
  if (source.axis.norm() < 1e-9)
    throw ModelError(ErrorKind::OutOfRange, urdfFile(), element, "<axis> has zero length");
  result.axis = source.axis.normalized();
  if (source.kind != UrdfJointKind::Continuous && source.hasLimits) {
    if (source.lower > source.upper)
      throw ModelError(ErrorKind::OutOfRange, urdfFile(), element, "<limit> lower is above upper");
    result.lowerLimit = source.lower;
    result.upperLimit = source.upper;
  }
  if (source.velocity > 0.0) result.velocityLimit = source.velocity;
  if (source.effort > 0.0) result.effortLimit = source.effort;
  return result;
}

void RobotBuilder::applyProfileLimits(ModelDescription& model) {
  if (!profile_) return;
  const std::size_t n = model.joints.size();
  if (profile_->jointLimits) {
    if (profile_->jointLimits->size() != n) {
      failInProfile(ErrorKind::WrongType, "joint_limits",
                    std::to_string(profile_->jointLimits->size()) + " entries for " +
                        std::to_string(n) + " arm joints");
    }
    for (std::size_t i = 0; i < n; ++i) {
      model.joints[i].lowerLimit = (*profile_->jointLimits)[i].first;
      model.joints[i].upperLimit = (*profile_->jointLimits)[i].second;
    }
  }
  if (profile_->jointRateLimits) {
    const std::vector<double> rates = perJoint(*profile_->jointRateLimits, static_cast<int>(n));
    for (std::size_t i = 0; i < n; ++i) model.joints[i].velocityLimit = rates[i];
  }
}

std::vector<double> RobotBuilder::perJoint(const PerJointValues& values, int n) const {
  if (values.single) return std::vector<double>(n, values.values.front());
  if (static_cast<int>(values.values.size()) != n) {
    failInProfile(
        ErrorKind::WrongType, values.key,
        std::to_string(values.values.size()) + " values for " + std::to_string(n) + " arm joints");
  }
  return values.values;
}

void RobotBuilder::fillDrawing() {
  for (int l = 0; l < linkCount(); ++l) {
    const int body = bodyOf_[l];
    result_.drawing.links.push_back({link(l).name, body, inBody(body, l), link(l).visuals});
  }
}

namespace {

// The profile to use: the one asked for, else <stem>.profile.json beside the URDF if present.
std::string profilePathFor(const LoadOptions& options) {
  if (!options.profilePath.empty()) return options.profilePath;
  const std::filesystem::path urdf(options.urdfPath);
  const std::filesystem::path beside =
      urdf.parent_path() / (urdf.stem().string() + ".profile.json");
  std::error_code error;
  return std::filesystem::is_regular_file(beside, error) ? beside.string() : std::string();
}

}  // namespace
}  // namespace detail

LoadedRobot detail::buildRobot(UrdfRobot robot, std::optional<Profile> profile,
                               std::vector<LoadWarning> warnings, const std::string& urdfPath,
                               std::string profilePath) {
  RobotBuilder builder(std::move(robot), std::move(profile), warnings);
  BuiltRobot built = builder.build();
  try {
    LoadedRobot result{Model(std::move(built.model))};
    validateParameters(result.model, built.parameters);
    result.parameters = std::move(built.parameters);
    result.description = std::move(built.drawing);
    result.warnings = std::move(warnings);
    result.detected = std::move(built.detected);
    result.urdfPath = urdfPath;
    result.profilePath = std::move(profilePath);
    return result;
  } catch (const DescriptionError& error) {
    throw builder.refused(error);
  }
}

LoadedRobot loadRobot(const LoadOptions& options) {
  std::vector<LoadWarning> warnings;
  detail::UrdfRobot robot = detail::readUrdf(options, warnings);
  std::string profilePath = detail::profilePathFor(options);
  std::optional<detail::Profile> profile;
  if (!profilePath.empty()) profile = detail::readProfile(profilePath, robot);
  std::optional<BasePlateRequest> plate = options.basePlate;
  if (!plate && profile) plate = profile->basePlate;
  const std::string onPlate = plate ? detail::standOnPlate(robot, profile, *plate) : std::string();
  LoadedRobot result = detail::buildRobot(std::move(robot), std::move(profile), std::move(warnings),
                                          options.urdfPath, std::move(profilePath));
  if (!onPlate.empty()) result.detected.insert(result.detected.begin(), onPlate);
  return result;
}

}  // namespace tipover
