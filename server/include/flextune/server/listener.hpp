// Accepts connections and starts one HttpSession each, every session on its
// own strand (Beast's advanced server: do_accept / on_accept). Each
// connection takes one of the context's connection places; beyond them it
// is answered 503 (see ServerSettings::max_connections). After a failed
// accept (out of file descriptors: EMFILE, ENFILE) the next waits, 50 ms
// doubling to 1 s: retried at once it fails at once, spinning a core while
// the pending connections wait in the kernel's backlog anyway.
#pragma once

#include <chrono>
#include <memory>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/thread_pool.hpp>

#include "flextune/server/context.hpp"
#include "flextune/server/worker_pools.hpp"

namespace flextune::server {

class Listener : public std::enable_shared_from_this<Listener> {
 public:
  static constexpr std::chrono::milliseconds kFirstAcceptDelay{50};
  static constexpr std::chrono::milliseconds kLongestAcceptDelay{1000};

  /// Opens, binds and listens; throws boost::system::system_error on failure.
  Listener(boost::asio::io_context& io, WorkerPools pools, Context& context,
           const boost::asio::ip::tcp::endpoint& endpoint);

  void run();
  /// Closes the acceptor; sessions already running finish their request.
  void stop();
  [[nodiscard]] boost::asio::ip::tcp::endpoint local_endpoint() const;

 private:
  void do_accept();
  void on_accept(boost::system::error_code ec, boost::asio::ip::tcp::socket socket);
  void back_off(boost::system::error_code ec);
  void start_session(boost::asio::ip::tcp::socket socket);

  boost::asio::io_context& io_;
  WorkerPools pools_;
  Context& context_;
  boost::asio::ip::tcp::acceptor acceptor_;
  boost::asio::steady_timer retry_timer_;  ///< the wait after a failed accept
  std::chrono::milliseconds accept_delay_ = kFirstAcceptDelay;  ///< the next wait after a failure
};

}  // namespace flextune::server
