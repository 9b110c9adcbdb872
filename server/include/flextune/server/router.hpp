// The one entry point for a request (Beast's handle_request): routes by path
// and method to a handler and turns every exception into a problem response,
// so a bad request can never take the server down.
#pragma once

#include "flextune/server/context.hpp"
#include "flextune/server/http.hpp"

namespace flextune::server {

/// Where a request must run.
enum class Work {
  io_thread,   ///< cheap: answered on the connection's strand
  blocking,    ///< file writes with fsync: on the worker pool, no slot
  simulation,  ///< on the worker pool, holding a simulation slot (429 when none)
};

/// Classifies a request without running it.
Work work_kind(const Request& request);

/// Answers any request: static files, or the API under /api/v1.
Response handle_request(const Request& request, Context& context);

}  // namespace flextune::server
