// The open robot and its current instant: one place that holds the model, the state the user
// edits, the core's results for it (evaluate(), suggestAvoidance()) and the scene built from
// them. Every view reads from here; no view computes physics. Each setter changes the state,
// re-evaluates once and emits evaluated(); a setter that changes nothing emits nothing.
//
// Every edit of the state and of the parameters is a command on the document's undo stack
// (edit_commands.hpp): the setters push one, its redo() changes the state. The edits of one
// gesture (beginGesture() … endGesture(), a slider drag) merge into one command.
//
// It also plays scenarios: runScenario() has the core simulate one on a worker thread
// (SimulationRunner), then the document shows the state recorded at the chosen instant
// (evaluated by the core, with the parameters the scenario runs under) until leaveScenario()
// or any setter. A setter forks a live state from the instant shown (forkedFromRun()); undoing
// that edit shows the run again at that instant.
#pragma once

#include <QObject>
#include <QString>
#include <QStringList>
#include <QUndoStack>
#include <memory>
#include <optional>
#include <string>

#include "tipover/core/avoidance.hpp"
#include "tipover/core/evaluate.hpp"
#include "tipover/core/recovery.hpp"
#include "tipover/io/scenario_json.hpp"
#include "tipover/loader/loader.hpp"
#include "tipover/render/mesh_library.hpp"
#include "tipover/scene/scene.hpp"
#include "tipover/widgets/playback.hpp"
#include "tipover/widgets/simulation_runner.hpp"

namespace tipover::studio {

// What a session opens its robot with: the state (state-file JSON), the avoidance's scheme
// and period and Algorithm 1's margins (none: the profile's), checked against the new robot
// before anything of the open one is replaced.
struct OpeningState {
  std::string stateJson;
  std::string stateFile;  // how messages name the state ("s.json (state)")
  AvoidanceScheme scheme = AvoidanceScheme::ArmAndPlatform;
  double period = 1e-3;  // s
  std::optional<TipOverMargins> margins;
};

class StudioDocument : public QObject {
  Q_OBJECT

 public:
  explicit StudioDocument(QObject* parent = nullptr);
  ~StudioDocument() override;

  // Loads a URDF (with its profile or the detected one), at its initial state or at
  // `opening`'s. On failure the open robot and its state stay and the problem is returned as
  // one line naming the file and the element or key.
  [[nodiscard]] std::optional<QString> open(const LoadOptions& options,
                                            const std::optional<OpeningState>& opening = {});
  // The kind of ModelError (ModelError::kind()) the last open() failed with; empty after a
  // success or another failure.
  [[nodiscard]] std::optional<ErrorKind> lastFailure() const { return lastFailure_; }
  [[nodiscard]] bool hasRobot() const { return robot_ != nullptr; }

