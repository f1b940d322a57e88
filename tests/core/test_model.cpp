// The model is made once from a checked description; its parameters travel beside it. A bad
// description or bad parameters are refused with a kind and the offending element; entry
// points refuse a state or a workspace of another size; changing a parameter changes the
// verdict and the suggestion, with the model untouched.
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>

#include "support/paper_robot.hpp"
#include "support/random_model.hpp"
#include "tipover/core/avoidance.hpp"
#include "tipover/core/errors.hpp"
#include "tipover/core/evaluate.hpp"
#include "tipover/core/paper_cases.hpp"
#include "tipover/core/parameters.hpp"
#include "tipover/core/simulate.hpp"

namespace tipover::test {
namespace {

// The kind and element of the DescriptionError `make` throws.
template <typename Make>
std::pair<ErrorKind, std::string> refusal(Make make) {
  try {
    make();
  } catch (const DescriptionError& error) {
    return {error.kind(), error.element()};
  }
  ADD_FAILURE() << "accepted";
  return {ErrorKind::Syntax, ""};
}

// The message of the std::invalid_argument `call` throws.
template <typename Call>
std::string invalidMessage(Call call) {
  try {
    call();
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  ADD_FAILURE() << "accepted";
  return "";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(ModelDescription, ABadDescriptionIsRefusedWithItsKindAndElement) {
  Rng rng(801);
  const ModelDescription good = randomModel(rng).description();
  using Result = std::pair<ErrorKind, std::string>;

  ModelDescription clockwise = good;
  std::reverse(clockwise.polygon.begin(), clockwise.polygon.end());
  EXPECT_EQ(refusal([&] { Model{clockwise}; }),
            Result(ErrorKind::NoSupportPolygon, "support polygon"));

  ModelDescription twoVertices = good;
  twoVertices.polygon.resize(2);
  EXPECT_EQ(refusal([&] { Model{twoVertices}; }),
            Result(ErrorKind::NoSupportPolygon, "support polygon"));

  ModelDescription zeroAxis = good;
  zeroAxis.joints[1].axis = Vec3::Zero();
  EXPECT_EQ(refusal([&] { Model{zeroAxis}; }), Result(ErrorKind::OutOfRange, "joint 'joint2'"));

  ModelDescription unordered = good;
  unordered.joints[0].lowerLimit = 1.0;
  unordered.joints[0].upperLimit = -1.0;
  EXPECT_EQ(refusal([&] { Model{unordered}; }), Result(ErrorKind::OutOfRange, "joint 'joint1'"));

  ModelDescription negativeMass = good;
  negativeMass.platform.mass = -1.0;
  EXPECT_EQ(refusal([&] { Model{negativeMass}; }), Result(ErrorKind::OutOfRange, "platform"));

  ModelDescription missingBody = good;
  missingBody.armBodies.pop_back();
  EXPECT_EQ(refusal([&] { Model{missingBody}; }), Result(ErrorKind::WrongType, "arm"));

  ModelDescription noArm = good;
  noArm.joints.clear();
  noArm.armBodies.clear();
  EXPECT_EQ(refusal([&] { Model{noArm}; }), Result(ErrorKind::Structure, "arm"));

  // The good one is accepted, with unit axes and the polygon's derived data.
  const Model model(good);
  for (const ArmJoint& joint : model.joints()) EXPECT_NEAR(joint.axis.norm(), 1.0, 1e-15);
  EXPECT_EQ(model.axisDirections().size(), good.polygon.size());
}

TEST(ModelParameters, BadParametersAreRefusedNamingTheKey) {
  const Model& model = test_support::paperRobot();
  using Result = std::pair<ErrorKind, std::string>;
  const auto refused = [&](auto edit) {
    Parameters parameters = test_support::paperParameters();
    edit(parameters);
    return refusal([&] { validateParameters(model, parameters); });
  };
  EXPECT_EQ(refused([](Parameters& p) { p.jointGains.resize(5); }),
            Result(ErrorKind::WrongType, "gains.joints"));
  EXPECT_EQ(refused([](Parameters& p) { p.jointGains[3] = -1.0; }),
            Result(ErrorKind::OutOfRange, "gains.joints[3]"));
  EXPECT_EQ(refused([](Parameters& p) {
              p.margins = {-600.0, -10.0};
            }),
            Result(ErrorKind::OutOfRange, "margins.tom2"));
  EXPECT_EQ(refused([](Parameters& p) { p.period = 0.0; }),
            Result(ErrorKind::OutOfRange, "time_step"));
  EXPECT_EQ(refused([](Parameters& p) { p.platformVelocityMin.x() = 1.0; }),
            Result(ErrorKind::OutOfRange, "platform_velocity_limits.min[0]"));
  EXPECT_NO_THROW(validateParameters(model, test_support::paperParameters()));
  EXPECT_NO_THROW(validateParameters(model, defaultParameters(model)));
}

TEST(EntryPoints, RefuseAStateOrWorkspaceOfAnotherSize) {
  const Model& model = test_support::paperRobot();
  const Parameters& parameters = test_support::paperParameters();
  Rng rng(802);
  const Model other = randomModel(rng);
  ASSERT_NE(other.jointCount(), model.jointCount());

  State shortQ = makeState(model);
  shortQ.q.resize(5);
  Workspace ws = makeWorkspace(model);
  EXPECT_TRUE(contains(invalidMessage([&] { evaluate(model, parameters, shortQ, ws); }),
                       "q has 5 values, the model has 6 joints"));
  State shortQdd = makeState(model);
  shortQdd.qdd.resize(7);
  EXPECT_TRUE(contains(invalidMessage([&] { evaluate(model, parameters, shortQdd, ws); }),
                       "qdd has 7 values"));
  Workspace foreign = makeWorkspace(other);
  const std::string wrongWorkspace =
      invalidMessage([&] { evaluate(model, parameters, makeState(model), foreign); });
  EXPECT_TRUE(contains(wrongWorkspace, "the workspace was made for " +
                                           std::to_string(other.jointCount()) + " joints"))
      << wrongWorkspace;
  EXPECT_TRUE(
      contains(invalidMessage([&] { computeBodyPoses(model, shortQ, ws); }), "computeBodyPoses"));

  AvoidanceWorkspace avoidance = makeAvoidanceWorkspace(model);
  EXPECT_TRUE(
      contains(invalidMessage([&] { suggestAvoidance(model, parameters, shortQ, avoidance); }),
               "q has 5 values"));
  AvoidanceWorkspace foreignAvoidance = makeAvoidanceWorkspace(other);
  EXPECT_TRUE(contains(invalidMessage([&] {
                         suggestAvoidance(model, parameters, makeState(model), foreignAvoidance);
                       }),
                       "workspace was made for"));
  Parameters fewGains = parameters;
  fewGains.jointGains.resize(2);
  EXPECT_TRUE(contains(
      invalidMessage([&] { suggestAvoidance(model, fewGains, makeState(model), avoidance); }),
      "2 joint gains, the model has 6 joints"));

  Scenario scenario = paperCase(model, parameters, 3, AvoidanceScheme::ArmAdjustment);
  scenario.initial.q.resize(4);
  EXPECT_TRUE(
      contains(invalidMessage([&] { (void)simulate(model, scenario); }), "q: has 4 values"));
  scenario = paperCase(model, parameters, 3, AvoidanceScheme::ArmAdjustment);
  scenario.parameters.jointGains.resize(4);
  EXPECT_TRUE(contains(invalidMessage([&] { (void)simulate(model, scenario); }),
                       "gains.joints: has 4 values"));
}

// Case 3 at q0: TOM_max is −413 N·m, inside the profile's band [−600, −10]: avoiding. With
// TOM_2 moved to −400 N·m the same model and state are safe; doubling k_1 doubles the first
// joint's suggested rate and leaves the others alone.
TEST(ParametersBesideTheModel, OverridingOneChangesTheVerdictNotTheModel) {
  const Model& model = test_support::paperRobot();
  const ModelDescription before = model.description();
  const Parameters& profile = test_support::paperParameters();
  const Scenario case3 = paperCase(model, profile, 3, AvoidanceScheme::ArmAdjustment);
  State state = case3.initial;
  state.platform.velocity.x() = 0.1;

  Workspace ws = makeWorkspace(model);
  EXPECT_EQ(evaluate(model, profile, state, ws).status, TipOverStatus::Avoiding);
  Parameters relaxed = profile;
  relaxed.margins.tom2 = -400.0;
  EXPECT_EQ(evaluate(model, relaxed, state, ws).status, TipOverStatus::Safe);
  EXPECT_EQ(evaluate(model, profile, state, ws).status, TipOverStatus::Avoiding);

  Parameters arm = profile;
  arm.scheme = AvoidanceScheme::ArmAdjustment;
  AvoidanceWorkspace avoidance = makeAvoidanceWorkspace(model);
  // The limited Eq. 36 step (armStep, before the check shortens it) follows the gain.
  ASSERT_EQ(suggestAvoidance(model, arm, state, avoidance).action, AvoidanceAction::AdjustArm);
  const Eigen::VectorXd base = avoidance.armStep;
  ASSERT_NE(base[0], 0.0);
  Parameters stronger = arm;
  stronger.jointGains[0] *= 2.0;
  suggestAvoidance(model, stronger, state, avoidance);
  const Eigen::VectorXd& doubled = avoidance.armStep;
  EXPECT_NEAR(doubled[0], 2.0 * base[0], 1e-12 * std::abs(base[0]));
  for (int j = 1; j < model.jointCount(); ++j) EXPECT_EQ(doubled[j], base[j]) << j;

  // The model is the same object with the same numbers throughout.
  EXPECT_EQ(&model, &test_support::paperRobot());
  EXPECT_EQ(model.description().polygon, before.polygon);
  EXPECT_EQ(model.description().platform.mass, before.platform.mass);
}

}  // namespace
}  // namespace tipover::test
