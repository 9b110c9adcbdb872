// Degrees in JSON, radians in the engine. Internal to flextune_api.
#pragma once

namespace flextune::api::detail {

/// deg * kDegToRad: the one conversion the parser applies (rad).
double degrees_to_radians(double degrees);

/// The degree value d for which degrees_to_radians(d) == radians exactly,
/// choosing the shortest decimal among the candidates so that a value read
/// from a file ("386") is written back as it was. Falls back to
/// radians / kDegToRad when no double maps back exactly (deg).
double radians_to_degrees(double radians);

}  // namespace flextune::api::detail
