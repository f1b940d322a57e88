// The Map panel: a stability map (as `tipover map` computes it, docs/map-spec.md) over one or
// two parameters around the current state, computed by MapRunner on a worker thread with a
// progress bar and cancel, drawn as it fills by the picture library's painter (the CLI's
// picture: colours, contours, labels), the current state marked; a click on a cell sets the
// studio's state to that cell's (core cellState). Below it, the workspace map on the ground of
// the 3D view: TOM_max over the tool's positions at a chosen height with a chosen payload.
#pragma once

#include <QWidget>
#include <memory>
#include <optional>
#include <vector>

#include "tipover/app/map_request.hpp"
#include "tipover/picture/heat_map.hpp"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace tipover::studio {

class MapRunner;
class StudioDocument;

// A heat map (or curve) drawn to fit the widget; a click on a cell emits its index.
class HeatMapView : public QWidget {
  Q_OBJECT

 public:
  explicit HeatMapView(QWidget* parent = nullptr);
  void setMap(const HeatMap& map);
  void clear();
  [[nodiscard]] const HeatMap& map() const { return map_; }
  [[nodiscard]] bool hasMap() const { return shown_; }
  // The widget point at the centre of cell (i, j), for tests.
  [[nodiscard]] QPointF cellCentre(std::size_t i, std::size_t j) const;
  [[nodiscard]] QSize sizeHint() const override { return {500, 350}; }

 signals:
  void cellClicked(long cell);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;

 private:
  [[nodiscard]] QTransform toWidget() const;  // picture coordinates to the widget's

  HeatMap map_;
  bool shown_ = false;
};

// One axis's choice: parameter (and joint), from, to, count.
struct MapAxisEditor {
  QComboBox* parameter = nullptr;
  QComboBox* joint = nullptr;
  QDoubleSpinBox* from = nullptr;
  QDoubleSpinBox* to = nullptr;
  QSpinBox* count = nullptr;
};

class MapPanel : public QWidget {
  Q_OBJECT

 public:
  explicit MapPanel(StudioDocument* document, QWidget* parent = nullptr);
  ~MapPanel() override;

  // Sets axis `a` (0: x, 1: y; parameter "" for no y axis) as a user would.
  void setAxis(int a, const MapAxisRequest& request);
  void compute();  // the map around the current state; returns at once
  void cancel();
  [[nodiscard]] bool isComputing() const;
  [[nodiscard]] const std::optional<MapSpec>& spec() const { return spec_; }
  [[nodiscard]] HeatMapView* view() const { return view_; }
  [[nodiscard]] QString status() const;
  [[nodiscard]] long cellsDone() const { return cellsDone_; }

  // The workspace map on the ground: tool positions over x and y in frame R at height z.
  void computeWorkspaceMap(double height, double payloadMass, int count);
  [[nodiscard]] const std::optional<MapSpec>& workspaceSpec() const { return workspaceSpec_; }
  [[nodiscard]] bool isComputingWorkspace() const;
  [[nodiscard]] const std::vector<double>& workspaceTomMax() const { return workspaceTomMax_; }

 signals:
  void mapFinished();
  void workspaceMapFinished();

 private:
  QWidget* buildAxis(int a);
  QWidget* buildWorkspace();
  void parameterChanged(int a);
  [[nodiscard]] std::vector<MapAxisRequest> requests() const;
  void onBlock(const SweepResult& block);
  void onWorkspaceBlock(const SweepResult& block);
  void markState();
  void jumpTo(long cell);
  void showWorkspace();
  void robotChanged();

  StudioDocument* document_;
  MapRunner* runner_;
  MapRunner* workspaceRunner_;
  MapAxisEditor axes_[2];
  QPushButton* computeButton_;
  QPushButton* cancelButton_;
  QProgressBar* progress_;
  QLabel* status_;
  HeatMapView* view_;
  QDoubleSpinBox* groundHeight_;
  QDoubleSpinBox* groundPayload_;
  QSpinBox* groundCount_;
  QCheckBox* groundShown_;
  QLabel* groundStatus_;
  std::optional<MapSpec> spec_;
  std::optional<MapSpec> workspaceSpec_;
  std::vector<double> workspaceTomMax_;
  long cellsDone_ = 0;
};

}  // namespace tipover::studio
