// The one entry point for a request (Beast's handle_request): routes by path
// and method to a handler and turns every exception into a problem response,
// so a bad request can never take the server down.
#pragma once

#include <cstddef>

#include "flextune/server/context.hpp"
#include "flextune/server/http.hpp"
#include "flextune/server/request_target.hpp"

namespace flextune::server {

/// Where a request must run.
enum class Work {
  io_thread,     ///< cheap: answered on the connection's strand
  preset_write,  ///< a preset PUT or DELETE (fsync): on the preset pool, at most kMaxQueuedPresetWrites (429 beyond)
  simulation,    ///< on the worker pool, holding a simulation slot (429 when none)
  /// on the worker pool, holding an analysis slot (429 when none): a linear
  /// analysis takes milliseconds, so the page asks for one with every
  /// settings change beside its previews, which may hold every simulation slot
  analysis,
};

/// Preset writes running or waiting for the preset pool's one thread; one
/// more gets 429. Each takes a few milliseconds (two fsyncs), so the last
/// waits well under a second.
inline constexpr std::size_t kMaxQueuedPresetWrites = 16;

/// Classifies a request by its method and parsed target without running it.
Work work_kind(http::verb method, const RequestTarget& target);
/// The same, parsing the request's target (io_thread when it is malformed).
Work work_kind(const Request& request);

/// A RunControl that never stops anything (a request run without a client
/// to lose or a deadline: tests, fuzzers).
const RunControl& unlimited_run();

/// Answers any request: static files, or the API under /api/v1. The
/// simulations it runs stop when `control` does (its client left, or its
/// deadline passed).
/// `target` is the request's target as parse_request_target gave it: the
/// session parses it once for its own checks and for this.
Response handle_request(const Request& request, const RequestTarget& target, Context& context,
                        const RunControl& control = unlimited_run());
/// The same, parsing the target first (400 when it is malformed): for
/// callers without a session (tests, fuzzers).
Response handle_request(const Request& request, Context& context, const RunControl& control = unlimited_run());

}  // namespace flextune::server
