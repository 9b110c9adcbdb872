// Accepts connections and starts one HttpSession each, every session on its
// own strand (Beast's advanced server: do_accept / on_accept).
#pragma once

#include <memory>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/thread_pool.hpp>

#include "flextune/server/context.hpp"

namespace flextune::server {

class Listener : public std::enable_shared_from_this<Listener> {
 public:
  /// Opens, binds and listens; throws boost::system::system_error on failure.
  /// `workers` run simulations, `preset_io` writes presets.
  Listener(boost::asio::io_context& io, boost::asio::thread_pool& workers, boost::asio::thread_pool& preset_io,
           Context& context, const boost::asio::ip::tcp::endpoint& endpoint);

  void run();
  /// Closes the acceptor; sessions already running finish their request.
  void stop();
  [[nodiscard]] boost::asio::ip::tcp::endpoint local_endpoint() const;

 private:
  void do_accept();
  void on_accept(boost::system::error_code ec, boost::asio::ip::tcp::socket socket);

  boost::asio::io_context& io_;
  boost::asio::thread_pool& workers_;
  boost::asio::thread_pool& preset_io_;
  Context& context_;
  boost::asio::ip::tcp::acceptor acceptor_;
};

}  // namespace flextune::server
