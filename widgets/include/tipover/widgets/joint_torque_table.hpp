// The joint-torque view: each state joint's τ from the report (Report::jointTorque), its
// URDF effort limit and the ratio, as the app layer words them (jointTorqueRows). A row over
// its limit is shown red.
#pragma once

#include <QTableWidget>

namespace tipover::studio {

class StudioDocument;

class JointTorqueTable : public QTableWidget {
  Q_OBJECT

 public:
  enum Column { JointColumn, TorqueColumn, LimitColumn, RatioColumn, ColumnCount };

  explicit JointTorqueTable(StudioDocument* document, QWidget* parent = nullptr);

  // The torque a row shows, as the report gave it (N·m or N), for tests.
  [[nodiscard]] double torqueShown(int joint) const;

 private:
  void rebuild();
  void showReport();

  StudioDocument* document_;
};

}  // namespace tipover::studio
