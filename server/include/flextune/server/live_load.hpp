// How much live computation the server has: laws waiting for a live worker
// and laws being computed, over every session. GET /api/v1/health reports
// both beside the REST slots.
#pragma once

#include <atomic>
#include <cstddef>

namespace flextune::server::live {

struct LiveLoad {
  std::atomic<std::size_t> laws_waiting{0};
  std::atomic<std::size_t> laws_computing{0};
};

}  // namespace flextune::server::live
