// GET /api/v1/presets, GET | PUT | DELETE /api/v1/presets/{name}
#include "flextune/api/document.hpp"
#include "flextune/api/scenario_json.hpp"
#include "flextune/server/handlers.hpp"
#include "flextune/server/preconditions.hpp"
#include "flextune/server/problem.hpp"
#include "flextune/server/request_checks.hpp"

namespace flextune::server {
namespace {

void require_valid_name(const std::string& name) {
  if (!is_valid_preset_name(name)) {
    throw HttpError(http::status::bad_request, "bad preset name", {{"name", name, kPresetNameRule}});
  }
}

}  // namespace

Response handle_preset_list(const Request& request, Context& context) {
  if (request.method() != http::verb::get && request.method() != http::verb::head) throw method_not_allowed("GET, HEAD");
  nlohmann::json presets = nlohmann::json::array();
  // From the store's memory: no file is read on this (I/O) thread.
  for (const auto& preset : context.presets.list()) {
    presets.push_back(
        {{"name", preset.name}, {"builtin", preset.builtin}, {"etag", preset.etag}, {"description", preset.description}});
  }
  return json_response(request, {{"presets", std::move(presets)}});
}

Response handle_preset_get(const Request& request, Context& context, const std::string& name) {
  require_valid_name(name);
  const auto preset = context.presets.find(name);
  if (!preset) throw HttpError(http::status::not_found, "no preset named \"" + name + "\"");
  Response response(http::status::ok, request.version());
  response.set(http::field::etag, preset->etag);
  response.set(http::field::cache_control, "no-cache");
  if (const auto it = request.find(http::field::if_none_match);
      it != request.end() && etag_list_matches(to_std(it->value()), preset->etag)) {
    response.result(http::status::not_modified);
    return response;
  }
  response.set(http::field::content_type, "application/json");
  response.body() = preset->content;
  response.prepare_payload();
  return response;
}

Response handle_preset_put(const Request& request, Context& context, const std::string& name) {
  require_valid_name(name);
  // Before parsing: the store refuses the same limit as stored (indented).
  if (request.body().size() > kMaxPresetBytes) {
    const std::string limit = std::to_string(kMaxPresetBytes);
    throw HttpError(http::status::payload_too_large, "the preset is larger than " + limit + " bytes",
                    {{"(body)", std::to_string(request.body().size()) + " bytes", "must be at most " + limit + " bytes (a preset)"}});
  }
  const nlohmann::json document = parse_json_body(request);
  // Only a scenario that api accepts is ever stored (422 with every issue otherwise).
  (void)api::scenario_from_json(document, context.robots);
  const std::string content = document.dump(2) + "\n";
  std::string etag;
  const PutOutcome outcome = context.presets.put(name, content, Preconditions::from_request(request), etag);
  Response response = json_response(request, {{"name", name}, {"builtin", false}, {"etag", etag}},
                                    outcome == PutOutcome::created ? http::status::created : http::status::ok);
  response.set(http::field::etag, etag);
  response.set(http::field::location, std::string(kApiPrefix) + "/presets/" + name);
  return response;
}

Response handle_preset_delete(const Request& request, Context& context, const std::string& name) {
  require_valid_name(name);
  context.presets.remove(name, Preconditions::from_request(request));
  Response response(http::status::no_content, request.version());
  return response;
}

}  // namespace flextune::server