  [[nodiscard]] const LoadedRobot& robot() const { return *robot_; }
  [[nodiscard]] const Model& model() const { return robot().model; }
  [[nodiscard]] const LoadOptions& loadOptions() const { return loadOptions_; }
  [[nodiscard]] const State& state() const { return state_; }
  // The state live editing returns to: state() in live editing, the state edited before the
  // scenario while one plays.
  [[nodiscard]] const State& editedState() const { return playback_ ? editedState_ : state_; }
  // The state "Reset arm" and "Reset environment" return to: the app layer's initialState()
  // (states/q0-rest.json beside the URDF when present, the paper robot's q0), else
  // makeState(model).
  [[nodiscard]] const State& initialState() const { return initialState_; }
  [[nodiscard]] const Report& report() const { return workspace_.report; }
  [[nodiscard]] const Suggestion& suggestion() const { return avoidance_.suggestion; }
  // At "stop" in live editing, the way out (planRecovery); otherwise its `needed` is false.
  [[nodiscard]] const RecoveryPlan& recovery() const { return recovery_.plan; }
  // What "apply one step" will apply: the suggestion's state one period on (advanceState) or,
  // at stop, the recovery's after one period (recoveryStateAt); with its σ and TOM_max as the
  // core evaluates it. hasStep() is false when there is nothing to apply (continue, a run
  // shown, or a stop the recovery cannot lower).
  [[nodiscard]] bool hasStep() const { return hasStep_; }
  [[nodiscard]] const State& stepState() const { return next_; }
  [[nodiscard]] double stepSigma() const { return stepSigma_; }
  [[nodiscard]] double stepTomMax() const { return stepTomMax_; }
  [[nodiscard]] const Workspace& workspace() const { return workspace_; }
  [[nodiscard]] const Scene& scene() const { return scene_; }
  [[nodiscard]] MeshLibrary& meshes() { return meshes_; }
  // The parameters the shown instant is evaluated with: the playing scenario's, else
  // editedParameters().
  [[nodiscard]] const Parameters& parameters() const {
    return playback_ ? playback_->scenario.parameters : parameters_;
  }
  // The robot's (its profile's) with the scheme, period and arm-optimal rate set here.
  [[nodiscard]] const Parameters& editedParameters() const { return parameters_; }
  [[nodiscard]] const SceneOptions& sceneOptions() const { return sceneOptions_; }
  // Wall time of the last evaluate() + suggestAvoidance() + scene build, microseconds.
  [[nodiscard]] double evaluationMicroseconds() const { return evaluationMicroseconds_; }
  [[nodiscard]] double evaluateOnlyMicroseconds() const { return evaluateOnlyMicroseconds_; }
  // One line per problem the user should know about: loader warnings, meshes not drawn.
  [[nodiscard]] QStringList warnings() const;

  [[nodiscard]] bool isModified() const { return modified_; }
  void setModified(bool modified);

  // Joint i's position, rate, acceleration (rad, rad/s, rad/s²; m for prismatic), clamped into
  // the position limits.
  void setJointPosition(int joint, double value);
  void setJointRate(int joint, double value);
  void setJointAcceleration(int joint, double value);
  void setPlatformVelocity(const Vec3& velocity);          // ξ: m/s, m/s, rad/s, frame M
  void setPlatformAcceleration(const Vec3& acceleration);  // dξ/dt
  void setSlope(double radians);
  void setHeading(double radians);
  void setPayload(const Payload& payload);
  void setToolWrench(const Vec6& wrench);  // tool link frame: N, N·m
  // Replaces the whole state; throws std::invalid_argument (validateState) if it does not fit.
  // `what` names the edit in the Edit menu ("Undo payload mass").
  void setState(const State& state, const QString& what = {});
  // The arm's q, q̇, q̈ back to initialState()'s; the platform's motion, the ground, the
  // payload and the tool wrench stay.
  void resetArm();
  // The platform's velocity and acceleration, the slope, the heading, the payload and the tool
  // wrench back to initialState()'s; the arm stays.
  void resetEnvironment();

  // Replaces editedParameters(); throws DescriptionError (validateParameters) if they do not
  // fit the model. The robot's model is not touched. Undoable once a robot is open.
  void setParameters(const Parameters& parameters, const QString& what = {});

  // The edits: cleared when a robot is opened.
  [[nodiscard]] QUndoStack* undoStack() const { return undoStack_; }
  // The state edits between these two merge into one undo command (a slider drag).
  void beginGesture();
  void endGesture();
  void setSceneOptions(const SceneOptions& options);

  // Starts simulating the scenario (core simulate(), on the open robot, on the runner's
  // worker thread; a scenario file that names another robot opens that one first) and returns
  // at once; while it runs the document stays live. When the run is done, its instant nearest
  // to `showTime` (s) is shown (simulationFinished()); a run started while one goes on
  // replaces it. A problem found before the run starts (a file that cannot be read, a paper
  // case the arm cannot do) is returned as one line naming the file and the key, and what was
  // shown stays (but a robot the file names stays open); one found by simulate() comes as
  // simulationFailed().
  [[nodiscard]] std::optional<QString> runScenario(const ScenarioSource& source,
                                                   double showTime = 0.0);
  // Drops the run going on (its result never shows); what is shown stays.
  void cancelSimulation();
  [[nodiscard]] bool isSimulating() const;
  [[nodiscard]] const Playback* playback() const { return playback_.get(); }
  // Shows the recorded instant `sample` (clamped), or the one nearest to `seconds`.
  void showScenarioSample(int sample);
  void showScenarioTime(double seconds);
  // Back to live editing at editedState().
  void leaveScenario();

