#include "http_client.hpp"

#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>

#include "test_support.hpp"

namespace flextune::server::test {

namespace beast = boost::beast;
namespace net = boost::asio;

Response send_request(unsigned short port, Request request, std::chrono::seconds timeout) {
  net::io_context io;
  beast::tcp_stream stream(io);
  stream.expires_after(timeout);
  stream.connect(net::ip::tcp::endpoint(net::ip::make_address("127.0.0.1"), port));
  if (request.find(http::field::host) == request.end()) request.set(http::field::host, "127.0.0.1");
  request.keep_alive(false);
  http::write(stream, request);
  beast::flat_buffer buffer;
  http::response_parser<http::string_body> parser;
  parser.body_limit(256u << 20);
  if (request.method() == http::verb::head) parser.skip(true);
  http::read(stream, buffer, parser);
  beast::error_code ec;
  stream.socket().shutdown(net::ip::tcp::socket::shutdown_both, ec);
  return parser.release();
}

Response send(unsigned short port, http::verb method, const std::string& target, const std::string& body,
              const std::string& content_type) {
  return send_request(port, make_request(method, target, body, content_type));
}

}  // namespace flextune::server::test
