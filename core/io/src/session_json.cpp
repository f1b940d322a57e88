#include "tipover/io/session_json.hpp"

#include <filesystem>
#include <numbers>

#include "strict_json.hpp"
#include "tipover/io/json_io.hpp"

namespace tipover {
namespace {

using strict_json::Json;

constexpr const char* kFormat = "tipover-studio-session";
constexpr int kVersion = 1;
constexpr double kDegree = std::numbers::pi / 180.0;
// The documented ranges: a control period (the paper's is 1 ms) and a camera distance the
// viewer's single-precision matrices hold.
constexpr double kMinPeriod = 1e-6, kMaxPeriod = 1.0;              // s
constexpr double kMinViewDistance = 1e-3, kMaxViewDistance = 1e4;  // m

template <typename Vector>
Json array(const Vector& v) {
  Json list = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) list.push_back(v[i]);
  return list;
}

class SessionReader : strict_json::Reader {
 public:
  using Reader::Reader;

  Session read(const Json& root) const {
    requireObject(root, "");
    rejectUnknownKeys(
        root, "",
        {"format", "version", "model", "state", "avoidance", "margins", "view", "scenario"});
    const Json* format = find(root, "format");
    if (format == nullptr || !format->is_string() || format->get<std::string>() != kFormat)
      fail(ErrorKind::WrongType, "format", std::string("expected \"") + kFormat + "\"");
    if (const Json* version = find(root, "version");
        version && number(*version, "version") != kVersion)
      fail(ErrorKind::WrongType, "version", "expected 1, the only version there is");
    Session session;
    readModel(required(root, "model"), session);
    const Json& state = required(root, "state");
    requireObject(state, "state");
    session.stateJson = state.dump();
    if (const Json* avoidance = find(root, "avoidance"))
      readAvoidance(*avoidance, session.avoidance);
    if (const Json* margins = find(root, "margins")) session.margins = readMargins(*margins);
    if (const Json* view = find(root, "view")) session.view = readView(*view);
    if (const Json* scenario = find(root, "scenario")) session.scenario = readScenario(*scenario);
    return session;
  }

 private:
  const Json& required(const Json& object, const char* key) const {
    const Json* value = find(object, key);
    if (value == nullptr) fail(ErrorKind::MissingKey, key, "is missing");
    return *value;
  }

  void readModel(const Json& model, Session& session) const {
    requireObject(model, "model");
    rejectUnknownKeys(model, "model.", {"urdf", "profile", "package_paths", "base_plate"});
    if (const Json* plate = find(model, "base_plate")) session.basePlate = readBasePlate(*plate);
    session.urdf = string(required(model, "urdf"), "model.urdf");
    if (session.urdf.empty()) fail(ErrorKind::WrongType, "model.urdf", "expected the URDF's path");
    if (const Json* profile = find(model, "profile"))
      session.profile = string(*profile, "model.profile");
    if (const Json* paths = find(model, "package_paths")) {
      if (!paths->is_array())
        fail(ErrorKind::WrongType, "model.package_paths", "expected an array of folders");
      for (std::size_t i = 0; i < paths->size(); ++i)
        session.packagePaths.push_back(
            string((*paths)[i], "model.package_paths[" + std::to_string(i) + "]"));
    }
  }

  BasePlateRequest readBasePlate(const Json& plate) const {
    if (plate.is_boolean() && plate.get<bool>()) return {};
    requireObject(plate, "model.base_plate");
    rejectUnknownKeys(plate, "model.base_plate.", {"width", "depth"});
    BasePlateRequest request;
    if (const Json* width = find(plate, "width"))
      request.width = side(*width, "model.base_plate.width");
    if (const Json* depth = find(plate, "depth"))
      request.depth = side(*depth, "model.base_plate.depth");
    return request;
  }

  double side(const Json& value, const std::string& key) const {
    const double metres = number(value, key);
    if (!(metres > 0.0)) fail(ErrorKind::OutOfRange, key, "expected a positive side in metres");
    return metres;
  }

  AvoidanceScheme scheme(const Json& value, const std::string& key) const {
    const double k = number(value, key);
    if (k != 1 && k != 2 && k != 3) fail(ErrorKind::OutOfRange, key, "expected 1, 2 or 3");
    return static_cast<AvoidanceScheme>(static_cast<int>(k));
  }

  void readAvoidance(const Json& avoidance, SessionAvoidance& options) const {
    requireObject(avoidance, "avoidance");
    rejectUnknownKeys(avoidance, "avoidance.", {"scheme", "period_s"});
    if (const Json* k = find(avoidance, "scheme")) options.scheme = scheme(*k, "avoidance.scheme");
    if (const Json* period = find(avoidance, "period_s")) {
      options.period = number(*period, "avoidance.period_s");
      if (!(options.period >= kMinPeriod && options.period <= kMaxPeriod))
        fail(ErrorKind::OutOfRange, "avoidance.period_s",
             "expected a control period from 1e-6 to 1 s");
    }
  }