  // Makes stepState() the state (one undoable edit): exactly what the panel predicted. The
  // commanded rates and accelerations become the state's. Auto-avoid is a scenario
  // (ScenarioSource::autoAvoidSeconds).
  void applySuggestion();

 signals:
  void robotChanged();  // a new model: panels rebuild their rows
  void evaluated();     // state, report, suggestion and scene are new
  void modifiedChanged(bool modified);
  void scenarioChanged();  // a scenario started or ended (playback() is new)
  void simulationStarted(const QString& title);
  void simulationProgressed(double fraction);  // 0 … 1
  void simulationFinished();                   // the run is shown: playback() is new
  void simulationFailed(const QString& problem);
  void simulationCancelled();
  // An edit forked a live state from the instant `seconds` of the run `title`.
  void forkedFromRun(const QString& title, double seconds);

 private:
  friend class StateCommand;
  friend class ParametersCommand;
  void reevaluate();
  void prepareStep();  // recovery_, next_, hasStep_ and the step's numbers for state_
  // Pushes the edit to `state` (nothing when it changes nothing and no run is shown).
  void editState(const State& state, const QString& what);
  // The commands' work: show `state` live (ending the run shown), show `run` again at
  // `sample`, set the parameters.
  void applyState(const State& state);
  void restoreRun(const std::shared_ptr<Playback>& run, int sample, const State& editedBefore);
  void applyParameters(const Parameters& parameters);
  void endPlayback();  // drops the scenario; the caller re-evaluates
  // The played run's travel on scene_, and the run without avoidance beside it (the teaching
  // preset's baseline).
  void addPlaybackTravel();
  std::optional<QString> openRobotNamedBy(const ScenarioRobot& named, const std::string& file);
  // The file a scenario's problem is in: the scenario file, or the robot's URDF.
  [[nodiscard]] std::string scenarioWhere(const ScenarioSource& source) const;
  void showSimulation(std::shared_ptr<Simulation> simulation, std::shared_ptr<Simulation> baseline,
                      double milliseconds);

  std::unique_ptr<LoadedRobot> robot_;
  std::shared_ptr<Playback> playback_;  // shared with the edits that forked from it
  std::unique_ptr<Playback> pending_;   // the run going on: source and scenario
  double pendingShowTime_ = 0.0;
  SimulationRunner* runner_;
  QUndoStack* undoStack_;
  int gesture_ = 0;  // the gesture going on, 0: none
  int gestures_ = 0;
  State editedState_;
  LoadOptions loadOptions_;
  std::optional<ErrorKind> lastFailure_;
  QStringList initialStateProblems_;
  State state_;
  State initialState_;
  State next_;
  Workspace workspace_;
  AvoidanceWorkspace avoidance_;
  RecoveryWorkspace recovery_;
  Workspace stepWorkspace_;      // the recovery step's evaluation
  Workspace baselineWorkspace_;  // the baseline run's instant shown
  bool hasStep_ = false;
  double stepSigma_ = 0.0;
  double stepTomMax_ = 0.0;
  Parameters parameters_;
  SceneOptions sceneOptions_;
  MeshLibrary meshes_;
  Scene scene_;
  double evaluationMicroseconds_ = 0.0;
  double evaluateOnlyMicroseconds_ = 0.0;
  bool modified_ = false;
};

// Two states hold the same numbers.
[[nodiscard]] bool sameState(const State& a, const State& b);

}  // namespace tipover::studio
