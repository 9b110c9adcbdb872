// GET /api/v1/laws
#include "flextune/api/law_registry_json.hpp"
#include "flextune/server/handlers.hpp"
#include "flextune/server/problem.hpp"

namespace flextune::server {

Response handle_law_list(const Request& request, Context& /*context*/) {
  if (request.method() != http::verb::get && request.method() != http::verb::head) throw method_not_allowed("GET, HEAD");
  return json_response(request, api::law_registry_to_json());
}

}  // namespace flextune::server
