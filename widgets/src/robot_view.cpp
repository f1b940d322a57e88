#include "tipover/widgets/robot_view.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QPainter>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "tipover/core/geometry.hpp"
#include "tipover/render/scene_renderer.hpp"
#include "tipover/scene/label_layout.hpp"
#include "tipover/widgets/legend_line.hpp"
#include "tipover/widgets/studio_document.hpp"
#include "tipover/widgets/teaching.hpp"

namespace tipover::studio {

namespace {
constexpr float kPickRadiusPixels = 45.0f;
// The drag's damped least squares: λ (m per rad) and the steps taken towards each mouse
// position (each a damped step from the last).
constexpr double kDragDamping = 0.05;
constexpr int kDragStepsPerMove = 4;

QColor toQColor(const Color& c) { return QColor::fromRgbF(c[0], c[1], c[2], c[3]); }

// The labels live in a transparent child widget over the GL picture, so that QPainter and
// the renderer never share GL state.
class LabelOverlay : public QWidget {
 public:
  explicit LabelOverlay(RobotView* view) : QWidget(view), view_(view) {
    setAttribute(Qt::WA_TransparentForMouseEvents);
    setAttribute(Qt::WA_NoSystemBackground);
  }

 protected:
  void paintEvent(QPaintEvent*) override {
    QPainter painter(this);
    view_->paintLabels(painter, size());
  }

 private:
  RobotView* view_;
};
}  // namespace

RobotView::RobotView(StudioDocument* document, QWidget* parent)
    : QOpenGLWidget(parent), document_(document), overlay_(new LabelOverlay(this)) {
  setMinimumSize(320, 240);
  setFocusPolicy(Qt::StrongFocus);
  setToolTip(
      tr("The robot on its ground. Drag to orbit, right-drag to pan, wheel to zoom; "
         "drag an arm link to move it (the joints from the platform to it follow). "
         "Support-polygon axes are coloured by their "
         "tip-over moment: green below TOM_2, amber between TOM_2 and TOM_1, red past TOM_1."));
  connect(document_, &StudioDocument::evaluated, this, qOverload<>(&QWidget::update));
  connect(document_, &StudioDocument::robotChanged, this, &RobotView::onRobotChanged);
  // A run shown with another beside it widens the scene: a preset not moved away from frames it.
  connect(document_, &StudioDocument::scenarioChanged, this, [this] {
    if (framedPreset_) showPreset(*framedPreset_);
  });
}

RobotView::~RobotView() {
  disconnect(contextDestroyed_);
  releaseRenderer();
}

void RobotView::releaseRenderer() {
  if (!renderer_) return;
  makeCurrent();
  renderer_->release();
  renderer_.reset();
  doneCurrent();
}

void RobotView::onRobotChanged() {
  // Meshes are indexed per robot: the renderer starts afresh, then frames the new robot.
  if (renderer_ && context() != nullptr) {
    makeCurrent();
    renderer_ = std::make_unique<SceneRenderer>([ctx = context()](const char* name) {
      return reinterpret_cast<void*>(ctx->getProcAddress(name));
    });
    doneCurrent();
  }
  showPreset(Camera::Preset::Perspective);
}

void RobotView::initializeGL() {
  // A new context (the widget moved to another window) replaces the old one's connection.
  disconnect(contextDestroyed_);
  contextDestroyed_ =
      connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &RobotView::releaseRenderer);
  try {
    renderer_ = std::make_unique<SceneRenderer>([ctx = context()](const char* name) {
      return reinterpret_cast<void*>(ctx->getProcAddress(name));
    });
  } catch (const std::exception& error) {
    rendererProblem_ = QString::fromStdString(error.what());
  }
}

void RobotView::setCamera(const Camera& camera) {
  camera_ = camera;
  framedPreset_.reset();
  update();
}

