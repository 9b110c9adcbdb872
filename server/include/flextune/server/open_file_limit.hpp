// The process's limit of open file descriptors (RLIMIT_NOFILE). Every
// connection holds one; many systems start programs with a soft limit of
// 1024 under a far higher hard limit, so the server raises its own.
#pragma once

#include <cstdint>

namespace flextune::server {

/// Raises the soft limit to the hard one (a process may, without
/// privilege) and returns the soft limit in force afterwards.
std::uint64_t raise_open_file_limit();

}  // namespace flextune::server
