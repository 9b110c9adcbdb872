// GET /api/v1/health: liveness, how busy the simulation workers are, and
// how many connections are open against the cap.
#include "flextune/server/handlers.hpp"
#include "flextune/server/problem.hpp"

namespace flextune::server {

Response handle_health(const Request& request, Context& context) {
  if (request.method() != http::verb::get && request.method() != http::verb::head) throw method_not_allowed("GET, HEAD");
  return json_response(request, {{"status", "ok"},
                                 {"version", "0.1.0"},
                                 {"simulations_in_progress", context.simulation_slots.in_use()},
                                 {"max_concurrent_simulations", context.simulation_slots.capacity()},
                                 {"open_connections", context.connection_slots.in_use()},
                                 {"max_connections", context.connection_slots.capacity()}});
}

}  // namespace flextune::server