void RobotView::showPreset(Camera::Preset preset) {
  if (!document_->hasRobot()) return;
  const Scene& scene = document_->scene();
  const float aspect =
      height() > 0 ? static_cast<float>(width()) / static_cast<float>(height()) : 1.0f;
  setCamera(Camera::framing(scene.boundsCenter, scene.boundsRadius, preset, aspect));
  framedPreset_ = preset;  // after setCamera, which forgets it
}

void RobotView::paintGL() {
  QElapsedTimer timer;
  timer.start();
  if (!renderer_ || !document_->hasRobot()) {
    QPainter painter(this);
    painter.fillRect(rect(), QColor(236, 239, 243));
    painter.drawText(rect(), Qt::AlignCenter,
                     rendererProblem_.isEmpty()
                         ? tr("No robot open")
                         : tr("3D view unavailable: %1").arg(rendererProblem_));
    return;
  }
  const qreal ratio = devicePixelRatioF();
  renderer_->render(illustration_ ? illustration_->scene() : document_->scene(),
                    document_->meshes(), camera_, static_cast<int>(width() * ratio),
                    static_cast<int>(height() * ratio));
  overlay_->update();
  lastFrameMilliseconds_ = static_cast<double>(timer.nsecsElapsed()) / 1e6;
  emit frameRendered(lastFrameMilliseconds_);
}

void RobotView::resizeGL(int, int) {
  overlay_->resize(size());
  // A preset the user has not moved away from stays fitted to the view's new shape.
  if (framedPreset_) showPreset(*framedPreset_);
}

void RobotView::setTipIllustration(const TipIllustration* illustration) {
  illustration_ = illustration;
  connect(illustration, &TipIllustration::changed, this, qOverload<>(&QWidget::update));
}

void RobotView::paintLabels(QPainter& painter, const QSize& size) const {
  if (!document_->hasRobot()) return;
  painter.setRenderHint(QPainter::Antialiasing);
  QFont font = painter.font();
  const QRectF legend = paintLegend(painter, size);
  const QRectF caption = paintPlaybackCaption(painter);
  // Each axis's name and TOM beside it, in its state's colour on a light plate; placed most
  // critical first, never on another label or the legend, left out when there is no room.
  font.setBold(true);
  painter.setFont(font);
  // The axes' labels first, most critical first; then the Explain overlay's, in its order.
  const Scene& scene = document_->scene();
  std::vector<SceneLabel> labels = scene.labels;
  const int axisLabels = static_cast<int>(labels.size());
  if (scene.explain)
    labels.insert(labels.end(), scene.explain->labels.begin(), scene.explain->labels.end());
  if (scene.ghost) labels.push_back(scene.ghost->label);
  std::vector<ScreenBox> wanted;
  std::vector<int> priority;
  for (int i = 0; i < static_cast<int>(labels.size()); ++i) {
    const auto at = camera_.project(labels[i].position, size.width(), size.height());
    QRectF box = painter.fontMetrics().boundingRect(QString::fromStdString(labels[i].text));
    box.adjust(-5, -2, 5, 2);
    box.moveCenter(at ? QPointF(at->x(), at->y()) : QPointF(-1e4, -1e4));
    wanted.push_back({static_cast<float>(box.x()), static_cast<float>(box.y()),
                      static_cast<float>(box.width()), static_cast<float>(box.height())});
    // With the overlay on, of the axes only the critical one keeps its label.
    const bool hiddenByOverlay = scene.explain && i < axisLabels && i != scene.explain->axis;
    if (at && !hiddenByOverlay) priority.push_back(i);
  }
  const std::vector<double>& tom = document_->report().tom;
  const auto firstOverlayLabel = std::stable_partition(priority.begin(), priority.end(),
                                                       [&](int i) { return i < axisLabels; });
  std::stable_sort(priority.begin(), firstOverlayLabel, [&tom](int a, int b) {
    return a < static_cast<int>(tom.size()) && b < static_cast<int>(tom.size()) && tom[a] > tom[b];
  });
  // Never under the legend or the playback's caption, nor under the status banner when it is
  // shown.
  std::vector<ScreenBox> keepOut;
  std::vector<QRectF> taken{legend};
  if (!caption.isEmpty()) taken.push_back(caption);
  if (const auto* banner = findChild<StatusBanner*>(); banner != nullptr && banner->isVisible())
    taken.push_back(QRectF(banner->geometry()));
  for (const QRectF& box : taken) {
    keepOut.push_back({static_cast<float>(box.x()), static_cast<float>(box.y()),
                       static_cast<float>(box.width()), static_cast<float>(box.height())});
  }
  const auto placed = placeLabels(wanted, priority, keepOut, static_cast<float>(size.width()),
                                  static_cast<float>(size.height()));
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (!placed[i]) continue;
    const QRectF box(placed[i]->x, placed[i]->y, placed[i]->width, placed[i]->height);
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(255, 255, 255, 215));
    painter.drawRoundedRect(box, 4, 4);
    painter.setPen(toQColor(labels[i].color).darker(135));
    painter.drawText(box, Qt::AlignCenter, QString::fromStdString(labels[i].text));
  }
  if (grab_) {
    // The grabbed link: a ring at the grabbed point and its name.
    if (const auto at = camera_.project(grab_->world, size.width(), size.height())) {
      painter.setPen(QPen(QColor(255, 140, 0), 3));
      painter.setBrush(Qt::NoBrush);
      painter.drawEllipse(QPointF(at->x(), at->y()), 12, 12);
      painter.drawText(QPointF(at->x() + 16, at->y() - 10), QString::fromStdString(grab_->link));
    }
  }
  font.setBold(false);
  painter.setFont(font);
  paintTipCaption(painter, size);
}

