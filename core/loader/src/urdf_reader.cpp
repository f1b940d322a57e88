// The URDF through urdfdom, turned into plain data. TinyXML (urdfdom's own parser) is used
// first, for a malformed file's line number and for the document order urdfdom forgets.
#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <mutex>
#include <set>
#include <sstream>

#include "loader_internal.hpp"
#include "tipover/core/input_limits.hpp"

namespace tipover::detail {
namespace {

// A wheel's radius or a sphere's must be positive; below a micrometre is taken as a typo.
constexpr double kSmallestLength = 1e-6;

// Collects what urdfdom reports through console_bridge instead of printing it.
class CapturedConsole : public console_bridge::OutputHandler {
 public:
  CapturedConsole() { console_bridge::useOutputHandler(this); }
  ~CapturedConsole() override { console_bridge::restorePreviousOutputHandler(); }
  CapturedConsole(const CapturedConsole&) = delete;
  CapturedConsole& operator=(const CapturedConsole&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
      errors.push_back(text);
    } else if (level == console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      warnings.push_back(text);
    }
  }

  std::vector<std::string> errors;
  std::vector<std::string> warnings;
};

// console_bridge has one global handler.
std::mutex& consoleMutex() {
  static std::mutex mutex;
  return mutex;
}

// urdfdom's messages, each cut after its first sentence (the rest is advice about ROS).
std::string joined(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) {
    if (!text.empty()) text += "; ";
    text +=
        line.substr(0, line.find(". ") == std::string::npos ? line.size() : line.find(". ") + 1);
  }
  return text;
}

