#include "connection.hpp"

#include <poll.h>
#include <sys/socket.h>

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/write.hpp>
#include <boost/beast/http.hpp>

namespace flextune::server::test {

namespace beast = boost::beast;
namespace net = boost::asio;

// Beast's tcp_stream applies expires_after to asynchronous operations only,
// so every step here is asynchronous and run to its end on this io_context.
namespace {

template <class Start>
beast::error_code run_until_done(net::io_context& io, Start&& start) {
  beast::error_code result = net::error::would_block;
  start([&result](beast::error_code ec, std::size_t = 0) { result = ec; });
  io.restart();
  io.run();
  return result;
}

}  // namespace

Connection::Connection(unsigned short port, std::chrono::milliseconds timeout) : stream_(io_), timeout_(timeout) {
  stream_.expires_after(timeout_);
  const net::ip::tcp::endpoint endpoint(net::ip::make_address("127.0.0.1"), port);
  const auto ec = run_until_done(io_, [&](auto done) {
    stream_.async_connect(endpoint, [done](beast::error_code e) mutable { done(e); });
  });
  if (ec) throw boost::system::system_error(ec, "connect");
}

Response Connection::round_trip(Request request) {
  if (request.find(http::field::host) == request.end()) request.set(http::field::host, "127.0.0.1");
  request.keep_alive(true);
  stream_.expires_after(timeout_);
  auto ec = run_until_done(io_, [&](auto done) { http::async_write(stream_, request, done); });
  if (ec) throw boost::system::system_error(ec, "write");
  http::response_parser<http::string_body> parser;
  parser.body_limit(64u << 20);
  if (request.method() == http::verb::head) parser.skip(true);
  stream_.expires_after(timeout_);
  ec = run_until_done(io_, [&](auto done) { http::async_read(stream_, buffer_, parser, done); });
  if (ec) throw boost::system::system_error(ec, "read");
  return parser.release();
}

bool Connection::send_raw(std::string_view bytes) {
  stream_.expires_after(timeout_);
  const auto ec = run_until_done(
      io_, [&](auto done) { net::async_write(stream_, net::buffer(bytes.data(), bytes.size()), done); });
  return !ec;
}

std::optional<Response> Connection::read_response(std::chrono::milliseconds timeout) {
  http::response_parser<http::string_body> parser;
  parser.body_limit(64u << 20);
  stream_.expires_after(timeout);
  const auto ec = run_until_done(io_, [&](auto done) { http::async_read(stream_, buffer_, parser, done); });
  if (ec) return std::nullopt;
  return parser.release();
}

bool Connection::closed_by_server(std::chrono::milliseconds timeout) {
  // Reads (and drops) whatever comes until EOF, a reset or the deadline.
  stream_.expires_after(timeout);
  char scratch[4096];
  for (;;) {
    const auto ec = run_until_done(io_, [&](auto done) { stream_.async_read_some(net::buffer(scratch), done); });
    if (ec == beast::error::timeout) return false;
    if (ec) return true;  // eof, connection_reset
  }
}

bool Connection::ended_within(std::chrono::milliseconds timeout) {
  const int fd = stream_.socket().native_handle();
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    pollfd p{fd, POLLIN | POLLRDHUP, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(left.count()));
    if (ready < 0) return true;
    if (ready == 0) return false;
    char scratch[4096];
    const ssize_t n = ::recv(fd, scratch, sizeof scratch, MSG_DONTWAIT);
    if (n <= 0) return true;  // 0: EOF; < 0: reset
  }
}

void Connection::reset() {
  beast::error_code ec;
  stream_.socket().set_option(net::socket_base::linger(true, 0), ec);
  stream_.socket().close(ec);
}

}  // namespace flextune::server::test
