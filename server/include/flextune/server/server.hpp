// The whole server: an io_context run by N threads, a worker pool of N
// threads for simulations, another of N threads for live runs
// (worker_pools.hpp), one thread for preset writes (so they never wait
// behind simulations), the listener, and (optionally) SIGINT/SIGTERM
// handling for a clean shutdown.
#pragma once

#include <memory>
#include <thread>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/thread_pool.hpp>

#include "flextune/server/context.hpp"

namespace flextune::server {

class Listener;

class Server {
 public:
  /// Builds the context and binds the listening socket (throws on failure:
  /// port taken, bad address).
  explicit Server(ServerSettings settings);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  /// The bound port (the chosen one when the settings asked for 0).
  [[nodiscard]] unsigned short port() const { return port_; }
  [[nodiscard]] Context& context() { return *context_; }

  /// From now on SIGINT and SIGTERM stop the server (call before announcing
  /// the address, so a signal sent right after the announcement is caught).
  void stop_on_signals();

  /// Serves until stop() (or a signal, see stop_on_signals). Blocks; returns
  /// after every I/O thread and worker has finished.
  void run();

  /// Asks run() to return. Safe from any thread.
  void stop();

 private:
  std::unique_ptr<Context> context_;
  boost::asio::io_context io_;
  boost::asio::thread_pool workers_;
  boost::asio::thread_pool live_workers_;  ///< the laws of live runs (WorkerPools::live)
  boost::asio::thread_pool preset_io_{1};  ///< preset PUT and DELETE (atomic writes with fsync), one at a time
  std::shared_ptr<Listener> listener_;
  boost::asio::signal_set signals_;
  unsigned short port_ = 0;
};

}  // namespace flextune::server
