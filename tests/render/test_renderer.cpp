// The 3D renderer drawn off screen through OSMesa (no display, no Qt): the paper robot from
// above, with checks by pixel colour that the robot and the support polygon land where the
// model puts them and that an axis changes colour when its TOM crosses TOM_2.
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <vector>

#include "tipover/core/evaluate.hpp"
#include "tipover/io/json_io.hpp"
#include "tipover/loader/loader.hpp"
#include "tipover/render/mesh_library.hpp"
#include "tipover/render/scene_renderer.hpp"
#include "tipover/scene/camera.hpp"
#include "tipover/scene/scene.hpp"

namespace tipover::studio {
namespace {

constexpr int kSize = 480;
constexpr double kPi = 3.14159265358979323846;

// An OSMesa RGBA context with a depth buffer, current for the test's lifetime.
class OffscreenContext {
 public:
  OffscreenContext() : pixels_(static_cast<size_t>(kSize) * kSize * 4) {
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              24,
                              OSMESA_PROFILE,
                              OSMESA_COMPAT_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              2,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              1,
                              0};
    context_ = OSMesaCreateContextAttribs(attributes, nullptr);
    if (context_ != nullptr)
      OSMesaMakeCurrent(context_, pixels_.data(), GL_UNSIGNED_BYTE, kSize, kSize);
  }
  ~OffscreenContext() {
    if (context_ != nullptr) OSMesaDestroyContext(context_);
  }
  [[nodiscard]] bool valid() const { return context_ != nullptr; }

  static void* resolve(const char* name) {
    return reinterpret_cast<void*>(OSMesaGetProcAddress(name));
  }

  void finish() const { reinterpret_cast<void (*)()>(resolve("glFinish"))(); }

  // Colour (0..1) at a pixel given with its origin top left, as Camera::project returns it.
  [[nodiscard]] Eigen::Vector3f colorAt(const Eigen::Vector2f& at) const {
    const int x = static_cast<int>(std::lround(at.x()));
    const int row = kSize - 1 - static_cast<int>(std::lround(at.y()));  // OSMesa rows go up
    const unsigned char* p = &pixels_[(static_cast<size_t>(row) * kSize + x) * 4];
    return Eigen::Vector3f(p[0], p[1], p[2]) / 255.0f;
  }

  // With TIPOVER_TEST_IMAGE_DIR set, writes the image there as a PPM for a person to look at.
  void saveForInspection(const std::string& name) const {
    const char* dir = std::getenv("TIPOVER_TEST_IMAGE_DIR");
    if (dir == nullptr) return;
    std::ofstream out(std::filesystem::path(dir) / (name + ".ppm"), std::ios::binary);
    out << "P6\n" << kSize << " " << kSize << "\n255\n";
    for (int row = kSize - 1; row >= 0; --row) {
      for (int x = 0; x < kSize; ++x)
        out.write(
            reinterpret_cast<const char*>(&pixels_[(static_cast<size_t>(row) * kSize + x) * 4]), 3);
    }
  }

 private:
  OSMesaContext context_ = nullptr;
  std::vector<unsigned char> pixels_;
};

class RendererTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!context_.valid()) GTEST_SKIP() << "OSMesa could not create an OpenGL 2.1 context";
    state_ = readStateFile(
        robot_.model, std::string(TIPOVER_SOURCE_MODELS_DIR) + "/paper-wmm/states/q0-rest.json");
    ws_ = makeWorkspace(robot_.model);
    renderer_ = std::make_unique<SceneRenderer>(&OffscreenContext::resolve);
  }
  void TearDown() override {
    if (renderer_) renderer_->release();
  }

  // Evaluates the state, builds the scene and draws it from straight above the polygon.
  Scene drawFromAbove(bool withRobot, const SceneOptions& options = {}) {
    evaluate(robot_.model, robot_.parameters, state_, ws_);
    computeBodyPoses(robot_.model, state_, ws_);
    Scene scene = buildScene(robot_, robot_.parameters, state_, ws_, options);
    if (!withRobot) scene.shapes.clear();
    camera_ = Camera::framing(Eigen::Vector3f(0, 0, 0), 0.45f, Camera::Preset::Top);
    renderer_->render(scene, meshes_, camera_, kSize, kSize);
    context_.finish();
    context_.saveForInspection(::testing::UnitTest::GetInstance()->current_test_info()->name() +
                               std::string(withRobot ? "-robot" : "-polygon"));
    return scene;
  }

  // Where a point of frame M lands on the image.
  Eigen::Vector2f pixelOf(const Vec3& pointInM) const {
    const Eigen::Vector3f world =
        vehicleInWorld(state_.slope, state_.heading).apply(pointInM).cast<float>();
    const auto at = camera_.project(world, kSize, kSize);
    EXPECT_TRUE(at.has_value());
    return at.value_or(Eigen::Vector2f::Zero());
  }

  Eigen::Vector2f axisMiddle(int axis) const {
    const auto& polygon = robot_.model.polygon();
    const Vec2 middle = 0.5 * (polygon[axis] + polygon[(axis + 1) % polygon.size()]);
    return pixelOf(Vec3(middle.x(), middle.y(), 0.0));
  }

  OffscreenContext context_;
  LoadedRobot robot_ = loadRobot({builtinModelUrdf("paper-wmm"), "", {}, {}});
  State state_;
  Workspace ws_;
  MeshLibrary meshes_;
  std::unique_ptr<SceneRenderer> renderer_;
  Camera camera_;
};

