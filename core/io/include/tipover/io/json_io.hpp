// The JSON shared by the CLI and the GUI: states in, the robot and the evaluation report out.
// nlohmann::json stays inside the .cpp files.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "tipover/core/errors.hpp"
#include "tipover/core/evaluate.hpp"
#include "tipover/core/model.hpp"
#include "tipover/core/state.hpp"
#include "tipover/loader/loader.hpp"

namespace tipover {

// An input file that cannot be used. what() is one line: "<file>: <key>: <problem>", or
// "<file>: <problem>" when no single key is at fault (an unreadable file). kind() says what is
// wrong (errors.hpp): Unreadable (a file that cannot be read or written), Syntax (not JSON;
// the key is "line L, column C"), UnknownKey (unknown, or given twice), MissingKey, WrongType
// (a wrong type or length), OutOfRange (a number too large or not finite, past a limit, of
// the wrong sign, a value not among those allowed), UnknownName (a joint the arm does not
// have).
class InputError : public std::runtime_error {
 public:
  InputError(ErrorKind kind, std::string file, std::string key, const std::string& problem);
  [[nodiscard]] ErrorKind kind() const { return kind_; }
  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] const std::string& key() const { return key_; }

 private:
  ErrorKind kind_;
  std::string file_;
  std::string key_;
};

// A state file (docs/state-format.md: its keys, units and frames) for `model`. A key left out
// is zero, except the payload, which takes the model's default payload.
// Throws InputError naming `fileName` and the key (q[3], platform.velocity[2], ...) for
// malformed JSON, an unknown or repeated key, a wrong type or length, a number that is not
// finite, a joint past its limits or a negative mass.
[[nodiscard]] State parseStateJson(const Model& model, const std::string& text,
                                   const std::string& fileName);
// The text of a file ("-": standard input, named "<stdin>"); throws InputError when it cannot
// be read.
[[nodiscard]] std::string readInputFile(const std::string& path);

// Reads the file at `path` ("-": standard input, named "<stdin>" in messages) and parses it.
[[nodiscard]] State readStateFile(const Model& model, const std::string& path);

// The robot without payload, at q = 0, at rest on flat ground: whole mass (kg) and COM
// (frame M, m), as the core's evaluate computes them.
struct MassProperties {
  double mass = 0.0;
  Vec3 com = Vec3::Zero();
};
[[nodiscard]] MassProperties massWithoutPayload(const Model& model);

// Roll, pitch, yaw (rad) of a rotation as URDF writes it: rotation = Rz(yaw) Ry(pitch) Rx(roll).
[[nodiscard]] Vec3 rollPitchYaw(const Mat3& rotation);

// `tipover model --json`: mass, com, platform_link, arm_root_link, joints, tool_link, frame_M,
// frame_R, wheels, polygon, detected, warnings and initial_state (`initialState`, null when
// empty). Poses are {"xyz": [...], "rpy": [...]}; an unbounded limit is null. Indented JSON
// text ending in a newline.
[[nodiscard]] std::string modelJson(const LoadedRobot& robot, const std::string& initialState = "");

// How a verdict reads: good, caution (Algorithm 1 avoiding), bad, or undefined (the
// criterion does not apply).
enum class VerdictLevel { Good, Caution, Bad, Undefined };
// "good", "caution", "bad", "undefined".
[[nodiscard]] const char* toString(VerdictLevel level);

// What one criterion says of a report (decided by the app layer, tipover/app/verdicts.hpp):
// criterion "tom_max", "zmp", ...; verdict a few words ("inside the polygon").
struct CriterionVerdict {
  std::string criterion;
  std::string verdict;
  VerdictLevel level = VerdictLevel::Undefined;
};

// `tipover eval`: the report of one evaluation, with each axis of the support polygon as its
// two contact points (axis i runs from polygon[i] to polygon[(i + 1) % n]), and, when given,
// the criteria's verdicts as "verdicts": [{"criterion", "verdict", "level"}]. Indented JSON
// text ending in a newline.
[[nodiscard]] std::string reportJson(const Model& model, const Report& report,
                                     const std::vector<CriterionVerdict>& verdicts = {});

}  // namespace tipover
