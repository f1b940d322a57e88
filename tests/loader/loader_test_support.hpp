// What the loader tests share: the test models' paths, loading, hand sums over the collapsed
// bodies, and a temporary folder.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/checks.hpp"
#include "support/random_model.hpp"
#include "support/reference.hpp"
#include "support/scratch_folder.hpp"
#include "tipover/core/evaluate.hpp"
#include "tipover/loader/loader.hpp"

namespace tipover::loader_test {

namespace fs = std::filesystem;

inline constexpr double kTight = 1e-12;
inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline const double kQuarterTurn = std::numbers::pi / 2.0;

inline std::string testModel(const std::string& relative) {
  return std::string(TIPOVER_TEST_MODELS_DIR) + "/" + relative;
}
inline std::string smallWmm() { return testModel("small_wmm/small_wmm.urdf"); }

inline LoadedRobot load(const std::string& urdf, const std::string& profile = "") {
  LoadOptions options;
  options.urdfPath = urdf;
  options.profilePath = profile;
  return loadRobot(options);
}

inline Mat3 rotZ(double angle) {
  return Eigen::AngleAxisd(angle, Vec3::UnitZ()).toRotationMatrix();
}
inline Mat3 rotY(double angle) {
  return Eigen::AngleAxisd(angle, Vec3::UnitY()).toRotationMatrix();
}

// Inertia of a point mass at offset d about the reference point (parallel-axis term).
inline Mat3 pointMassInertia(double mass, const Vec3& d) {
  return mass * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
}

// Arm body frames at q = 0 in frame M: [0] the arm root, [i] body i.
inline std::vector<Pose> armFramesInM(const Model& model) {
  std::vector<Pose> frames{{model.armRootRotation(), model.originR()}};
  for (const ArmJoint& joint : model.joints())
    frames.push_back(frames.back().compose(joint.parentToJoint));
  return frames;
}

struct MassSum {
  double mass = 0.0;
  Vec3 moment = Vec3::Zero();  // Σ m·c
  void add(double m, const Vec3& c) {
    mass += m;
    moment += m * c;
  }
  Vec3 com() const { return moment / mass; }
};

// Total mass and COM at q = 0 in frame M, from the collapsed bodies.
inline MassSum modelMassInM(const Model& model) {
  MassSum sum;
  const std::vector<Pose> frames = armFramesInM(model);
  sum.add(model.platform().mass, model.platform().com);
  sum.add(model.armRoot().mass, frames[0].apply(model.armRoot().com));
  for (std::size_t i = 0; i < model.armBodies().size(); ++i) {
    sum.add(model.armBodies()[i].mass, frames[i + 1].apply(model.armBodies()[i].com));
  }
  return sum;
}

inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

inline double twiceSignedArea(const std::vector<Vec2>& polygon) {
  double area = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[(i + 1) % polygon.size()];
    area += a.x() * b.y() - b.x() * a.y();
  }
  return area;
}

inline const LinkDescription& describedLink(const LoadedRobot& robot, const std::string& name) {
  for (const LinkDescription& link : robot.description.links) {
    if (link.name == name) return link;
  }
  throw std::runtime_error("no link " + name + " in the description");
}

// A folder of its own under the system's temporary folder, removed afterwards.
class TemporaryFolder {
 public:
  TemporaryFolder() {
    path_ = test_support::scratchFolderPath("tipover_test_loader");
    fs::create_directories(path_);
  }
  ~TemporaryFolder() { fs::remove_all(path_); }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;

  std::string write(const std::string& name, const std::string& text) const {
    const fs::path file = path_ / name;
    std::ofstream(file) << text;
    return file.string();
  }

 private:
  fs::path path_;
};

// TOM of `trials` random moving states of `model` against the independent d'Alembert sum of
// tests/support/reference, with the body motions from finite differences (as test_dynamics).
inline void expectTomEqualsTheReference(const Model& model, unsigned seed, int trials) {
  test::Rng rng(seed);
  Workspace ws = makeWorkspace(model);
  for (int trial = 0; trial < trials; ++trial) {
    const State state = test::randomMovingState(model, rng);
    const Report& report = evaluate(model, defaultParameters(model), state, ws);
    const std::vector<test::BodyMotion> motions =
        test::motionsByFiniteDifferences(model, state, 5e-4);
    const test::Wrench loads =
        test::appliedLoadsAbout(model, state, motions, test::BodySelection::All, Vec3::Zero());
    const double tolerance = 1e-9 * test::loadScale(model, state, motions);
    EXPECT_TRUE(test::allNear(test::tipOverMoments(model.polygon(), loads), report.tom, tolerance))
        << trial;
  }
}

}  // namespace tipover::loader_test