void expectColor(const Eigen::Vector3f& actual, const Color& expected, const char* what) {
  EXPECT_LT((actual - expected.head<3>()).cwiseAbs().maxCoeff(), 0.02f)
      << what << ": got (" << actual.transpose() << "), expected ("
      << expected.head<3>().transpose() << ")";
}

// Staubli orange (1, 0.61, 0) under any shading keeps its green/red ratio and has no blue.
bool isStaubliOrange(const Eigen::Vector3f& c) {
  return c.x() > 0.3f && std::abs(c.y() / c.x() - 0.6078f) < 0.05f && c.z() < 0.05f;
}

TEST_F(RendererTest, AxesOfThePaperPolygonCarryTheirMarginColoursWhereTheContactsAre) {
  drawFromAbove(false);
  // q0 on flat ground (docs/theory.md): the front axis TOA12 at −413 N·m is inside the
  // trigger band [TOM_2, TOM_1] = [−600, −10], the rear axis TOA43 at −616 is below TOM_2.
  expectColor(context_.colorAt(axisMiddle(0)), axisColor(AxisState::TriggerBand),
              "front axis TOA12");
  expectColor(context_.colorAt(axisMiddle(2)), axisColor(AxisState::Safe), "rear axis TOA43");
  expectColor(context_.colorAt(axisMiddle(1)), axisColor(AxisState::TriggerBand),
              "left axis TOA24 at -441");
  expectColor(context_.colorAt(axisMiddle(3)), axisColor(AxisState::TriggerBand),
              "right axis TOA31 at -517");

  // Outside the polygon lies the plain ground; inside, the blue-tinted polygon fill.
  const Eigen::Vector3f outside = context_.colorAt(pixelOf(Vec3(0.38, 0.0, 0.0)));
  const Eigen::Vector3f inside = context_.colorAt(pixelOf(Vec3(-0.12, -0.12, 0.0)));
  EXPECT_GT(inside.z() - inside.x(), outside.z() - outside.x() + 0.03f)
      << "polygon fill not where the contacts are";
}

// A ground map (the studio's workspace map) colours the ground under each cell, in the cell's
// colour, where the cell's centre in frame M lands; the ground between cells stays plain.
TEST_F(RendererTest, AGroundMapColoursTheGroundUnderItsCells) {
  auto map = std::make_shared<GroundMap>();
  map->cellSize = Eigen::Vector2d(0.08, 0.08);
  map->centres = {Eigen::Vector2d(0.38, 0.0), Eigen::Vector2d(0.38, 0.24)};
  map->colors = {Color(0.9f, 0.1f, 0.2f, 1.0f), Color(0.2f, 0.3f, 0.8f, 1.0f)};
  SceneOptions options;
  options.groundMap = map;
  const Scene scene = drawFromAbove(false, options);
  ASSERT_EQ(scene.groundMapColors.size(), 2U);
  expectColor(context_.colorAt(pixelOf(Vec3(0.38, 0.0, 0.0))), map->colors[0], "first cell");
  expectColor(context_.colorAt(pixelOf(Vec3(0.38, 0.24, 0.0))), map->colors[1], "second cell");
  const Eigen::Vector3f between = context_.colorAt(pixelOf(Vec3(0.38, 0.12, 0.0)));
  EXPECT_LT((between - between.mean() * Eigen::Vector3f::Ones()).cwiseAbs().maxCoeff(), 0.05f)
      << "the ground between the cells is grey: " << between.transpose();
}

