// Malformed requests and bodies over the limit against the real binary:
// each gets a 400 or 413 problem (or, when nothing parseable arrived, just
// the close), the connection ends, and the server keeps answering health.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fault_support.hpp"
#include "rss_monitor.hpp"
#include "server_process.hpp"
#include "test_support.hpp"

namespace flextune::server::test {
namespace {

using http::status;

struct BadRequest {
  const char* name;
  std::string bytes;
};

/// The parser fails before the message holds a method: a bad request line,
/// or a header over Beast's 8 KiB limit in the first read.
std::vector<BadRequest> bad_request_lines() {
  return {
      {"garbage request line", "GARBAGE\r\n\r\n"},
      {"unknown version", "GET / HTTP/9.9\r\nHost: 127.0.0.1\r\n\r\n"},
      {"HTTP/0.9 request line", "GET /\r\n\r\n"},
      {"NUL in the target", std::string("GET /\0a HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n", 28)},
      {"space in the target", "GET /a b HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n"},
      {"binary junk", [] {
         std::string r;
         for (int i = 0; i < 4096; ++i) r += static_cast<char>((i * 7919) % 256);
         return r;
       }()},
      {"100 KB header", "GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Big: " + std::string(100000, 'a') + "\r\n\r\n"},
      {"10000 headers", [] {
         std::string r = "GET / HTTP/1.1\r\n";
         for (int i = 0; i < 10000; ++i) r += "X-" + std::to_string(i) + ": 1\r\n";
         return r + "\r\n";
       }()},
  };
}

std::vector<BadRequest> bad_requests() {
  return {
      {"header without a colon", "GET / HTTP/1.1\r\nHost 127.0.0.1\r\n\r\n"},
      {"negative Content-Length", "PUT /api/v1/presets/a HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: -5\r\n\r\n"},
      {"two Content-Lengths",
       "PUT /api/v1/presets/a HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: 1\r\nContent-Length: 2\r\n\r\nab"},
      {"bad chunk size",
       "POST /api/v1/simulations HTTP/1.1\r\nHost: 127.0.0.1\r\nTransfer-Encoding: chunked\r\n\r\nzz\r\nabc\r\n0\r\n\r\n"},
      {"percent escape cut short", "GET /api/v1/presets/%4 HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n"},
  };
}

void expect_400_and_close(const std::vector<BadRequest>& requests) {
  TemporaryDirectory data;
  ServerProcess server(data.path(), {"--threads", "2"});
  for (const auto& bad : requests) {
    SCOPED_TRACE(bad.name);
    Connection connection(server.port());
    connection.send_raw(bad.bytes);  // the server may close before all of it is written
    if (const auto response = connection.read_response(std::chrono::seconds(5))) {
      EXPECT_EQ(response->result(), status::bad_request) << response->body();
      EXPECT_TRUE(nlohmann::json::accept(response->body()));
    }
    EXPECT_TRUE(connection.ended_within(std::chrono::seconds(5)));
    ASSERT_TRUE(health_ok(server.port())) << "the server died on: " << bad.name;
  }
  EXPECT_TRUE(server.running());
}

TEST(Faults, MalformedRequestsGetA400AndACloseAndTheServerStaysUp) { expect_400_and_close(bad_requests()); }

// Each of these once ended the server process: send_problem_and_close
// copied the parser's method, and Beast's request::method(verb::unknown)
// throws out of the I/O handler (std::terminate).
TEST(Faults, BadRequestLinesGetA400AndTheServerStaysUp) { expect_400_and_close(bad_request_lines()); }

/// The status of a PUT whose body (or Content-Length) is over the 1 MiB limit.
std::optional<Response> over_limit(unsigned short port, const std::string& head, const std::string& body) {
  Connection connection(port);
  connection.send_raw(head);
  connection.send_raw(body);  // may fail: the server answers 413 and closes first
  auto response = connection.read_response(std::chrono::seconds(10));
  EXPECT_TRUE(connection.ended_within(std::chrono::seconds(5)));
  return response;
}

TEST(Faults, BodiesOverTheLimitGet413WithoutBeingStored) {
  TemporaryDirectory data;
  ServerProcess server(data.path(), {"--threads", "2"});
  RssMonitor rss(server);
  const std::string two_mib(2u << 20, ' ');
  const std::string put = "PUT /api/v1/presets/too-big HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n";

  const auto declared = over_limit(server.port(), put + "Content-Length: " + std::to_string(two_mib.size()) + "\r\n\r\n",
                                   two_mib);
  ASSERT_TRUE(declared);
  EXPECT_EQ(declared->result(), status::payload_too_large);
  EXPECT_TRUE(nlohmann::json::accept(declared->body()));

  // Announced only: the answer comes at once, nothing is read or allocated.
  const auto announced = over_limit(server.port(), put + "Content-Length: 10000000000\r\n\r\n", "");
  ASSERT_TRUE(announced);
  EXPECT_EQ(announced->result(), status::payload_too_large);

  std::string chunks;
  for (int i = 0; i < 40; ++i) chunks += "10000\r\n" + std::string(0x10000, ' ') + "\r\n";  // 40 x 64 KiB
  const auto chunked = over_limit(server.port(), put + "Transfer-Encoding: chunked\r\n\r\n", chunks + "0\r\n\r\n");
  ASSERT_TRUE(chunked);
  EXPECT_EQ(chunked->result(), status::payload_too_large);

  rss.report("three request bodies over the 1 MiB limit");
  EXPECT_TRUE(health_ok(server.port()));
  EXPECT_FALSE(std::filesystem::exists(data.path() / "presets" / "too-big.json"));
}

// The identify page uploads whole files: a client that writes its body over
// the limit before it reads must still see the 413, not a reset (issue 13,
// item 6). Closing with the unread body in the receive buffer sent a reset.
TEST(Faults, AClientThatSendsItsWholeBodyOverTheLimitReadsThe413) {
  TemporaryDirectory data;
  ServerProcess server(data.path(), {"--threads", "2"});
  const std::string body(3u << 20, 'x');
  const std::string head = "POST /api/v1/identification/dynamic HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: text/csv\r\n"
                           "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n";
  constexpr int kRounds = 20;
  int answered = 0;
  int body_sent = 0;
  for (int round = 0; round < kRounds; ++round) {
    Connection connection(server.port());
    body_sent += connection.send_raw(head + body) ? 1 : 0;
    const auto response = connection.read_response(std::chrono::seconds(10));
    answered += response && response->result() == status::payload_too_large ? 1 : 0;
  }
  std::cout << "[413] " << answered << " of " << kRounds << " clients read the 413 after sending 3 MiB; " << body_sent
            << " sent it whole" << std::endl;
  EXPECT_EQ(answered, kRounds);
  EXPECT_EQ(body_sent, kRounds);
}

}  // namespace
}  // namespace flextune::server::test
