// The loop of the physics tests: random cases from a seeded generator, each traced with its
// number so that a failure can be replayed, and the usual case of each kind (a random model,
// a state drawn for it, its evaluation; a moving one with the reference's body motions).
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "support/random_model.hpp"
#include "support/reference.hpp"
#include "tipover/core/evaluate.hpp"
#include "tipover/core/parameters.hpp"

namespace tipover::test {

// Calls check(rng) `count` times with one generator seeded with `seed`.
template <typename Check>
void forEachRandomCase(std::uint64_t seed, int count, Check&& check) {
  Rng rng(seed);
  for (int c = 0; c < count; ++c) {
    SCOPED_TRACE("case " + std::to_string(c));
    check(rng);
  }
}

// A random model, a state drawn for it by `drawState`, and the workspace that evaluated it
// with the model's default parameters (workspace.report).
struct EvaluatedCase {
  Model model;
  State state;
  Workspace workspace;
};
using StateDraw = State (*)(const Model&, Rng&);
[[nodiscard]] inline EvaluatedCase evaluatedCase(Rng& rng, StateDraw drawState) {
  Model model = randomModel(rng);
  State state = drawState(model, rng);
  Workspace workspace = makeWorkspace(model);
  evaluate(model, defaultParameters(model), state, workspace);
  return {std::move(model), std::move(state), std::move(workspace)};
}

// A random model in a random moving state (randomMovingState), evaluated, with every body's
// motion by the reference's finite differences (step in s) and loadScale for tolerances.
struct MovingCase {
  EvaluatedCase evaluated;
  std::vector<BodyMotion> motions;
  double scale = 1.0;

  [[nodiscard]] const Model& model() const { return evaluated.model; }
  [[nodiscard]] const State& state() const { return evaluated.state; }
  [[nodiscard]] const Report& report() const { return evaluated.workspace.report; }
};
[[nodiscard]] inline MovingCase randomMovingCase(Rng& rng, double step) {
  EvaluatedCase evaluated = evaluatedCase(rng, randomMovingState);
  std::vector<BodyMotion> motions =
      motionsByFiniteDifferences(evaluated.model, evaluated.state, step);
  const double scale = loadScale(evaluated.model, evaluated.state, motions);
  return {std::move(evaluated), std::move(motions), scale};
}

}  // namespace tipover::test