  // Both keys required: a session saves the margins it was edited with.
  TipOverMargins readMargins(const Json& margins) const {
    requireObject(margins, "margins");
    rejectUnknownKeys(margins, "margins.", {"tom1", "tom2"});
    TipOverMargins result;
    for (const auto& [key, value] : {std::pair{"tom1", &result.tom1}, {"tom2", &result.tom2}}) {
      const std::string name = std::string("margins.") + key;
      const Json* given = find(margins, key);
      if (given == nullptr) fail(ErrorKind::MissingKey, name, "is missing");
      *value = number(*given, name);
    }
    if (!(result.tom2 < result.tom1))
      fail(ErrorKind::OutOfRange, "margins.tom2", "expected below margins.tom1");
    return result;
  }

  SessionView readView(const Json& view) const {
    requireObject(view, "view");
    rejectUnknownKeys(view, "view.", {"target", "yaw", "pitch", "distance"});
    SessionView result;
    result.target = vec3(required(view, "target"), "view.target");
    if (const Json* yaw = find(view, "yaw")) result.yaw = number(*yaw, "view.yaw");
    if (const Json* pitch = find(view, "pitch")) result.pitch = number(*pitch, "view.pitch");
    if (const Json* distance = find(view, "distance")) {
      result.distance = number(*distance, "view.distance");
      if (!(*result.distance >= kMinViewDistance && *result.distance <= kMaxViewDistance))
        fail(ErrorKind::OutOfRange, "view.distance", "expected a distance from 1 mm to 10 km");
    }
    return result;
  }

  SessionScenario readScenario(const Json& scenario) const {
    requireObject(scenario, "scenario");
    rejectUnknownKeys(scenario, "scenario.", {"paper_case", "scheme", "lambda", "file", "time_s"});
    SessionScenario result;
    if (const Json* time = find(scenario, "time_s")) result.time = number(*time, "scenario.time_s");
    if (const Json* file = find(scenario, "file")) {
      result.file = string(*file, "scenario.file");
      if (result.file.empty())
        fail(ErrorKind::WrongType, "scenario.file", "expected the scenario file's path");
      if (find(scenario, "paper_case"))
        fail(ErrorKind::WrongType, "scenario.file", "give either file or paper_case, not both");
      const std::filesystem::path folder = std::filesystem::path(fileName_).parent_path();
      result.file = (folder / result.file).lexically_normal().string();
      return result;
    }
    const double paperCase = number(required(scenario, "paper_case"), "scenario.paper_case");
    if (paperCase != 1 && paperCase != 2 && paperCase != 3 && paperCase != 4)
      fail(ErrorKind::WrongType, "scenario.paper_case", "expected 1, 2, 3 or 4");
    result.paperCase = static_cast<int>(paperCase);
    result.scheme = scheme(required(scenario, "scheme"), "scenario.scheme");
    if (const Json* lambda = find(scenario, "lambda"))
      result.lambda = number(*lambda, "scenario.lambda");
    return result;
  }
};

}  // namespace

Session parseSessionJson(const std::string& text, const std::string& fileName) {
  return SessionReader(fileName).read(strict_json::parse(text, fileName));
}

std::string sessionJson(const Session& session) {
  nlohmann::ordered_json root;
  root["format"] = kFormat;
  root["version"] = kVersion;
  root["model"] = {{"urdf", session.urdf},
                   {"profile", session.profile},
                   {"package_paths", session.packagePaths}};
  if (session.basePlate) {
    nlohmann::ordered_json plate = nlohmann::ordered_json::object();
    if (session.basePlate->width) plate["width"] = *session.basePlate->width;
    if (session.basePlate->depth) plate["depth"] = *session.basePlate->depth;
    root["model"]["base_plate"] = plate.empty() ? nlohmann::ordered_json(true) : plate;
  }
  root["state"] = nlohmann::ordered_json::parse(session.stateJson);
  root["avoidance"] = {{"scheme", static_cast<int>(session.avoidance.scheme)},
                       {"period_s", session.avoidance.period}};
  if (session.margins)
    root["margins"] = {{"tom1", session.margins->tom1}, {"tom2", session.margins->tom2}};
  if (session.view) {
    const SessionView& v = *session.view;
    root["view"] = {{"target", array(v.target)}};
    if (v.yaw) root["view"]["yaw"] = *v.yaw;
    if (v.pitch) root["view"]["pitch"] = *v.pitch;
    if (v.distance) root["view"]["distance"] = *v.distance;
  }
  if (session.scenario) {
    const SessionScenario& s = *session.scenario;
    nlohmann::ordered_json scenario;
    if (s.paperCase != 0) {
      scenario = {{"paper_case", s.paperCase},
                  {"scheme", static_cast<int>(s.scheme)},
                  {"lambda", s.lambda}};
    } else {
      scenario = {{"file", s.file}};
    }
    scenario["time_s"] = s.time;
    root["scenario"] = scenario;
  }
  return root.dump(2) + "\n";
}

std::string stateJson(const State& state) {
  nlohmann::ordered_json object;
  object["q"] = array(state.q);
  object["qd"] = array(state.qd);
  object["qdd"] = array(state.qdd);
  object["platform"] = {{"velocity", array(state.platform.velocity)},
                        {"acceleration", array(state.platform.acceleration)}};
  object["slope_deg"] = state.slope / kDegree;
  object["heading_deg"] = state.heading / kDegree;
  object["payload"] = {{"mass", state.payload.mass}, {"com", array(state.payload.com)}};
  object["tool_wrench"] = array(state.toolWrench);
  return object.dump(2) + "\n";
}

}  // namespace tipover
