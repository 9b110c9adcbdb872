#include "flextune/server/server.hpp"

#include <csignal>
#include <functional>

#include <boost/asio/ip/address.hpp>
#include <boost/asio/post.hpp>

#include "flextune/server/listener.hpp"

namespace flextune::server {

namespace net = boost::asio;

Server::Server(ServerSettings settings)
    : context_(std::make_unique<Context>(std::move(settings))),
      io_(static_cast<int>(context_->settings.threads)),
      workers_(context_->settings.threads),
      live_workers_(context_->settings.threads),
      signals_(io_) {
  const auto address = net::ip::make_address(context_->settings.host);
  listener_ = std::make_shared<Listener>(io_, WorkerPools{workers_, live_workers_, preset_io_}, *context_,
                                        net::ip::tcp::endpoint(address, context_->settings.port));
  port_ = listener_->local_endpoint().port();
  // Sweeps run their extra tasks here rather than on threads of their own.
  context_->post_work = [this](std::function<void()> task) { net::post(workers_, std::move(task)); };
}

Server::~Server() {
  stop();
  workers_.join();
  live_workers_.join();
  preset_io_.join();
}

void Server::stop_on_signals() {
  signals_.add(SIGINT);
  signals_.add(SIGTERM);
  signals_.async_wait([this](const boost::system::error_code& ec, int /*signal*/) {
    if (!ec) stop();
  });
}

void Server::run() {
  listener_->run();
  std::vector<std::thread> threads;
  for (unsigned i = 1; i < context_->settings.threads; ++i) threads.emplace_back([this] { io_.run(); });
  io_.run();
  for (auto& t : threads) t.join();
  // Simulations still running finish; their responses are dropped with the
  // io_context's remaining handlers. A preset write in progress completes.
  workers_.join();
  live_workers_.join();
  preset_io_.join();
}

void Server::stop() {
  listener_->stop();
  io_.stop();
}

}  // namespace flextune::server