std::string readText(const std::string& path) {
  if (std::filesystem::is_directory(path))
    throw ModelError(ErrorKind::Unreadable, path, "", "is a folder, not a URDF file");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw ModelError(ErrorKind::Unreadable, path, "",
                     std::string("cannot open the file: ") + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Names of the <robot>'s direct children called `tag`, in document order.
std::vector<std::string> namesInOrder(const TiXmlElement& robot, const char* tag) {
  std::vector<std::string> names;
  for (const TiXmlElement* e = robot.FirstChildElement(tag); e != nullptr;
       e = e->NextSiblingElement(tag)) {
    if (const char* name = e->Attribute("name")) names.emplace_back(name);
  }
  return names;
}

Pose toPose(const urdf::Pose& p, const std::string& file, const std::string& element) {
  double x = 0, y = 0, z = 0, w = 1;
  p.rotation.getQuaternion(x, y, z, w);
  checkWithin(file, element, "<origin>", {p.position.x, p.position.y, p.position.z},
              -limits::kLength, limits::kLength);
  checkWithin(file, element, "<origin> rotation", {x, y, z, w}, -1.0, 1.0);
  Pose pose;
  pose.rotation = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  pose.translation = Vec3(p.position.x, p.position.y, p.position.z);
  return pose;
}

// Warns about an inertia no rigid body can have: principal moments must be positive and each
// at most the sum of the other two.
void checkInertia(const UrdfLink& link, const std::string& file,
                  std::vector<LoadWarning>& warnings) {
  if (link.inertia.mass <= 0.0) return;
  const Eigen::SelfAdjointEigenSolver<Mat3> solver(link.inertia.inertiaAboutCom);
  const Vec3& moments = solver.eigenvalues();
  const double tolerance = 1e-9 * moments.cwiseAbs().sum();
  const std::string element = "link '" + link.name + "'";
  if (moments.minCoeff() <= 0.0) {
    warnings.push_back({file, element,
                        "inertia is not positive-definite (principal moments " +
                            std::to_string(moments(0)) + ", " + std::to_string(moments(1)) + ", " +
                            std::to_string(moments(2)) + " kg·m²)"});
  } else if (moments(0) + moments(1) < moments(2) - tolerance) {
    warnings.push_back({file, element,
                        "inertia breaks the triangle inequality (principal moments " +
                            std::to_string(moments(0)) + ", " + std::to_string(moments(1)) + ", " +
                            std::to_string(moments(2)) + " kg·m²)"});
  }
}

// One <visual> or <collision> geometry, placed in the link frame.
VisualGeometry toShape(const urdf::Geometry& geometry, const urdf::Pose& origin,
                       const std::string& file, const std::string& element) {
  VisualGeometry shape;
  shape.origin = toPose(origin, file, element);
  if (const auto* mesh = dynamic_cast<const urdf::Mesh*>(&geometry)) {
    shape.kind = VisualGeometry::Kind::Mesh;
    shape.meshUri = mesh->filename;
    shape.meshScale = Vec3(mesh->scale.x, mesh->scale.y, mesh->scale.z);
  } else if (const auto* box = dynamic_cast<const urdf::Box*>(&geometry)) {
    shape.kind = VisualGeometry::Kind::Box;
    shape.size = Vec3(box->dim.x, box->dim.y, box->dim.z);
  } else if (const auto* cylinder = dynamic_cast<const urdf::Cylinder*>(&geometry)) {
    shape.kind = VisualGeometry::Kind::Cylinder;
    shape.radius = cylinder->radius;
    shape.length = cylinder->length;
  } else if (const auto* sphere = dynamic_cast<const urdf::Sphere*>(&geometry)) {
    shape.kind = VisualGeometry::Kind::Sphere;
    shape.radius = sphere->radius;
  }
  checkWithin(file, element, "size", {shape.size.x(), shape.size.y(), shape.size.z()}, 0.0,
              limits::kLength);
  checkWithin(file, element, "length", {shape.length}, 0.0, limits::kLength);
  checkWithin(file, element, "scale",
              {shape.meshScale.x(), shape.meshScale.y(), shape.meshScale.z()}, -limits::kLength,
              limits::kLength);
  const bool round =
      shape.kind == VisualGeometry::Kind::Cylinder || shape.kind == VisualGeometry::Kind::Sphere;
  checkWithin(file, element, "radius", {shape.radius}, round ? kSmallestLength : 0.0,
              limits::kLength);
  return shape;
}

// The robot needs mass to stand: a total of 0 kg gives a TOM of 0 for every state.
void requirePositiveMass(const UrdfRobot& robot) {
  double total = 0.0;
  for (const UrdfLink& link : robot.links) total += link.inertia.mass;
  if (!(total > 0.0))
    throw ModelError(ErrorKind::OutOfRange, robot.file, "<robot>",
                     "total mass is 0 kg: no link has an <inertial> mass");
}

UrdfLink toLink(const urdf::Link& source, const urdf::ModelInterface& model,
                const std::string& file) {
  UrdfLink link;
  link.name = source.name;
  const std::string element = "link '" + source.name + "'";

  // Mass properties: the inertia tensor is given in the inertial frame placed by <origin>.
  if (const auto& inertial = source.inertial) {
    if (inertial->mass < 0.0) {
      throw ModelError(ErrorKind::OutOfRange, file, element,
                       "<inertial> mass is negative (" + std::to_string(inertial->mass) + " kg)");
    }
    checkWithin(file, element, "<inertial> mass", {inertial->mass}, 0.0, limits::kMass);
    checkWithin(
        file, element, "<inertia>",
        {inertial->ixx, inertial->ixy, inertial->ixz, inertial->iyy, inertial->iyz, inertial->izz},
        -limits::kInertia, limits::kInertia);
    RigidBodyInertia principal;
    principal.mass = inertial->mass;
    principal.inertiaAboutCom << inertial->ixx, inertial->ixy, inertial->ixz,  //
        inertial->ixy, inertial->iyy, inertial->iyz,                           //
        inertial->ixz, inertial->iyz, inertial->izz;
    link.hasInertial = true;
    link.inertia = principal.expressedIn(toPose(inertial->origin, file, element + ": <inertial>"));
  }

  // Visual shapes, with the named materials of the robot resolved; collision shapes.
  for (const auto& visual : source.visual_array) {
    if (!visual || !visual->geometry) continue;
    VisualGeometry shape = toShape(*visual->geometry, visual->origin, file, element + ": <visual>");
    urdf::MaterialConstSharedPtr material = visual->material;
    if (!visual->material_name.empty()) {
      if (auto named = model.getMaterial(visual->material_name)) material = named;
    }
    const bool onlyTexture = material && !material->texture_filename.empty() &&
                             material->color.r == 0.0f && material->color.g == 0.0f &&
                             material->color.b == 0.0f;
    if (material && !onlyTexture) {
      shape.rgba = Eigen::Vector4d(material->color.r, material->color.g, material->color.b,
                                   material->color.a);
    }
    link.visuals.push_back(shape);
  }
  for (const auto& collision : source.collision_array) {
    if (!collision || !collision->geometry) continue;
    link.collisions.push_back(
        toShape(*collision->geometry, collision->origin, file, element + ": <collision>"));
  }

  // The radius a wheel touches the ground with: its first cylinder or sphere.
  auto roundRadius = [](const urdf::GeometrySharedPtr& geometry) -> std::optional<double> {
    if (const auto* cylinder = dynamic_cast<const urdf::Cylinder*>(geometry.get()))
      return cylinder->radius;
    if (const auto* sphere = dynamic_cast<const urdf::Sphere*>(geometry.get()))
      return sphere->radius;
    return std::nullopt;
  };
  for (const auto& visual : source.visual_array) {
    if (visual && !link.roundRadius) link.roundRadius = roundRadius(visual->geometry);
  }
  for (const auto& collision : source.collision_array) {
    if (collision && !link.roundRadius) link.roundRadius = roundRadius(collision->geometry);
  }
  return link;
}

UrdfJoint toJoint(const urdf::Joint& source, const UrdfRobot& robot, const std::string& file) {
  UrdfJoint joint;
  joint.name = source.name;
  const std::string element = "joint '" + source.name + "'";
  switch (source.type) {
    case urdf::Joint::REVOLUTE:
      joint.kind = UrdfJointKind::Revolute;
      break;
    case urdf::Joint::CONTINUOUS:
      joint.kind = UrdfJointKind::Continuous;
      break;
    case urdf::Joint::PRISMATIC:
      joint.kind = UrdfJointKind::Prismatic;
      break;
    case urdf::Joint::FIXED:
      joint.kind = UrdfJointKind::Fixed;
      break;
    case urdf::Joint::FLOATING:
      joint.kind = UrdfJointKind::Floating;
      break;
    case urdf::Joint::PLANAR:
      joint.kind = UrdfJointKind::Planar;
      break;
    default:
      throw ModelError(ErrorKind::UnsupportedJoint, file, element, "unknown joint type");
  }
  joint.parent = robot.linkIndex.at(source.parent_link_name);
  joint.child = robot.linkIndex.at(source.child_link_name);
  joint.origin = toPose(source.parent_to_joint_origin_transform, file, element);
  joint.axis = Vec3(source.axis.x, source.axis.y, source.axis.z);
  checkWithin(file, element, "<axis>", {joint.axis.x(), joint.axis.y(), joint.axis.z()}, -1e3, 1e3);
  if (const auto& limit = source.limits) {
    joint.hasLimits = true;
    joint.lower = limit->lower;
    joint.upper = limit->upper;
    joint.velocity = limit->velocity;
    joint.effort = limit->effort;
    constexpr double kMax = limits::kJointValue;
    checkWithin(file, element, "<limit> lower/upper", {joint.lower, joint.upper}, -kMax, kMax);
    checkWithin(file, element, "<limit> velocity", {joint.velocity}, 0.0, kMax);
    checkWithin(file, element, "<limit> effort", {joint.effort}, 0.0, kMax);
  }
  if (const auto& mimic = source.mimic) {
    checkWithin(file, element, "<mimic> multiplier/offset", {mimic->multiplier, mimic->offset},
                -limits::kJointValue, limits::kJointValue);
    joint.mimic = UrdfMimic{mimic->joint_name, mimic->multiplier, mimic->offset};
  }
  return joint;
}

// Mesh files: a package:// path leaving its package is refused; a missing file is drawn as
// nothing, reported once.
void resolveMeshes(UrdfRobot& robot, const LoadOptions& options,
                   std::vector<LoadWarning>& warnings) {
  std::set<std::string> reported;
  for (UrdfLink& link : robot.links) {
    for (auto* shapes : {&link.visuals, &link.collisions})
      for (VisualGeometry& shape : *shapes) {
        if (shape.kind != VisualGeometry::Kind::Mesh) continue;
        if (const std::string problem = packageUriProblem(shape.meshUri); !problem.empty())
          throw ModelError(ErrorKind::OutOfRange, robot.file, "link '" + link.name + "'",
                           "mesh '" + shape.meshUri + "' " + problem);
        shape.meshPath = resolveMeshPath(shape.meshUri, robot.file, options.packagePaths);
        if (shape.meshPath.empty() && reported.insert(shape.meshUri).second) {
          warnings.push_back(
              {robot.file, "link '" + link.name + "'", "mesh '" + shape.meshUri + "' not found"});
        }
      }
  }
}

// The text as well-formed XML with a <robot> root.
void parseXml(const std::string& text, const std::string& file, TiXmlDocument& document) {
  document.Parse(text.c_str());
  if (document.Error()) {
    throw ModelError(ErrorKind::Syntax, file,
                     "line " + std::to_string(document.ErrorRow()) + ", column " +
                         std::to_string(document.ErrorCol()),
                     std::string("malformed XML: ") + document.ErrorDesc());
  }
  const TiXmlElement* robotElement = document.RootElement();
  if (robotElement == nullptr || robotElement->ValueStr() != "robot") {
    throw ModelError(ErrorKind::Syntax, file,
                     robotElement ? "<" + robotElement->ValueStr() + ">" : "",
                     "the root element is not <robot>");
  }
}

// The robot through urdfdom, its console output captured: what urdfdom logs as an error is ours.
urdf::ModelInterfaceSharedPtr parseWithUrdfdom(const std::string& text, const std::string& file,
                                               std::vector<LoadWarning>& warnings) {
  urdf::ModelInterfaceSharedPtr model;
  const std::lock_guard<std::mutex> lock(consoleMutex());
  CapturedConsole console;
  try {
    model = urdf::parseURDF(text);
  } catch (const std::exception& e) {
    console.errors.emplace_back(e.what());
  }
  if (!model || !console.errors.empty()) {
    throw ModelError(
        ErrorKind::Syntax, file, "<robot>",
        console.errors.empty() ? "urdfdom cannot read the robot" : joined(console.errors));
  }
  for (const std::string& warning : console.warnings)
    warnings.push_back({file, "<robot>", warning});
  return model;
}

// Links and joints in document order.
UrdfRobot collectLinksAndJoints(const urdf::ModelInterface& model, const TiXmlElement& robotElement,
                                const std::string& file, std::vector<LoadWarning>& warnings) {
  UrdfRobot robot;
  robot.file = file;
  robot.name = model.getName();
  for (const std::string& name : namesInOrder(robotElement, "link")) {
    const auto link = model.getLink(name);
    if (!link || robot.linkIndex.count(name) != 0) continue;
    robot.linkIndex[name] = static_cast<int>(robot.links.size());
    robot.links.push_back(toLink(*link, model, file));
    checkInertia(robot.links.back(), file, warnings);
  }
  for (const std::string& name : namesInOrder(robotElement, "joint")) {
    const auto joint = model.getJoint(name);
    if (!joint || robot.jointIndex.count(name) != 0) continue;
    const int index = static_cast<int>(robot.joints.size());
    robot.jointIndex[name] = index;
    robot.joints.push_back(toJoint(*joint, robot, file));
    robot.links[robot.joints.back().child].parentJoint = index;
    robot.links[robot.joints.back().parent].childJoints.push_back(index);
  }
  robot.root = robot.linkIndex.at(model.getRoot()->name);
  return robot;
}

}  // namespace

UrdfRobot readUrdf(const LoadOptions& options, std::vector<LoadWarning>& warnings) {
  const std::string& file = options.urdfPath;
  if (file.empty()) throw ModelError(ErrorKind::Unreadable, "(no file)", "", "no URDF file given");
  const std::string text = readText(file);
  checkUrdfText(text, file);
  TiXmlDocument document;
  parseXml(text, file, document);
  checkUrdfTree(*document.RootElement(), file);
  const urdf::ModelInterfaceSharedPtr model = parseWithUrdfdom(text, file, warnings);
  UrdfRobot robot = collectLinksAndJoints(*model, *document.RootElement(), file, warnings);
  requirePositiveMass(robot);
  resolveMeshes(robot, options, warnings);
  return robot;
}

}  // namespace tipover::detail