QRectF RobotView::paintPlaybackCaption(QPainter& painter) const {
  const Playback* playback = document_->playback();
  if (playback == nullptr) return {};
  // Which scenario and which instant the picture is.
  const QString text =
      tr("%1   t = %2 s").arg(playback->source.title()).arg(playback->time(), 0, 'f', 3);
  QFont font = painter.font();
  font.setBold(true);
  painter.setFont(font);
  QRectF box = painter.fontMetrics().boundingRect(text);
  box.adjust(-6, -3, 6, 3);
  box.moveTopLeft(QPointF(8, 8));
  // Below the status banner where they would meet.
  if (const auto* banner = findChild<StatusBanner*>();
      banner != nullptr && banner->isVisible() && box.intersects(QRectF(banner->geometry())))
    box.moveTop(banner->geometry().bottom() + 6);
  painter.setPen(Qt::NoPen);
  painter.setBrush(QColor(255, 255, 255, 225));
  painter.drawRoundedRect(box, 4, 4);
  painter.setPen(QColor(30, 30, 40));
  painter.drawText(box, Qt::AlignCenter, text);
  return box;
}

void RobotView::paintTipCaption(QPainter& painter, const QSize& size) const {
  if (!illustration_ || !illustration_->active()) return;
  QFont font = painter.font();
  font.setBold(true);
  font.setItalic(true);
  font.setPointSizeF(font.pointSizeF() * 1.4);
  painter.setFont(font);
  const QString text = illustration_->caption();
  QRectF box = painter.fontMetrics().boundingRect(text);
  box.adjust(-8, -4, 8, 4);
  box.moveCenter(QPointF(0.5 * size.width(), size.height() - 3.0 * box.height()));
  painter.setPen(Qt::NoPen);
  painter.setBrush(QColor(255, 255, 255, 230));
  painter.drawRoundedRect(box, 5, 5);
  painter.setPen(QColor(200, 30, 30));
  painter.drawText(box, Qt::AlignCenter, text);
}

