// A fixed-base arm (no wheels, no profile) stood on a rectangular base plate: the plate is
// the support polygon the tip-over criteria need, written as a real robot profile
// ({"support_polygon": [...]}) so the robot then loads through the ordinary profile path.
//
// The plate is geometry of the model's visuals, nothing physical: its footprint is the x–y
// bounding box of what is fixed to the root link (the platform and the arm's root link, as
// the mesh library reads their meshes), in the root link's frame.
#pragma once

#include "tipover/loader/loader.hpp"

#include <QByteArray>
#include <QDialog>
#include <QString>

#include <optional>
#include <string>
#include <vector>

class QDoubleSpinBox;

namespace tipover::studio {

class MeshLibrary;

// A rectangle centred under the root link's origin, edges along its x and y, in the plane
// z = height of the root link frame. Metres.
struct BasePlate {
  double width = 0.4;   // along x
  double depth = 0.4;   // along y
  double height = 0.0;  // the lowest point of the root's geometry; 0 when it has none
};

// The plate under `robot`'s root: wide and deep enough, centred under the root link's origin,
// to hold the x–y bounding box of the visuals of the links no arm joint moves, at least
// 0.2 m a side and rounded up to 1 cm, on the plane of their lowest point. A robot whose
// root has no geometry (or only meshes that cannot be read) gets 0.4 × 0.4 m at z = 0.
[[nodiscard]] BasePlate basePlateFor(const LoadedRobot& robot, MeshLibrary& meshes);

// The four corners in the root link frame, counterclockwise seen from above, starting at
// (+width/2, −depth/2).
[[nodiscard]] std::vector<Vec3> plateCorners(const BasePlate& plate);

// The robot profile that stands the robot on `plate`: {"support_polygon": [corners]}.
[[nodiscard]] QByteArray plateProfileJson(const BasePlate& plate);

// Where the plate profile for `urdfPath` is kept: the per-user application data folder,
// profiles/<urdf stem>.profile.json.
[[nodiscard]] QString plateProfilePath(const QString& urdfPath);

// Writes the plate profile atomically (creating the folder); the problem as one line naming
// the file, or nothing on success.
[[nodiscard]] std::optional<QString> writePlateProfile(const BasePlate& plate, const QString& path);

// A failed load a plate would fix: the URDF has no support polygon (ModelError kind
// NoSupportPolygon: no wheels reach the ground) and no profile was given or lies beside it.
[[nodiscard]] bool platePossible(const LoadOptions& options, std::optional<ErrorKind> failure);

// The plate suggested for the URDF of `options`: the robot is read with a stand-in support
// polygon (and frame M on the root link frame) to get its description, then basePlateFor().
// Throws ModelError when the URDF fails for another reason too.
[[nodiscard]] BasePlate suggestBasePlate(const LoadOptions& options, MeshLibrary& meshes);

// Asks to stand a robot without wheels on a base plate: one sentence saying why, the plate's
// width and depth (pre-filled with the suggestion), its height, and where the profile goes.
class BasePlateDialog : public QDialog {
  Q_OBJECT

 public:
  BasePlateDialog(const QString& urdfPath, const BasePlate& suggested, const QString& profilePath,
                  QWidget* parent = nullptr);

  // The suggestion with the width and depth as edited.
  [[nodiscard]] BasePlate plate() const;
  [[nodiscard]] QDoubleSpinBox* widthBox() const { return width_; }
  [[nodiscard]] QDoubleSpinBox* depthBox() const { return depth_; }

 private:
  BasePlate suggested_;
  QDoubleSpinBox* width_;
  QDoubleSpinBox* depth_;
};

}  // namespace tipover::studio
