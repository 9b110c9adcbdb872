#include "flextune/server/listener.hpp"

#include <algorithm>

#include <boost/asio/strand.hpp>
#include <boost/beast/core/bind_handler.hpp>

#include "flextune/server/http_session.hpp"

namespace flextune::server {

namespace net = boost::asio;
using tcp = net::ip::tcp;

Listener::Listener(net::io_context& io, WorkerPools pools, Context& context, const tcp::endpoint& endpoint)
    : io_(io), pools_(pools), context_(context), acceptor_(net::make_strand(io)), retry_timer_(acceptor_.get_executor()) {
  acceptor_.open(endpoint.protocol());
  acceptor_.set_option(net::socket_base::reuse_address(true));
  acceptor_.bind(endpoint);
  acceptor_.listen(net::socket_base::max_listen_connections);
}

void Listener::run() { do_accept(); }

void Listener::stop() {
  net::post(acceptor_.get_executor(), [self = shared_from_this()] {
    boost::system::error_code ec;
    self->acceptor_.close(ec);
    self->retry_timer_.cancel();
  });
}

tcp::endpoint Listener::local_endpoint() const { return acceptor_.local_endpoint(); }

void Listener::do_accept() {
  // Each connection gets its own strand.
  acceptor_.async_accept(net::make_strand(io_),
                         boost::beast::bind_front_handler(&Listener::on_accept, shared_from_this()));
}

void Listener::on_accept(boost::system::error_code ec, tcp::socket socket) {
  if (ec == net::error::operation_aborted || !acceptor_.is_open()) return;
  if (ec) return back_off(ec);  // an error on one accept (EMFILE...) does not stop the server
  accept_delay_ = kFirstAcceptDelay;
  start_session(std::move(socket));
  do_accept();
}

void Listener::back_off(boost::system::error_code ec) {
  // Logged once per run of failures, not once per retry.
  if (accept_delay_ == kFirstAcceptDelay) {
    context_.log->warn("accept failed ({}); retrying after {} ms, then less often, up to every {} ms", ec.message(),
                       accept_delay_.count(), kLongestAcceptDelay.count());
  }
  retry_timer_.expires_after(accept_delay_);
  accept_delay_ = std::min(2 * accept_delay_, kLongestAcceptDelay);
  retry_timer_.async_wait([self = shared_from_this()](boost::system::error_code wait_ec) {
    if (!wait_ec && self->acceptor_.is_open()) self->do_accept();
  });
}

void Listener::start_session(tcp::socket socket) {
  if (auto place = context_.connection_slots.try_acquire()) {
    std::make_shared<HttpSession>(std::move(socket), pools_, context_, std::move(*place))->run();
    return;
  }
  // Over the cap: read the request and answer 503, so the client learns why;
  // beyond the few refusals at a time, closed unanswered (socket's destructor).
  if (auto refusal = context_.refusal_slots.try_acquire()) {
    std::make_shared<HttpSession>(std::move(socket), pools_, context_, std::move(*refusal),
                                  HttpSession::Admission::over_capacity)
        ->run();
  }
}

}  // namespace flextune::server
