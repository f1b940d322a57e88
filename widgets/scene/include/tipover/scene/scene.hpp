// What the 3D view draws, as plain data built from the loader's description and the core's
// results (MuJoCo's mjv_updateScene idea): shapes with world poses and colours, the tilted
// ground, the support polygon with each axis coloured by its TOM margin, the COM with its
// plumb line, the ZMP and the arm's base wrench. No OpenGL and no Qt here; the renderer only
// uploads and draws a Scene.
//
// The scene's frame is W (z up, gravity along −z): the ground is frame S, tilted by the
// slope θ_m about y (Eq. 1, W_S T = R_y(−θ_m)), and the vehicle frame M yaws by the heading
// φ_m on it (S_M T). Lengths in metres.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tipover/core/evaluate.hpp"
#include "tipover/core/geometry.hpp"
#include "tipover/core/model.hpp"
#include "tipover/core/state.hpp"
#include "tipover/loader/loader.hpp"

namespace tipover::studio {

using Color = Eigen::Vector4f;  // r, g, b, a in [0, 1]

// Algorithm 1's reading of one axis's TOM against the margins: the core's marginBand.
using AxisState = MarginBand;
[[nodiscard]] Color axisColor(AxisState state);  // green, amber, red
[[nodiscard]] const char* toString(AxisState state);

struct SceneShape {
  enum class Kind { Box, Cylinder, Sphere, Mesh };
  Kind kind = Kind::Box;
  // Unit shape (box: edge 1 centred; cylinder: radius 1, length 1 along z, centred;
  // sphere: radius 1; mesh: as its file has it) to frame W, sizes and mesh scale included.
  Eigen::Matrix4f transform = Eigen::Matrix4f::Identity();
  Color color = Color(0.7f, 0.7f, 0.7f, 1.0f);
  // Kind::Mesh: the resolved file (empty when not found) and the URI as the URDF writes it.
  // The renderer reads the file; one it cannot read is drawn as a placeholder.
  std::string meshPath;
  std::string meshUri;
  std::string link;
};

struct SceneLine {
  Eigen::Vector3f from = Eigen::Vector3f::Zero();
  Eigen::Vector3f to = Eigen::Vector3f::Zero();
  Color color = Color(1, 1, 1, 1);
  float width = 2.0f;  // pixels
};

// A text the view writes next to a point (the renderer draws no text; the widget does).
struct SceneLabel {
  Eigen::Vector3f position = Eigen::Vector3f::Zero();
  std::string text;
  Color color = Color(1, 1, 1, 1);
};

// A force drawn as an arrow (the Explain overlay), in W: its tail, its tip at the overlay's
// scale, and the force it stands for.
struct SceneArrow {
  Eigen::Vector3f from = Eigen::Vector3f::Zero();
  Eigen::Vector3f to = Eigen::Vector3f::Zero();  // from + force × metresPerNewton
  double newtons = 0.0;                          // |force|, N
  Color color = Color(1, 1, 1, 1);
};

// The physics drawn on the picture (SceneOptions::explain), from the app layer's explain()
// (tipover/app/explain.hpp): every body's weight and d'Alembert force at its COM, their
// resultant through the COM, the weight split along and normal to the ground, the critical
// axis and the lever arm from it to the resultant's line. In W; lengths in m.
struct ExplainOverlay {
  double metresPerNewton = 0.0;  // the arrows' scale: a round number of N per 10 cm
  double newtonsPerTenCentimetres = 0.0;
  std::vector<SceneArrow> weights;   // one per body and payload
  std::vector<SceneArrow> inertial;  // their d'Alembert forces, where not zero
  SceneArrow resultant;              // at the COM
  SceneArrow weightAlongGround;      // at the COM
  SceneArrow weightNormalToGround;   // at the COM
  int axis = 0;                      // the critical axis (TOM_max's)
  Eigen::Vector3f axisFrom = Eigen::Vector3f::Zero();
  Eigen::Vector3f axisTo = Eigen::Vector3f::Zero();
  Eigen::Vector3f leverOnAxis = Eigen::Vector3f::Zero();
  Eigen::Vector3f leverOnResultant = Eigen::Vector3f::Zero();
  double leverArm = 0.0;           // m
  std::vector<SceneLabel> labels;  // the resultant's, the lever arm's, the split's
  std::string sentence;            // explainSentence(): what the view's caption says
};

// The teaching playback's run without avoidance, drawn as a translucent robot beside the
// shown one (addGhost): its shapes in one colour, its support polygon's axes in their margins'
// colours, and a label over it.
struct GhostRobot {
  std::vector<SceneShape> shapes;
  std::vector<SceneLine> lines;
  SceneLabel label;
};

struct Scene {
  std::vector<SceneShape> shapes;  // robot visuals; a missing mesh is a placeholder box
  Eigen::Matrix4f ground = Eigen::Matrix4f::Identity();  // frame S in W
  float groundHalfSize = 2.0f;                           // m, the square drawn around O_M
  std::vector<Eigen::Vector3f> polygon;  // support polygon vertices in W, polygon order
  std::vector<Color> axisColors;         // axis i from vertex i to i+1
  std::vector<AxisState> axisStates;
  Eigen::Vector3f com = Eigen::Vector3f::Zero();          // system COM, W
  Eigen::Vector3f comOnGround = Eigen::Vector3f::Zero();  // its plumb line's foot (along −z_W)
  Eigen::Vector3f zmp = Eigen::Vector3f::Zero();          // on the ground, W
  std::vector<SceneLine> lines;                           // plumb line, wrench arrows
  std::vector<SceneLabel> labels;                         // axis margins
  Eigen::Vector3f boundsCenter = Eigen::Vector3f::Zero();
  float boundsRadius = 1.0f;  // m, a sphere holding the robot
  // SceneOptions::groundMap on the ground: four corners per cell (W), one colour per cell.
  std::vector<Eigen::Vector3f> groundMapCorners;
  std::vector<Color> groundMapColors;
  std::optional<ExplainOverlay> explain;  // SceneOptions::explain; also drawn into `lines`
  // A played run's travel (addTravel): O_M's position on the ground (frame S, m), the grid
  // drawn moved back by it; the path travelled, on the ground.
  Eigen::Vector2f groundScroll = Eigen::Vector2f::Zero();
  std::vector<SceneLine> trail;
  std::optional<GhostRobot> ghost;  // addGhost
};

// A map drawn flat on the ground under the robot (the studio's workspace map): cells over
// frame M's x–y plane, each with its colour; it moves with the vehicle.
struct GroundMap {
  std::vector<Eigen::Vector2d> centres;  // cell centres in frame M (m)
  Eigen::Vector2d cellSize = Eigen::Vector2d::Zero();
  std::vector<Color> colors;  // one per cell
};

struct SceneOptions {
  bool showWrench = false;           // the arm's base force and moment on the platform as arrows
  double forceScale = 1.0 / 2000.0;  // m per N
  double momentScale = 1.0 / 400.0;  // m per N·m
  std::shared_ptr<const GroundMap> groundMap;  // none when null
  bool explain = false;                        // the Explain overlay (Scene::explain)
};

// The scene for one evaluated instant. `ws` must hold computeBodyPoses and evaluate() results
// for `state` under `parameters` (whose margins colour the axes).
[[nodiscard]] Scene buildScene(const LoadedRobot& robot, const Parameters& parameters,
                               const State& state, const Workspace& ws,
                               const SceneOptions& options = {});

// The Explain overlay of that instant (`ws` as for buildScene), and the lines that draw it:
// the critical axis drawn wide and long, the resultant's line of action, the lever arm, the
// arrows.
[[nodiscard]] ExplainOverlay explainOverlay(const LoadedRobot& robot, const State& state,
                                            const Workspace& ws);
void addExplainLines(const ExplainOverlay& overlay, std::vector<SceneLine>& lines);
// The colours it draws in, for a legend.
struct ExplainColors {
  Color weight, inertial, resultant, split, lever, criticalAxis;
};
[[nodiscard]] const ExplainColors& explainColors();

// The platform's travel on a scene built at the instant `current` of a run whose O_M poses
// on the ground (frame S) are `path`: the robot stays at the origin, the ground's grid
// scrolls back by path[current] and the path travelled so far is drawn on the ground as a
// trail, relative to it. Nothing for a `current` outside `path`.
void addTravel(Scene& scene, const std::vector<Eigen::Vector2f>& path, int current);

// `other` (a scene of another run at the same instant, tilted already where it tips) drawn
// translucent in `scene`, its robot moved by `offset` (frame S, m) and labelled `label`;
// the scene's bounds grow to hold it.
void addGhost(Scene& scene, const Scene& other, const Eigen::Vector2f& offset, std::string label);

// An arrow from `from` along `vector` (m, W) as a shaft and two barbs; none when shorter than
// 0.1 mm.
void addArrow(std::vector<SceneLine>& lines, const Eigen::Vector3f& from,
              const Eigen::Vector3f& vector, const Color& color, float width = 3.0f);

}  // namespace tipover::studio
