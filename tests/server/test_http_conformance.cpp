// HTTP/1.1 conformance over the wire, against the binary (issue 12, item 10): an absolute-form
// target is served as its origin-form, its host checked in place of Host
// (RFC 9112 section 3.2.2); a Transfer-Encoding whose last coding is not
// chunked gets 400 and the close, never a body read as empty with the rest
// taken for the next request (section 6.3).
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <string>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/write.hpp>
#include <gtest/gtest.h>

#include "flextune/server/request_target.hpp"
#include "flextune/server/transfer_coding.hpp"
#include "http_client.hpp"
#include "server_process.hpp"
#include "test_support.hpp"

namespace flextune::server::test {
namespace {

using http::status;
using http::verb;

/// Everything the server sends in answer to `text` until it closes, or
/// until `timeout` passes with nothing more (a kept-alive connection).
struct Exchange {
  std::string received;
  bool closed = false;  ///< the server ended the connection
};

Exchange exchange(unsigned short port, const std::string& text,
                  std::chrono::milliseconds timeout = std::chrono::milliseconds(1500)) {
  boost::asio::io_context io;
  boost::asio::ip::tcp::socket socket(io);
  socket.connect({boost::asio::ip::make_address("127.0.0.1"), port});
  boost::system::error_code ignored;
  boost::asio::write(socket, boost::asio::buffer(text), ignored);  // the server may close before all of it is read
  Exchange result;
  pollfd fd{socket.native_handle(), POLLIN, 0};
  char buffer[4096];
  while (::poll(&fd, 1, static_cast<int>(timeout.count())) == 1) {
    const ssize_t n = ::recv(fd.fd, buffer, sizeof buffer, 0);
    if (n <= 0) {
      result.closed = true;
      break;
    }
    result.received.append(buffer, static_cast<std::size_t>(n));
  }
  return result;
}

std::size_t count_of(const std::string& text, const std::string& part) {
  std::size_t count = 0;
  for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++count;
  return count;
}

TEST(RequestTarget, AnAbsoluteFormTargetGivesTheOriginFormAndItsAuthority) {
  const auto t = parse_request_target("http://127.0.0.1:8080/api/v1/modal?q2=45&robot=a%2Db");
  ASSERT_TRUE(t);
  EXPECT_EQ(t->path, "/api/v1/modal");
  EXPECT_EQ(t->query.at("robot"), "a-b");
  EXPECT_EQ(t->authority, "127.0.0.1:8080");
  EXPECT_EQ(parse_request_target("HTTP://LocalHost:9")->path, "/");  // the scheme in any case, an empty path
  EXPECT_EQ(parse_request_target("http://[::1]:9?x=1")->query.at("x"), "1");
  EXPECT_EQ(parse_request_target("/api/v1/health")->authority, "");
  EXPECT_FALSE(parse_request_target("http:///api/v1/health"));  // no host
  EXPECT_FALSE(parse_request_target("http://user@127.0.0.1/"));  // userinfo (RFC 9110 section 4.2.4)
  EXPECT_FALSE(parse_request_target("http://127.0.0.1/%4"));
}

Request with_transfer_encoding(const std::string& value, unsigned version = 11) {
  Request request(verb::post, "/api/v1/simulations", version);
  request.set(http::field::transfer_encoding, value);
  return request;
}

std::optional<status> coding_refusal(const Request& request) {
  const auto error = transfer_coding_refusal(request);
  return error ? std::optional(error->status()) : std::nullopt;
}

TEST(TransferCoding, OnlyChunkedOnceAndLastIsDecoded) {
  EXPECT_EQ(coding_refusal(Request(verb::post, "/", 11)), std::nullopt);
  EXPECT_EQ(coding_refusal(with_transfer_encoding("chunked")), std::nullopt);
  EXPECT_EQ(coding_refusal(with_transfer_encoding("Chunked")), std::nullopt);
  EXPECT_EQ(coding_refusal(with_transfer_encoding("chunked ,")), std::nullopt);  // empty list elements do not count
  for (const std::string value : {"chunked, identity", "identity", "gzip", "chunked, chunked", ""}) {
    EXPECT_EQ(coding_refusal(with_transfer_encoding(value)), status::bad_request) << value;
  }
  EXPECT_EQ(coding_refusal(with_transfer_encoding("gzip, chunked")), status::not_implemented);
  EXPECT_EQ(coding_refusal(with_transfer_encoding("chunked", 10)), status::bad_request);  // RFC 9112 section 6.1
  // Two fields are one list: "chunked" then "identity" ends with identity.
  Request two = with_transfer_encoding("chunked");
  two.insert(http::field::transfer_encoding, "identity");
  EXPECT_EQ(coding_refusal(two), status::bad_request);
  const auto error = transfer_coding_refusal(with_transfer_encoding("chunked, identity"));
  ASSERT_TRUE(error);
  ASSERT_EQ(error->issues().size(), 1u);
  EXPECT_EQ(error->issues()[0].field, "Transfer-Encoding");
  EXPECT_EQ(error->issues()[0].value, "chunked, identity");
  EXPECT_EQ(error->issues()[0].limit, "must be chunked, once and last (RFC 9112 section 6.3)");
}

TEST(HttpConformance, AnAbsoluteFormTargetIsServedAndItsHostReplacesHost) {
  TemporaryDirectory data;
  ServerProcess server(data.path(), {"--threads", "2"});
  const std::string port = std::to_string(server.port());
  const std::string host = "Host: 127.0.0.1:" + port + "\r\n";
  const auto health = exchange(server.port(), "GET http://127.0.0.1:" + port + "/api/v1/health HTTP/1.1\r\n" + host +
                                                  "Connection: close\r\n\r\n");
  EXPECT_TRUE(health.received.starts_with("HTTP/1.1 200 OK\r\n")) << health.received;
  EXPECT_NE(health.received.find("\"status\":\"ok\""), std::string::npos);
  const auto preset = exchange(server.port(), "GET http://localhost:" + port + "/api/v1/presets/paper-table4?x=1 HTTP/1.1\r\n" +
                                                  host + "Connection: close\r\n\r\n");
  EXPECT_TRUE(preset.received.starts_with("HTTP/1.1 200 OK\r\n")) << preset.received;
  // The target's host is the one checked: a good Host does not save a rebound target.
  const auto rebound = exchange(server.port(), "PUT http://evil.example:" + port + "/api/v1/presets/rebound HTTP/1.1\r\n" +
                                                   host + "Content-Type: application/json\r\nContent-Length: 2\r\n"
                                                   "Connection: close\r\n\r\n{}");
  EXPECT_TRUE(rebound.received.starts_with("HTTP/1.1 421 Misdirected Request\r\n")) << rebound.received;
  EXPECT_NE(rebound.received.find("\"field\":\"target\""), std::string::npos) << rebound.received;
  // And the other way round: the target names this server, Host does not.
  const auto named = exchange(server.port(), "GET http://127.0.0.1:" + port + "/api/v1/health HTTP/1.1\r\n"
                                                 "Host: evil.example\r\nConnection: close\r\n\r\n");
  EXPECT_TRUE(named.received.starts_with("HTTP/1.1 200 OK\r\n")) << named.received;
  // Host is still required once (RFC 9112 section 3.2).
  const auto no_host = exchange(server.port(), "GET http://127.0.0.1:" + port + "/api/v1/health HTTP/1.1\r\nConnection: close\r\n\r\n");
  EXPECT_TRUE(no_host.received.starts_with("HTTP/1.1 400 Bad Request\r\n")) << no_host.received;
}

TEST(HttpConformance, ChunkedNotLastIs400AndTheCloseWithNothingReadAsTheNextRequest) {
  TemporaryDirectory data;
  ServerProcess server(data.path(), {"--threads", "2"});
  // The "body" is a whole second request: read as an empty body, it would
  // be answered (stored) as the next request on the connection.
  const std::string smuggled = "PUT /api/v1/presets/smuggled HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
                               "Content-Length: " + std::to_string(preset_text("paper-table4").size()) + "\r\n\r\n" +
                               preset_text("paper-table4");
  for (const std::string coding : {"chunked, identity", "identity", "chunked, chunked"}) {
    SCOPED_TRACE(coding);
    const auto reply = exchange(server.port(), "GET /api/v1/health HTTP/1.1\r\nHost: 127.0.0.1\r\nTransfer-Encoding: " + coding +
                                                   "\r\n\r\n" + smuggled);
    EXPECT_TRUE(reply.received.starts_with("HTTP/1.1 400 Bad Request\r\n")) << reply.received;
    EXPECT_NE(reply.received.find("\"field\":\"Transfer-Encoding\""), std::string::npos) << reply.received;
    EXPECT_EQ(count_of(reply.received, "HTTP/1.1 "), 1u) << reply.received;
    EXPECT_TRUE(reply.closed);
  }
  const auto gzip = exchange(server.port(), "POST /api/v1/simulations HTTP/1.1\r\nHost: 127.0.0.1\r\n"
                                            "Transfer-Encoding: gzip, chunked\r\n\r\n0\r\n\r\n");
  EXPECT_TRUE(gzip.received.starts_with("HTTP/1.1 501 Not Implemented\r\n")) << gzip.received;
  EXPECT_TRUE(gzip.closed);
  EXPECT_EQ(send(server.port(), verb::get, "/api/v1/presets/smuggled").result(), status::not_found) << "it was stored";
  // Plain chunked is served as before.
  const auto chunked = exchange(server.port(), "GET /api/v1/health HTTP/1.1\r\nHost: 127.0.0.1\r\nTransfer-Encoding: chunked\r\n"
                                               "Connection: close\r\n\r\n0\r\n\r\n");
  EXPECT_TRUE(chunked.received.starts_with("HTTP/1.1 200 OK\r\n")) << chunked.received;
}

}  // namespace
}  // namespace flextune::server::test
