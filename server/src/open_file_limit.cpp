#include "flextune/server/open_file_limit.hpp"

#include <sys/resource.h>

namespace flextune::server {

std::uint64_t raise_open_file_limit() {
  rlimit limit{};
  if (::getrlimit(RLIMIT_NOFILE, &limit) != 0) return 0;
  if (limit.rlim_cur < limit.rlim_max) {
    rlimit raised = limit;
    raised.rlim_cur = limit.rlim_max;
    // Refused when the hard limit is above the kernel's nr_open (an
    // unlimited hard limit); the soft limit in force is then returned.
    if (::setrlimit(RLIMIT_NOFILE, &raised) == 0) limit = raised;
  }
  return limit.rlim_cur;
}

}  // namespace flextune::server
