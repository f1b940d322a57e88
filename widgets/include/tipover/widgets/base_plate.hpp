// A fixed-base arm (no wheels, no profile) stood on a rectangular base plate: the loader sizes
// the plate (tipover/loader/base_plate.hpp); here the user confirms or edits its sides, and
// the choice is written as a robot profile ({"base_plate": {"width": w, "depth": d}}) in the
// user's data folder, so the robot then loads through the ordinary profile path.
#pragma once

#include <QDialog>
#include <QString>
#include <optional>

#include "tipover/io/file_io.hpp"
#include "tipover/loader/base_plate.hpp"
#include "tipover/loader/loader.hpp"

class QDoubleSpinBox;

namespace tipover::studio {

// Where the plate profile for `urdfPath` is kept: the per-user application data folder,
// profiles/<urdf stem>.profile.json.
[[nodiscard]] QString plateProfilePath(const QString& urdfPath);

// Writes the plate profile atomically (creating the folder) through `calls`; the problem as
// one line naming the file, or nothing on success.
[[nodiscard]] std::optional<QString> writePlateProfile(
    const BasePlate& plate, const QString& path,
    const FileSystemCalls& calls = realFileSystemCalls());

// A failed load a plate would fix: the URDF has no support polygon (ModelError kind
// NoSupportPolygon: no wheels reach the ground) and no profile was given or lies beside it.
[[nodiscard]] bool platePossible(const LoadOptions& options, std::optional<ErrorKind> failure);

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