QRectF RobotView::paintLegend(QPainter& painter, const QSize& size) const {
  // Each bullet in the colour of what it names; the box it takes, for the labels to avoid.
  const QFontMetricsF metrics(painter.font());
  LegendLine legend(painter, QPointF(8, size.height() - 6 - metrics.descent()));
  legend.add(tr("●"), QColor(30, 30, 38), tr("COM + plumb line"));
  legend.add(tr("●"), QColor(217, 38, 191), tr("ZMP"));
  legend.add(tr("axes:"), LegendLine::kWordsColor, QString());
  legend.add(tr("■"), toQColor(axisColor(AxisState::Safe)), tr("safe < TOM_2 ≤"));
  legend.add(tr("■"), toQColor(axisColor(AxisState::TriggerBand)), tr("avoid ≤ TOM_1 <"));
  legend.add(tr("■"), toQColor(axisColor(AxisState::PastTom1)), tr("stop"));
  if (!document_->hasRobot() || !document_->scene().explain) return legend.box();
  return legend.box().united(paintExplainLegend(painter, legend.box().top() - 2));
}

QRectF RobotView::paintExplainLegend(QPainter& painter, qreal bottom) const {
  // The overlay's two lines above: its arrows, then its lines and the arrows' scale, each in
  // the colour drawn.
  const ExplainOverlay& overlay = *document_->scene().explain;
  const ExplainColors& colors = explainColors();
  const QFontMetricsF metrics(painter.font());
  const qreal lineHeight = metrics.height() + 4;
  LegendLine lines(painter, QPointF(8, bottom - 2 - metrics.descent()));
  lines.add(tr("▬"), toQColor(colors.lever), tr("lever arm"));
  lines.add(tr("▬"), toQColor(colors.criticalAxis), tr("critical axis"));
  lines.add(tr("scale:"), LegendLine::kWordsColor,
            tr("10 cm = %1 N").arg(overlay.newtonsPerTenCentimetres, 0, 'g', 6));
  LegendLine arrows(painter, QPointF(8, bottom - 2 - lineHeight - metrics.descent()));
  arrows.add(tr("→"), toQColor(colors.weight), tr("weight"));
  arrows.add(tr("→"), toQColor(colors.inertial), tr("d'Alembert"));
  arrows.add(tr("→"), toQColor(colors.resultant), tr("resultant at the COM"));
  arrows.add(tr("→"), toQColor(colors.split), tr("weight along, normal to ground"));
  return lines.box().united(arrows.box());
}

QImage RobotView::renderImage() {
  QImage image = grabFramebuffer();
  QPainter painter(&image);
  paintLabels(painter, size());
  return image;
}

