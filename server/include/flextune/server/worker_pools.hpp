// The thread pools work leaves the I/O threads for, owned by Server and
// handed to every connection. Live runs have a pool of their own: on the
// REST pool, two live sessions of 16 laws queued 32 law computations ahead of
// every REST simulation (a 0.2 s run waited 11 to 15 s, issue 12 item 4).
#pragma once

#include <boost/asio/thread_pool.hpp>

namespace flextune::server {

struct WorkerPools {
  boost::asio::thread_pool& requests;  ///< REST simulations, sweeps and fits
  boost::asio::thread_pool& live;      ///< the laws of live runs
  boost::asio::thread_pool& presets;   ///< preset PUT and DELETE (fsync), so they never wait behind simulations
};

}  // namespace flextune::server
