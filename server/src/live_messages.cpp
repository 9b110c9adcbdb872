#include "flextune/server/live_messages.hpp"

#include <array>
#include <cmath>
#include <set>

#include "flextune/api/document.hpp"
#include "flextune/api/value_text.hpp"

namespace flextune::server::live {

namespace {

using nlohmann::json;

struct CommandSpec {
  const char* name;
  CommandKind kind;
  std::set<std::string> keys;  ///< allowed besides v, type and id
};

const std::array<CommandSpec, 7>& command_specs() {
  static const std::array<CommandSpec, 7> kSpecs{{
      {"start", CommandKind::start, {"scenario", "preset", "speed", "fps", "max_points_per_frame"}},
      {"update", CommandKind::update, {"patch"}},
      {"pause", CommandKind::pause, {}},
      {"resume", CommandKind::resume, {}},
      {"restart", CommandKind::restart, {}},
      {"stop", CommandKind::stop, {}},
      {"speed", CommandKind::speed, {"speed"}},
  }};
  return kSpecs;
}

std::string type_names() {
  std::string names;
  for (const auto& spec : command_specs()) names += (names.empty() ? "" : ", ") + std::string(spec.name);
  return names;
}

std::string allowed_keys(const CommandSpec& spec) {
  std::string names = "v, type, id";
  for (const auto& key : spec.keys) names += ", " + key;
  return names;
}

std::optional<int> read_integer(const json& message, const char* key, int low, int high, IssueCollector& issues) {
  if (!message.contains(key)) return std::nullopt;
  const json& value = message.at(key);
  const std::string range = "must be an integer in [" + std::to_string(low) + ", " + std::to_string(high) + "]";
  if (!value.is_number()) {
    issues.add(key, api::json_text(value), range);
    return std::nullopt;
  }
  const double number = value.get<double>();
  if (!(number >= low && number <= high) || std::floor(number) != number) {
    issues.add(key, api::json_text(value), range);
    return std::nullopt;
  }
  return static_cast<int>(number);
}

std::optional<PlaybackSpeed> read_speed(const json& message, IssueCollector& issues) {
  if (!message.contains("speed")) return std::nullopt;
  const json& value = message.at("speed");
  const std::string rule = "must be a number in [" + format_number(LiveLimits::kMinSpeed) + ", " +
                           format_number(LiveLimits::kMaxSpeed) + "] (times real time) or \"max\"";
  if (value.is_string() && value.get<std::string>() == "max") return PlaybackSpeed{true, 1.0};
  if (value.is_number()) {
    const double factor = value.get<double>();
    if (factor >= LiveLimits::kMinSpeed && factor <= LiveLimits::kMaxSpeed) return PlaybackSpeed{false, factor};
  }
  issues.add("speed", api::json_text(value), rule);
  return std::nullopt;
}

/// The id, when the message has a valid one; invalid ids are reported.
std::string read_id(const json& message, IssueCollector* issues) {
  if (!message.contains("id")) return {};
  const json& value = message.at("id");
  if (value.is_string() && value.get<std::string>().size() <= LiveLimits::kMaxIdLength) return value.get<std::string>();
  if (issues) issues->add("id", api::json_text(value), "must be a string of at most " + std::to_string(LiveLimits::kMaxIdLength) + " characters");
  return {};
}

/// Throws the collected issues, answering `id`.
void throw_if_any(IssueCollector& issues, const std::string& id) {
  try {
    issues.throw_if_any();
  } catch (const ValidationError& e) {
    throw LiveMessageError(e.issues(), id);
  }
}

}  // namespace

const char* command_name(CommandKind kind) {
  for (const auto& spec : command_specs()) {
    if (spec.kind == kind) return spec.name;
  }
  return "unknown";
}

LiveCommand parse_live_command(std::string_view text) {
  if (text.size() > LiveLimits::kMaxMessageBytes) {
    throw LiveMessageError({{"(message)", std::to_string(text.size()) + " bytes",
                             "must be at most " + std::to_string(LiveLimits::kMaxMessageBytes) + " bytes"}},
                           {});
  }
  json message;
  try {
    message = api::parse_json_document(text, "(message)");
  } catch (const ValidationError& e) {
    throw LiveMessageError(e.issues(), {});
  }
  if (!message.is_object()) {
    throw LiveMessageError({{"(message)", api::json_text(message), "must be a JSON object"}}, {});
  }
  IssueCollector issues;
  const std::string id = read_id(message, &issues);
  if (!message.contains("v")) {
    issues.add("v", "(missing)", "is required (the protocol version, " + std::to_string(kProtocolVersion) + ")");
  } else if (message.at("v") != json(kProtocolVersion)) {
    issues.add("v", api::json_text(message.at("v")), "must be " + std::to_string(kProtocolVersion) + " (the protocol version)");
  }
  const CommandSpec* spec = nullptr;
  if (!message.contains("type")) {
    issues.add("type", "(missing)", "is required; one of: " + type_names());
  } else {
    const json& type = message.at("type");
    for (const auto& candidate : command_specs()) {
      if (type.is_string() && type.get<std::string>() == candidate.name) spec = &candidate;
    }
    if (!spec) issues.add("type", api::json_text(type), "must be one of: " + type_names());
  }
  throw_if_any(issues, id);

  LiveCommand command;
  command.kind = spec->kind;
  command.id = id;
  for (const auto& [key, value] : message.items()) {
    if (key != "v" && key != "type" && key != "id" && !spec->keys.contains(key)) {
      // An empty key still needs a name in the error.
      const std::string shown_key = key.empty() ? "\"\"" : key;
      issues.add(shown_key, shown_key, "unknown field for \"" + std::string(spec->name) + "\"; allowed: " + allowed_keys(*spec));
    }
  }
  switch (spec->kind) {
    case CommandKind::start: {
      const bool has_scenario = message.contains("scenario");
      const bool has_preset = message.contains("preset");
      if (has_scenario == has_preset) {
        issues.add("scenario", has_scenario ? "(with preset)" : "(missing)", "give exactly one of scenario and preset");
      } else if (has_scenario) {
        if (message.at("scenario").is_object()) {
          command.scenario = message.at("scenario");
        } else {
          issues.add("scenario", api::json_text(message.at("scenario")), "must be an object (a scenario)");
        }
      } else if (message.at("preset").is_string()) {
        command.preset = message.at("preset").get<std::string>();
      } else {
        issues.add("preset", api::json_text(message.at("preset")), "must be a string (a preset's name)");
      }
      command.speed = read_speed(message, issues);
      command.fps = read_integer(message, "fps", LiveLimits::kMinFps, LiveLimits::kMaxFps, issues);
      command.max_points_per_frame = read_integer(message, "max_points_per_frame", LiveLimits::kMinPointsPerFrame,
                                                  LiveLimits::kMaxPointsPerFrame, issues);
      break;
    }
    case CommandKind::update:
      if (!message.contains("patch")) {
        issues.add("patch", "(missing)", "is required (a JSON Merge Patch of the scenario)");
      } else if (!message.at("patch").is_object()) {
        issues.add("patch", api::json_text(message.at("patch")), "must be an object (a JSON Merge Patch of the scenario)");
      } else {
        command.patch = message.at("patch");
      }
      break;
    case CommandKind::speed:
      command.speed = read_speed(message, issues);
      if (!message.contains("speed")) issues.add("speed", "(missing)", "is required");
      break;
    case CommandKind::pause:
    case CommandKind::resume:
    case CommandKind::restart:
    case CommandKind::stop:
      break;
  }
  throw_if_any(issues, id);
  return command;
}

}  // namespace flextune::server::live
