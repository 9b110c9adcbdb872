// DNS rebinding (issue 12, item 1): the server answers only requests that
// name it in Host. Unit tests of the rule, then over the wire: a rebound
// page's preset PUT and live upgrade are refused, the page's own are not.
#include <istream>
#include <string>

#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/read_until.hpp>
#include <boost/asio/streambuf.hpp>
#include <boost/asio/write.hpp>
#include <gtest/gtest.h>

#include "flextune/server/host_check.hpp"
#include "http_client.hpp"
#include "live_client.hpp"
#include "live_server.hpp"
#include "test_support.hpp"

namespace flextune::server::test {
namespace {

using http::status;
using http::verb;

Request with_host(const std::string& host) {
  Request request(verb::get, "/api/v1/health", 11);
  if (!host.empty()) request.set(http::field::host, host);
  return request;
}

/// Sends `text` as it is (the test client would add a Host) and returns the response's status line.
std::string raw_status_line(unsigned short port, const std::string& text) {
  boost::asio::io_context io;
  boost::asio::ip::tcp::socket socket(io);
  socket.connect({boost::asio::ip::make_address("127.0.0.1"), port});
  boost::asio::write(socket, boost::asio::buffer(text));
  boost::asio::streambuf reply;
  boost::asio::read_until(socket, reply, "\r\n");
  std::string line;
  std::getline(std::istream(&reply) >> std::ws, line);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return line;
}

std::optional<status> refusal(const Request& request, const ServerSettings& settings) {
  const auto error = host_refusal(request, settings);
  return error ? std::optional(error->status()) : std::nullopt;
}

TEST(HostCheck, LoopbackNamesWithAnyPortAreServedAndOthersGet421) {
  const ServerSettings settings;
  for (const std::string host : {"127.0.0.1:8080", "127.0.0.1", "localhost:9", "LocalHost", "[::1]:8080", "[::1]"}) {
    EXPECT_EQ(refusal(with_host(host), settings), std::nullopt) << host;
  }
  for (const std::string host : {"evil.example:8080", "evil.example", "127.0.0.2:8080", "localhost.evil.example",
                                 "[::2]:80", "0.0.0.0:8080", "127.0.0.1.nip.io"}) {
    EXPECT_EQ(refusal(with_host(host), settings), status::misdirected_request) << host;
  }
  const auto error = host_refusal(with_host("evil.example:8080"), settings);
  ASSERT_TRUE(error);
  ASSERT_EQ(error->issues().size(), 1u);
  EXPECT_EQ(error->issues()[0].field, "Host");
  EXPECT_EQ(error->issues()[0].value, "evil.example:8080");
  EXPECT_NE(error->issues()[0].limit.find("localhost"), std::string::npos);
}

TEST(HostCheck, AMissingOrRepeatedHostIs400InHttp11AndNoHostIsFineInHttp10) {
  const ServerSettings settings;
  EXPECT_EQ(refusal(with_host(""), settings), status::bad_request);
  Request twice = with_host("127.0.0.1:8080");
  twice.insert(http::field::host, "127.0.0.1:8080");
  EXPECT_EQ(refusal(twice, settings), status::bad_request);
  Request old = with_host("");
  old.version(10);
  EXPECT_EQ(refusal(old, settings), std::nullopt);
}

TEST(HostCheck, TheHostsOfAllowedOriginsAndOfAnExposedAddressAreServed) {
  ServerSettings settings;
  settings.allowed_origins = {"http://tuning.lab:8080"};
  EXPECT_EQ(refusal(with_host("tuning.lab:8080"), settings), std::nullopt);
  EXPECT_EQ(refusal(with_host("other.lab:8080"), settings), status::misdirected_request);
  settings.expose = true;
  settings.host = "192.0.2.7";
  EXPECT_EQ(refusal(with_host("192.0.2.7:8080"), settings), std::nullopt);
  EXPECT_EQ(refusal(with_host("evil.example"), settings), status::misdirected_request);
  settings.host = "::";  // every address: the name clients use is not known; the token guards
  EXPECT_EQ(refusal(with_host("robot-lab-7:8080"), settings), std::nullopt);
}

TEST(HostCheck, OverTheWireARebindingPagesPutAndLiveUpgradeAreRefused) {
  TemporaryDirectory data;
  LiveServer server(test_settings(data.path()));
  const auto port = server.port();
  const std::string evil = "evil.example:" + std::to_string(port);
  Request put = make_request(verb::put, "/api/v1/presets/rebound", preset_text("paper-table4"));
  put.set(http::field::host, evil);
  put.set(http::field::origin, "http://" + evil);
  const Response refused = send_request(port, put);
  EXPECT_EQ(refused.result(), status::misdirected_request) << refused.body();
  EXPECT_EQ(body_json(refused)["type"], "urn:flextune:problem:misdirected-request");
  EXPECT_EQ(send(port, verb::get, "/api/v1/presets/rebound").result(), status::not_found) << "the preset was stored";
  EXPECT_EQ(raw_status_line(port, "GET /api/v1/health HTTP/1.1\r\n\r\n"), "HTTP/1.1 400 Bad Request");
  EXPECT_EQ(raw_status_line(port, "GET /api/v1/health HTTP/1.1\r\nHost: 127.0.0.1\r\nHost: 127.0.0.1\r\n\r\n"),
            "HTTP/1.1 400 Bad Request");
  // The page's own requests (Host 127.0.0.1:port) are served.
  EXPECT_EQ(send(port, verb::get, "/api/v1/health").result(), status::ok);
  // A live upgrade from the rebound page: refused before the Origin check could pass it.
  EXPECT_EQ(refused_upgrade_status(port, "http://" + evil, "/api/v1/live", evil), 421u);
  EXPECT_NO_THROW(LiveClient(port, "http://127.0.0.1:" + std::to_string(port)));
}

}  // namespace
}  // namespace flextune::server::test
