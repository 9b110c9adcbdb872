// POST /api/v1/identification/{geometric|dynamic|modal}: identification of
// the robot model from a text/csv body (formats in docs/identification.md).
#pragma once

#include <string>

#include "flextune/server/context.hpp"
#include "flextune/server/http.hpp"
#include "flextune/server/request_target.hpp"

namespace flextune::server {

/// `kind` is the last path segment. Query: base=<robot id> (default
/// scara-s600), id=<identified robot id>; dynamic also torque_constant_1,
/// torque_constant_2 (N m/A, required), cutoff_Hz, order,
/// min_speed_rad_per_s and points (per plotted series).
Response handle_identification(const Request& request, Context& context, const RequestTarget& target,
                               const std::string& kind);

}  // namespace flextune::server
