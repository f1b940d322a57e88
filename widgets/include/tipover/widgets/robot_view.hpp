// The central 3D view: a QOpenGLWidget over SceneRenderer. Left drag orbits (or, started on an
// arm link, moves the grabbed point towards the mouse by damped least squares on the joints
// from the platform to that link, tipover/app/drag.hpp, the link ringed), right or middle drag
// pans, the wheel zooms; presets look from the top, side and front. Axis margins are written
// over the picture with QPainter.
#pragma once

#include <QImage>
#include <QList>
#include <QMetaObject>
#include <QOpenGLWidget>
#include <QPoint>
#include <QRectF>
#include <memory>
#include <optional>
#include <string>

#include "tipover/app/drag.hpp"
#include "tipover/scene/camera.hpp"

class QPainter;

namespace tipover::studio {

class SceneRenderer;
class StudioDocument;
class TipIllustration;

class RobotView : public QOpenGLWidget {
  Q_OBJECT

 public:
  explicit RobotView(StudioDocument* document, QWidget* parent = nullptr);
  ~RobotView() override;

  [[nodiscard]] const Camera& camera() const { return camera_; }
  void setCamera(const Camera& camera);
  void showPreset(Camera::Preset preset);
  [[nodiscard]] double lastFrameMilliseconds() const { return lastFrameMilliseconds_; }
  [[nodiscard]] QString rendererProblem() const { return rendererProblem_; }
  // The picture with its labels, as the user sees it.
  [[nodiscard]] QImage renderImage();
  // The picture drawn afresh at `pixels` (an offscreen framebuffer in the view's context, the
  // same renderer and camera, the labels laid out as on a view of that shape at the widget's
  // height, scaled up with the picture): sharp at any size. Without a renderer, renderImage()
  // scaled to `pixels`.
  [[nodiscard]] QImage renderImage(const QSize& pixels);
  void paintLabels(QPainter& painter, const QSize& size) const;
  // The legend along the bottom, each bullet in its colour; the box it takes.
  QRectF paintLegend(QPainter& painter, const QSize& size) const;
  // Draw the illustration's scene (turned about the critical axis) while it is active.
  void setTipIllustration(const TipIllustration* illustration);

 signals:
  void frameRendered(double milliseconds);
  // The state joints a link drag moves, for the joint panel to highlight; empty when it ends.
  void jointsDragged(const QList<int>& joints);

 protected:
  void initializeGL() override;
  void paintGL() override;
  void resizeGL(int width, int height) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private:
  void releaseRenderer();
  void paintTipCaption(QPainter& painter, const QSize& size) const;  // "illustration: …"
  QRectF paintPlaybackCaption(QPainter& painter) const;  // "case 3 … t = 1.234 s"; its box
  // The Explain overlay's legend line, its bottom at `bottom`; the box it takes.
  QRectF paintExplainLegend(QPainter& painter, qreal bottom) const;
  void onRobotChanged();
  // A grabbed arm link: its workspace body, the grabbed point (the shape's centre) in the
  // body's link frame and in W.
  struct Grab {
    int body = -1;
    std::string link;
    Vec3 pointInBody = Vec3::Zero();
    Eigen::Vector3f world = Eigen::Vector3f::Zero();
  };
  [[nodiscard]] std::optional<Grab> grabUnder(const QPoint& position) const;
  // The point of W under the mouse at the depth of `world` (the plane through it facing the eye).
  [[nodiscard]] Eigen::Vector3f worldUnder(const QPoint& position,
                                           const Eigen::Vector3f& world) const;
  void dragTo(const QPoint& position);

  StudioDocument* document_;
  std::unique_ptr<SceneRenderer> renderer_;
  // The context's aboutToBeDestroyed → releaseRenderer, cut in the destructor: the context dies
  // in ~QOpenGLWidget, after this object's own part is gone.
  QMetaObject::Connection contextDestroyed_;
  QWidget* overlay_;
  QString rendererProblem_;
  Camera camera_;
  std::optional<Camera::Preset> framedPreset_;  // the preset shown, until the camera is moved
  QPoint lastMouse_;
  std::optional<Grab> grab_;
  std::unique_ptr<DragWorkspace> dragWorkspace_;
  double lastFrameMilliseconds_ = 0.0;
  const TipIllustration* illustration_ = nullptr;
};

}  // namespace tipover::studio
