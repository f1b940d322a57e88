// Random models and states for the physics tests, drawn from a seeded generator so that
// every failure can be replayed. Models are described field by field (ModelDescription) and
// made into a Model.
#pragma once

#include <random>
#include <vector>

#include "tipover/core/model.hpp"
#include "tipover/core/state.hpp"

namespace tipover::test {

using Rng = std::mt19937_64;

[[nodiscard]] double uniform(Rng& rng, double low, double high);

// Inertia about the COM of a uniform box with edge lengths `size` (x, y, z), its own axes.
[[nodiscard]] Mat3 boxInertia(double mass, const Vec3& size);

// A random serial arm of 3–7 revolute/prismatic joints on a random platform, with a random
// convex counterclockwise support polygon of 3–8 vertices (one wheel contact per vertex, in
// polygon order).
[[nodiscard]] Model randomModel(Rng& rng);

// A random model symmetric about the x–z plane of M. Mirroring (y → −y) maps a
// configuration q to jointMirrorSign ∘ q and axis i onto axis mirroredAxis[i]; vertex j of
// the polygon (and wheel j) onto mirroredVertex[j].
struct SymmetricModel {
  Model model;
  std::vector<double> jointMirrorSign;
  std::vector<int> mirroredAxis;
  std::vector<int> mirroredVertex;
};
[[nodiscard]] SymmetricModel randomSymmetricModel(Rng& rng);

// The mirror image of `state` for a symmetric model: joints by jointMirrorSign, platform
// motion, heading, payload and tool wrench reflected through the x–z plane.
[[nodiscard]] State mirroredState(const SymmetricModel& symmetric, const State& state);

// A random configuration (inside the joint limits) and payload, at rest on flat ground with
// no tool wrench.
[[nodiscard]] State randomStateAtRest(const Model& model, Rng& rng);
// As randomStateAtRest, on a slope of ±0.4 rad at a random heading.
[[nodiscard]] State randomStateAtRestOnASlope(const Model& model, Rng& rng);

// A random configuration, joint rates and accelerations, a moving, turning platform, a
// random slope and heading, payload and tool wrench.
[[nodiscard]] State randomMovingState(const Model& model, Rng& rng);

// A configuration drawn inside the joint limits (±3 rad or ±0.25 m where a limit is open).
[[nodiscard]] Eigen::VectorXd randomConfiguration(const Model& model, Rng& rng);

}  // namespace tipover::test
