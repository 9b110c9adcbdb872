// GET /api/v1/health: liveness, how busy the simulation workers are (the
// REST slots, and the live runs' laws on their own pool, worker_pools.hpp),
// and how many connections are open against the cap.
#include "flextune/server/handlers.hpp"
#include "flextune/server/problem.hpp"

namespace flextune::server {

Response handle_health(const Request& request, Context& context) {
  if (request.method() != http::verb::get && request.method() != http::verb::head) throw method_not_allowed("GET, HEAD");
  return json_response(request, {{"status", "ok"},
                                 {"version", "0.1.0"},
                                 {"simulations_in_progress", context.simulation_slots.in_use()},
                                 {"max_concurrent_simulations", context.simulation_slots.capacity()},
                                 {"live_sessions", context.live_slots.in_use()},
                                 {"max_live_sessions", context.live_slots.capacity()},
                                 {"live_laws_computing", context.live_load.laws_computing.load()},
                                 {"live_laws_waiting", context.live_load.laws_waiting.load()},
                                 {"live_workers", context.settings.threads},
                                 {"request_budget_s", context.settings.request_budget_s},
                                 {"open_connections", context.connection_slots.in_use()},
                                 {"max_connections", context.connection_slots.capacity()}});
}

}  // namespace flextune::server