TEST_F(RendererTest, RobotIsDrawnOverItsPlatformAndArmBase) {
  drawFromAbove(true);
  // Seen from above, the arm's base casting and joint 1 at O_R are Staubli orange, the chassis
  // behind it is grey, and the ground beyond the bumper is not the robot.
  EXPECT_TRUE(isStaubliOrange(context_.colorAt(pixelOf(robot_.model.originR()))))
      << context_.colorAt(pixelOf(robot_.model.originR())).transpose();
  const Eigen::Vector3f chassis = context_.colorAt(pixelOf(Vec3(-0.18, 0.0, 0.385)));
  EXPECT_LT(
      (chassis - Eigen::Vector3f(chassis.x(), chassis.x(), chassis.x())).cwiseAbs().maxCoeff(),
      0.05f)
      << "chassis should be grey: " << chassis.transpose();
  EXPECT_FALSE(isStaubliOrange(context_.colorAt(pixelOf(Vec3(0.40, -0.35, 0.0)))));
}

TEST_F(RendererTest, AnAxisTurnsFromAmberToGreenWhenItsTomDropsBelowTom2) {
  // Flat: the right axis TOA31 carries −517 N·m, inside the trigger band. (The robot is left
  // out: at q0 the arm hides part of that axis from above.)
  drawFromAbove(false);
  ASSERT_GT(ws_.report.tom[3], robot_.parameters.margins.tom2);
  expectColor(context_.colorAt(axisMiddle(3)), axisColor(AxisState::TriggerBand),
              "right axis, flat");

  // A 10° slope with the uphill side on the right (heading 90°) loads the left wheels and
  // takes the right axis's TOM below TOM_2.
  state_.slope = 10.0 * kPi / 180.0;
  state_.heading = 90.0 * kPi / 180.0;
  drawFromAbove(false);
  ASSERT_LT(ws_.report.tom[3], robot_.parameters.margins.tom2);
  expectColor(context_.colorAt(axisMiddle(3)), axisColor(AxisState::Safe),
              "right axis, 10 deg slope");
}

TEST(SharedModelRendering, HuskyUr5DrawsItsColladaMeshes) {
  const std::filesystem::path root = std::filesystem::path(TIPOVER_SHARED_MODELS_DIR) / "husky_ur5";
  const std::filesystem::path urdf = root / "husky_description/urdf/husky_ur5.urdf";
  if (!std::filesystem::exists(urdf)) GTEST_SKIP() << "shared models absent: " << urdf;
  OffscreenContext context;
  if (!context.valid()) GTEST_SKIP() << "OSMesa could not create an OpenGL 2.1 context";

  const LoadedRobot robot = loadRobot({urdf.string(), "", {root.string()}, {}});
  const State state = makeState(robot.model);
  Workspace ws = makeWorkspace(robot.model);
  evaluate(robot.model, robot.parameters, state, ws);
  computeBodyPoses(robot.model, state, ws);
  const Scene scene = buildScene(robot, robot.parameters, state, ws);
  int meshShapes = 0;
  for (const SceneShape& shape : scene.shapes) meshShapes += shape.kind == SceneShape::Kind::Mesh;
  EXPECT_GT(meshShapes, 5);

  MeshLibrary meshes;
  SceneRenderer renderer(&OffscreenContext::resolve);
  const Camera camera =
      Camera::framing(scene.boundsCenter, scene.boundsRadius, Camera::Preset::Perspective);
  renderer.render(scene, meshes, camera, kSize, kSize);
  context.finish();
  EXPECT_TRUE(meshes.problems().empty()) << meshes.problems().front();
  EXPECT_GT(meshes.size(), 5);
  // The robot sits at the middle of the frame: that pixel is not the background.
  const Eigen::Vector3f middle = context.colorAt(*camera.project(scene.boundsCenter, kSize, kSize));
  EXPECT_GT((middle - Eigen::Vector3f(0.93f, 0.94f, 0.96f)).cwiseAbs().maxCoeff(), 0.05f);
  renderer.release();
}

TEST(MeshLibraryTest, AMissingMeshIsListedOnceAndGivesNoMesh) {
  MeshLibrary meshes;
  EXPECT_EQ(meshes.load("/nonexistent/arm.stl", "package://nowhere/arm.stl"), -1);
  EXPECT_EQ(meshes.load("/nonexistent/arm.stl", "package://nowhere/arm.stl"), -1);
  EXPECT_EQ(meshes.load("", "package://nowhere/hand.dae"), -1);
  ASSERT_EQ(meshes.problems().size(), 2u);
  EXPECT_NE(meshes.problems()[0].find("package://nowhere/arm.stl"), std::string::npos);
}

}  // namespace
}  // namespace tipover::studio