QImage RobotView::renderImage(const QSize& pixels) {
  if (!renderer_ || !document_->hasRobot() || context() == nullptr || pixels.isEmpty())
    return renderImage().scaled(pixels, Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
  makeCurrent();
  QOpenGLFramebufferObjectFormat format;
  format.setAttachment(QOpenGLFramebufferObject::CombinedDepthStencil);
  format.setSamples(4);
  QOpenGLFramebufferObject target(pixels, format);
  target.bind();
  renderer_->render(illustration_ ? illustration_->scene() : document_->scene(),
                    document_->meshes(), camera_, pixels.width(), pixels.height());
  target.release();
  QImage image = target.toImage().convertToFormat(QImage::Format_RGB32);
  doneCurrent();
  // The labels at the size they have on screen, relative to the view's height.
  const qreal scale = static_cast<qreal>(pixels.height()) / std::max(1, height());
  QPainter painter(&image);
  painter.scale(scale, scale);
  paintLabels(painter, QSize(static_cast<int>(std::lround(pixels.width() / scale)), height()));
  return image;
}

std::optional<RobotView::Grab> RobotView::grabUnder(const QPoint& position) const {
  if (!document_->hasRobot()) return std::nullopt;
  const LoadedRobot& robot = document_->robot();
  const Eigen::Vector2f mouse(position.x(), position.y());
  float best = kPickRadiusPixels;
  std::optional<Grab> grab;
  for (const SceneShape& shape : document_->scene().shapes) {
    for (const LinkDescription& link : robot.description.links) {
      if (link.name != shape.link || link.body < 1) continue;
      const Eigen::Vector3f centre = shape.transform.topRightCorner<3, 1>();
      const auto at = camera_.project(centre, width(), height());
      if (!at || (*at - mouse).norm() >= best) continue;
      best = (*at - mouse).norm();
      grab = Grab{link.body, link.name, Vec3::Zero(), centre};
    }
  }
  if (!grab) return std::nullopt;
  const State& state = document_->state();
  const Pose mInWorld = vehicleInWorld(state.slope, state.heading);
  const Pose& body = document_->workspace().linkPose[static_cast<std::size_t>(grab->body)];
  grab->pointInBody = body.inverse().apply(mInWorld.inverse().apply(grab->world.cast<double>()));
  return grab;
}

Eigen::Vector3f RobotView::worldUnder(const QPoint& position, const Eigen::Vector3f& world) const {
  const Eigen::Matrix4f view = camera_.view();
  const float depth = -(view * world.homogeneous()).z();
  const float halfHeight = depth * std::tan(0.5f * camera_.fieldOfViewY);
  const float aspect = static_cast<float>(width()) / static_cast<float>(std::max(1, height()));
  const float x = (2.0f * static_cast<float>(position.x()) / static_cast<float>(width()) - 1.0f);
  const float y = (1.0f - 2.0f * static_cast<float>(position.y()) / static_cast<float>(height()));
  const Eigen::Vector4f inCamera(x * halfHeight * aspect, y * halfHeight, -depth, 1.0f);
  return (view.inverse() * inCamera).head<3>();
}

void RobotView::dragTo(const QPoint& position) {
  const Model& model = document_->model();
  State state = document_->state();
  const Pose mInWorld = vehicleInWorld(state.slope, state.heading);
  const Vec3 target = mInWorld.inverse().apply(worldUnder(position, grab_->world).cast<double>());
  if (!dragWorkspace_) dragWorkspace_ = std::make_unique<DragWorkspace>(model);
  const Eigen::VectorXd start = state.q;
  for (int k = 0; k < kDragStepsPerMove; ++k)
    state.q += dragStep(model, state, grab_->body, grab_->pointInBody, target, kDragDamping,
                        document_->parameters().ikJoints, *dragWorkspace_);
  QList<int> moved;
  for (int i = 0; i < model.jointCount(); ++i) {
    if (state.q[i] == start[i]) continue;
    moved << i;
    document_->setJointPosition(i, state.q[i]);
  }
  grab_->world = mInWorld
                     .apply(dragPoint(model, document_->state(), grab_->body, grab_->pointInBody,
                                      *dragWorkspace_))
                     .cast<float>();
  emit jointsDragged(moved);
  overlay_->update();
}

void RobotView::mousePressEvent(QMouseEvent* event) {
  lastMouse_ = event->position().toPoint();
  const bool onLink =
      event->button() == Qt::LeftButton && (event->modifiers() & Qt::ShiftModifier) == 0;
  grab_ = onLink ? grabUnder(lastMouse_) : std::nullopt;
  if (grab_) {
    setCursor(Qt::ClosedHandCursor);
    overlay_->update();
  }
}

void RobotView::mouseMoveEvent(QMouseEvent* event) {
  const QPoint position = event->position().toPoint();
  const QPoint delta = position - lastMouse_;
  lastMouse_ = position;
  if (grab_ && (event->buttons() & Qt::LeftButton)) {
    dragTo(position);
  } else if (event->buttons() & Qt::LeftButton) {
    framedPreset_.reset();
    camera_.orbit(static_cast<float>(delta.x()), static_cast<float>(delta.y()));
    update();
  } else if (event->buttons() & (Qt::RightButton | Qt::MiddleButton)) {
    framedPreset_.reset();
    camera_.pan(static_cast<float>(delta.x()), static_cast<float>(delta.y()), height());
    update();
  }
}

void RobotView::mouseReleaseEvent(QMouseEvent*) {
  if (grab_) emit jointsDragged({});
  grab_.reset();
  unsetCursor();
  overlay_->update();
}

void RobotView::wheelEvent(QWheelEvent* event) {
  framedPreset_.reset();
  camera_.zoom(event->angleDelta().y() > 0 ? 0.9f : 1.0f / 0.9f);
  update();
}

}  // namespace tipover::studio
