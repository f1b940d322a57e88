#include "tipover/widgets/studio_document.hpp"

#include <QElapsedTimer>
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "tipover/app/robot.hpp"
#include "tipover/app/travel.hpp"
#include "tipover/core/paper_cases.hpp"
#include "tipover/core/simulate.hpp"
#include "tipover/io/json_io.hpp"
#include "tipover/scene/tilt.hpp"
#include "tipover/widgets/edit_commands.hpp"

namespace tipover::studio {

namespace {

// The app layer's initial state; a q0 file that does not fit this model is ignored (the
// model's rest state is used) and named in the warnings.
State initialStateFor(const LoadedRobot& robot, QStringList& problems) {
  try {
    return initialState(robot);
  } catch (const InputError& error) {
    problems << QString::fromStdString(error.what());
  }
  return makeState(robot.model);
}

}  // namespace

bool sameState(const State& a, const State& b) {
  const auto samePayload = [](const Payload& p, const Payload& r) {
    return p.mass == r.mass && p.com == r.com;
  };
  return a.q == b.q && a.qd == b.qd && a.qdd == b.qdd &&
         a.platform.velocity == b.platform.velocity &&
         a.platform.acceleration == b.platform.acceleration && a.slope == b.slope &&
         a.heading == b.heading && samePayload(a.payload, b.payload) &&
         a.toolWrench == b.toolWrench && a.otherToolWrenches == b.otherToolWrenches &&
         std::equal(a.otherPayloads.begin(), a.otherPayloads.end(), b.otherPayloads.begin(),
                    b.otherPayloads.end(), samePayload);
}

std::string StudioDocument::scenarioWhere(const ScenarioSource& source) const {
  return source.file.isEmpty() ? robot_->urdfPath : source.file.toStdString();
}

StudioDocument::StudioDocument(QObject* parent)
    : QObject(parent), runner_(new SimulationRunner(this)), undoStack_(new QUndoStack(this)) {
  connect(runner_, &SimulationRunner::progressed, this, &StudioDocument::simulationProgressed);
  connect(runner_, &SimulationRunner::finished, this, &StudioDocument::showSimulation);
  connect(runner_, &SimulationRunner::failed, this, [this](const QString& problem) {
    const std::string where = scenarioWhere(pending_->source);
    pending_.reset();
    emit simulationFailed(QString::fromStdString(where) + ": " + problem);
  });
}

StudioDocument::~StudioDocument() = default;

std::optional<QString> StudioDocument::open(const LoadOptions& options,
                                            const std::optional<OpeningState>& opening) {
  const bool wasPlaying = playback_ != nullptr;
  lastFailure_.reset();
  try {
    auto loaded = std::make_unique<LoadedRobot>(loadRobot(options));
    QStringList problems;
    State initial = initialStateFor(*loaded, problems);
    // The new robot's parameters, with the scheme and period the user (or the session) chose.
    Parameters parameters = loaded->parameters;
    parameters.scheme = opening ? opening->scheme : parameters_.scheme;
    parameters.period = opening ? opening->period : parameters_.period;
    parameters.armOptimalRate = parameters_.armOptimalRate;
    if (opening && opening->margins) parameters.margins = *opening->margins;
    // Everything that can fail is read before the open robot is replaced.
    validateParameters(loaded->model, parameters);
    const State start =
        opening ? parseStateJson(loaded->model, opening->stateJson, opening->stateFile) : initial;
    initialStateProblems_ = problems;
    cancelSimulation();
    playback_.reset();
    robot_ = std::move(loaded);
    parameters_ = std::move(parameters);
    loadOptions_ = options;
    initialState_ = initial;
    state_ = start;
    next_ = makeState(robot_->model);
    workspace_ = makeWorkspace(robot_->model);
    avoidance_ = makeAvoidanceWorkspace(robot_->model);
    recovery_ = makeRecoveryWorkspace(robot_->model);
    stepWorkspace_ = makeWorkspace(robot_->model);
    baselineWorkspace_ = makeWorkspace(robot_->model);
    meshes_ = MeshLibrary();
  } catch (const ModelError& error) {
    lastFailure_ = error.kind();
    return QString::fromStdString(error.what());
  } catch (const InputError& error) {
    return QString::fromStdString(error.what());  // the state's file and key
  } catch (const std::exception& error) {
    return QString::fromStdString(options.urdfPath) + ": " + QString::fromStdString(error.what());
  }
  reevaluate();
  undoStack_->clear();  // the edits were of another robot
  setModified(false);
  if (wasPlaying) emit scenarioChanged();
  emit robotChanged();
  emit evaluated();
  return std::nullopt;
}

QStringList StudioDocument::warnings() const {
  QStringList lines;
  if (!robot_) return lines;
  for (const LoadWarning& warning : robot_->warnings) {
    lines << QString::fromStdString(warning.file + ": " + warning.element + ": " + warning.message);
  }
  for (const std::string& problem : meshes_.problems()) lines << QString::fromStdString(problem);
  lines << initialStateProblems_;
  return lines;
}

void StudioDocument::setModified(bool modified) {
  if (modified_ == modified) return;
  modified_ = modified;
  emit modifiedChanged(modified_);
}

void StudioDocument::beginGesture() { gesture_ = ++gestures_; }

void StudioDocument::endGesture() { gesture_ = 0; }

void StudioDocument::editState(const State& state, const QString& what) {
  if (!robot_) return;
  if (!playback_ && sameState(state, state_)) return;
  std::unique_ptr<ForkedRun> forked;
  if (playback_) forked.reset(new ForkedRun{playback_, playback_->sample, editedState_});
  const QString text = what.isEmpty() ? tr("edit the state") : what;
  const bool forking = forked != nullptr;
  const double time = forking ? playback_->time() : 0.0;
  const QString title = forking ? playback_->source.title() : QString();
  undoStack_->push(new StateCommand(this, state_, state, text, gesture_, std::move(forked)));
  if (forking) emit forkedFromRun(title, time);
}

void StudioDocument::applyState(const State& state) {
  // An edit while a scenario plays goes on live from the instant shown.
  if (playback_) endPlayback();
  state_ = state;
  reevaluate();
  setModified(true);
  emit evaluated();
}

void StudioDocument::restoreRun(const std::shared_ptr<Playback>& run, int sample,
                                const State& editedBefore) {
  playback_ = run;
  playback_->sample = sample;
  editedState_ = editedBefore;
  state_ = recordedState(run->scenario, run->simulation.history, sample);
  reevaluate();
  emit scenarioChanged();
  emit evaluated();
}

void StudioDocument::setJointPosition(int joint, double value) {
  State s = state_;
  const ArmJoint& limits = model().joints()[joint];
  s.q[joint] = std::clamp(value, limits.lowerLimit, limits.upperLimit);
  editState(s, tr("move %1").arg(QString::fromStdString(limits.name)));
}

void StudioDocument::setJointRate(int joint, double value) {
  State s = state_;
  s.qd[joint] = value;
  editState(s, tr("%1's rate").arg(QString::fromStdString(model().joints()[joint].name)));
}

void StudioDocument::setJointAcceleration(int joint, double value) {
  State s = state_;
  s.qdd[joint] = value;
  editState(s, tr("%1's acceleration").arg(QString::fromStdString(model().joints()[joint].name)));
}

void StudioDocument::setPlatformVelocity(const Vec3& velocity) {
  State s = state_;
  s.platform.velocity = velocity;
  editState(s, tr("platform velocity"));
}

void StudioDocument::setPlatformAcceleration(const Vec3& acceleration) {
  State s = state_;
  s.platform.acceleration = acceleration;
  editState(s, tr("platform acceleration"));
}

void StudioDocument::setSlope(double radians) {
  State s = state_;
  s.slope = radians;
  editState(s, tr("slope"));
}

void StudioDocument::setHeading(double radians) {
  State s = state_;
  s.heading = radians;
  editState(s, tr("heading"));
}

void StudioDocument::setPayload(const Payload& payload) {
  State s = state_;
  s.payload = payload;
  s.payload.mass = std::max(0.0, payload.mass);
  editState(s, tr("payload"));
}

void StudioDocument::setToolWrench(const Vec6& wrench) {
  State s = state_;
  s.toolWrench = wrench;
  editState(s, tr("tool wrench"));
}

void StudioDocument::setState(const State& state, const QString& what) {
  validateState(model(), state);
  editState(state, what);
}

void StudioDocument::resetArm() {
  State s = state_;
  s.q = initialState_.q;
  s.qd = initialState_.qd;
  s.qdd = initialState_.qdd;
  editState(s, tr("reset arm"));
}

void StudioDocument::resetEnvironment() {
  State s = initialState_;
  s.q = state_.q;
  s.qd = state_.qd;
  s.qdd = state_.qdd;
  editState(s, tr("reset environment"));
}

void StudioDocument::setParameters(const Parameters& parameters, const QString& what) {
  if (!robot_) {
    parameters_ = parameters;
    return;
  }
  validateParameters(model(), parameters);
  undoStack_->push(new ParametersCommand(this, parameters_, parameters,
                                         what.isEmpty() ? tr("edit the parameters") : what));
}

void StudioDocument::applyParameters(const Parameters& parameters) {
  parameters_ = parameters;
  setModified(true);
  reevaluate();
  emit evaluated();
}

void StudioDocument::setSceneOptions(const SceneOptions& options) {
  sceneOptions_ = options;
  if (!robot_) return;
  reevaluate();
  emit evaluated();
}

void StudioDocument::applySuggestion() {
  if (!robot_ || !hasStep_) return;
  const State step = next_;
  editState(step,
            recovery_.plan.needed ? tr("apply one recovery step") : tr("apply one avoidance step"));
}

void StudioDocument::prepareStep() {
  const Suggestion& s = avoidance_.suggestion;
  recovery_.plan.needed = false;
  hasStep_ = false;
  if (playback_) return;
  if (s.status == TipOverStatus::Stop) {
    const RecoveryPlan& plan = planRecovery(model(), parameters(), state_, recovery_);
    recoveryStateAt(model(), parameters(), state_, plan, parameters().period, next_);
    const Report& r = evaluate(model(), parameters(), next_, stepWorkspace_);
    stepSigma_ = r.sigma;
    stepTomMax_ = r.tomMax;
    hasStep_ = r.tomMax < s.tomMax;
  } else if (s.action != AvoidanceAction::Continue && s.stepScale > 0.0) {
    next_ = avoidance_.next;
    stepSigma_ = s.expectedSigma;
    stepTomMax_ = s.expectedTomMax;
    hasStep_ = true;
  }
}

std::optional<QString> StudioDocument::openRobotNamedBy(const ScenarioRobot& named,
                                                        const std::string& file) {
  if (named.model.empty()) return std::nullopt;
  LoadOptions options;
  try {
    options = simulationLoadOptions({}, named, file);
  } catch (const ModelError& error) {
    return QString::fromStdString(error.what());
  }
  std::error_code ignored;
  if (std::filesystem::equivalent(options.urdfPath, loadOptions_.urdfPath, ignored))
    return std::nullopt;
  return open(options);
}

std::optional<QString> StudioDocument::runScenario(const ScenarioSource& source, double showTime) {
  if (!robot_) return tr("No robot is open.");
  auto pending = std::make_unique<Playback>();
  pending->source = source;
  try {
    if (source.isAutoAvoid()) {
      pending->scenario =
          avoidanceScenario(robot_->model, parameters_, editedState(), source.autoAvoidSeconds);
    } else if (source.isPaperCase()) {
      pending->scenario = paperCase(robot_->model, robot_->parameters, source.paperCase,
                                    source.scheme, source.lambda);
    } else {
      const std::string file = source.file.toStdString();
      const std::string text = readInputFile(file);
      if (auto problem = openRobotNamedBy(parseScenarioRobot(text, file), file)) return problem;
      pending->scenario = parseScenarioJson(robot_->model, robot_->parameters, text, file);
    }
  } catch (const InputError& error) {
    return QString::fromStdString(error.what());
  } catch (const ModelError& error) {
    return QString::fromStdString(error.what());
  } catch (const std::exception& error) {
    return QString::fromStdString(scenarioWhere(source) + ": " + error.what());
  }
  pending_ = std::move(pending);
  pendingShowTime_ = showTime;
  std::optional<Scenario> baseline;
  if (source.withBaseline) {
    baseline = pending_->scenario;
    baseline->parameters.scheme = AvoidanceScheme::None;
  }
  runner_->start(robot_->model, pending_->scenario, source.isAutoAvoid(), baseline);
  setModified(true);
  emit simulationStarted(source.title());
  return std::nullopt;
}

void StudioDocument::cancelSimulation() {
  if (!pending_) return;
  runner_->cancel();
  pending_.reset();
  emit simulationCancelled();
}

bool StudioDocument::isSimulating() const { return pending_ != nullptr; }

void StudioDocument::showSimulation(std::shared_ptr<Simulation> simulation,
                                    std::shared_ptr<Simulation> baseline, double milliseconds) {
  std::unique_ptr<Playback> playback = std::move(pending_);
  playback->simulation = std::move(*simulation);
  playback->baseline = std::move(baseline);
  playback->path = groundPath(playback->simulation.history);
  if (playback->baseline) playback->baselinePath = groundPath(playback->baseline->history);
  playback->simulationMilliseconds = milliseconds;
  if (!playback_) editedState_ = state_;
  playback->sample = playback->sampleAt(pendingShowTime_);
  playback_ = std::move(playback);
  state_ = recordedState(playback_->scenario, playback_->simulation.history, playback_->sample);
  reevaluate();
  emit scenarioChanged();
  emit evaluated();
  emit simulationFinished();
}

void StudioDocument::showScenarioSample(int sample) {
  if (!playback_) return;
  sample = std::clamp(sample, 0, playback_->samples() - 1);
  if (sample == playback_->sample) return;
  playback_->sample = sample;
  state_ = recordedState(playback_->scenario, playback_->simulation.history, sample);
  reevaluate();
  emit evaluated();
}

void StudioDocument::showScenarioTime(double seconds) {
  if (playback_) showScenarioSample(playback_->sampleAt(seconds));
}

void StudioDocument::endPlayback() {
  playback_.reset();
  setModified(true);
  emit scenarioChanged();
}

void StudioDocument::leaveScenario() {
  if (!playback_) return;
  endPlayback();
  state_ = editedState_;
  reevaluate();
  emit evaluated();
}

void StudioDocument::reevaluate() {
  QElapsedTimer timer;
  timer.start();
  evaluate(model(), parameters(), state_, workspace_);
  computeBodyPoses(model(), state_, workspace_);
  evaluateOnlyMicroseconds_ = static_cast<double>(timer.nsecsElapsed()) / 1000.0;
  suggestAvoidance(model(), parameters(), state_, avoidance_);
  prepareStep();
  scene_ = buildScene(robot(), parameters(), state_, workspace_, sceneOptions_);
  if (playback_) addPlaybackTravel();
  evaluationMicroseconds_ = static_cast<double>(timer.nsecsElapsed()) / 1000.0;
}

void StudioDocument::addPlaybackTravel() {
  addTravel(scene_, playback_->path, playback_->sample);
  if (!playback_->baseline) return;
  // The run without avoidance at the same instant, beside the shown one: where it has
  // travelled relative to it, two and a half polygon widths to its right (clear of its arm
  // once tipped); once its TOM_max has passed 0 it turns over about its critical axis there
  // (the illustration, in simulated time: the model ends at the tip, so the picture shows it
  // tipped from then on).
  const SimulationHistory& other = playback_->baseline->history;
  const int sample = nearestSample(other.time, playback_->time());
  const std::optional<int> tipped = firstTippingSample(other, sample);
  const auto timeAt = [&other](int k) { return other.time[static_cast<std::size_t>(k)]; };
  const State state = recordedState(playback_->scenario, other, sample);
  evaluate(model(), parameters(), state, baselineWorkspace_);
  computeBodyPoses(model(), state, baselineWorkspace_);
  Scene ghost = buildScene(robot(), parameters(), state, baselineWorkspace_);
  if (tipped) {
    int axis = 0;
    other.tom.col(*tipped).maxCoeff(&axis);  // TOM_max's axis where it passed 0
    tiltAboutAxis(ghost, axis,
                  static_cast<float>(tipIllustrationAngle(timeAt(sample) - timeAt(*tipped))));
  }
  float width = 0.0f;
  for (const Vec2& a : model().polygon())
    for (const Vec2& b : model().polygon())
      width = std::max(width, static_cast<float>((a - b).norm()));
  const float heading = static_cast<float>(state_.heading);
  const Eigen::Vector2f aside =
      2.5f * width * Eigen::Vector2f(std::sin(heading), -std::cos(heading));
  const auto at = [](const std::vector<Eigen::Vector2f>& path, int k) {
    return k < static_cast<int>(path.size()) ? path[static_cast<std::size_t>(k)]
                                             : Eigen::Vector2f::Zero().eval();
  };
  const Eigen::Vector2f offset =
      at(playback_->baselinePath, sample) - at(playback_->path, playback_->sample) + aside;
  const double tomMax = baselineWorkspace_.report.tomMax;
  const QString label =
      tipped ? tr("without avoidance: TOM_max %1 N·m; tipped at t = %2 s (illustration)")
                   .arg(tomMax, 0, 'f', 1)
                   .arg(timeAt(*tipped), 0, 'f', 2)
             : tr("without avoidance: TOM_max %1 N·m").arg(tomMax, 0, 'f', 1);
  addGhost(scene_, ghost, offset, label.toStdString());
}

}  // namespace tipover::studio
