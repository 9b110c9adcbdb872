// The real server on a free 127.0.0.1 port, spoken to with a Beast client:
// every endpoint over the wire, the limits only a connection can show (body
// size, concurrency, timeouts), restarts and concurrent conditional PUTs.
#include <atomic>
#include <chrono>
#include <filesystem>
#include <future>
#include <thread>
#include <vector>

#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <gtest/gtest.h>

#include "flextune/server/request_target.hpp"
#include "http_client.hpp"
#include "live_server.hpp"
#include "test_support.hpp"

namespace flextune::server::test {
namespace {

using nlohmann::json;
using http::status;
using http::verb;

std::string scenario_text(double duration_s) {
  json scenario = json::parse(preset_text("paper-table4"));
  scenario["duration_s"] = duration_s;
  return scenario.dump();
}

TEST(LiveServer, BindsLoopbackOnAFreePortAndAnswersEveryEndpoint) {
  TemporaryDirectory data;
  LiveServer server(test_settings(data.path()));
  ASSERT_NE(server.port(), 0);
  const auto p = server.port();
  EXPECT_EQ(send(p, verb::get, "/api/v1/health").result(), status::ok);
  EXPECT_EQ(send(p, verb::get, "/api/v1/robots").result(), status::ok);
  EXPECT_EQ(send(p, verb::get, "/api/v1/robots/scara-s600").result(), status::ok);
  EXPECT_EQ(send(p, verb::get, "/api/v1/modal?q2=45").result(), status::ok);
  EXPECT_EQ(send(p, verb::get, "/api/v1/presets").result(), status::ok);
  EXPECT_EQ(send(p, verb::get, "/api/v1/presets/paper-table4").result(), status::ok);
  const Response sim = send(p, verb::post, "/api/v1/simulations?points=100", preset_text("paper-table4"));
  ASSERT_EQ(sim.result(), status::ok) << sim.body();
  EXPECT_EQ(body_json(sim)["laws"][0]["series"]["t_s"].size(), 100u);
  EXPECT_EQ(std::string(sim[http::field::server]), kServerName);
  const Response put = send(p, verb::put, "/api/v1/presets/over-the-wire", scenario_text(1.0));
  EXPECT_EQ(put.result(), status::created);
  const Response cmp = send(p, verb::post, "/api/v1/comparisons?format=markdown", R"({"scenarios": ["over-the-wire"]})");
  EXPECT_EQ(cmp.result(), status::ok);
  EXPECT_EQ(send(p, verb::delete_, "/api/v1/presets/over-the-wire").result(), status::no_content);
  const Response index = send(p, verb::get, "/");
  EXPECT_EQ(index.result(), status::ok);
  const Response head = send(p, verb::head, "/");
  EXPECT_EQ(head.result(), status::ok);
  EXPECT_TRUE(head.body().empty());
  EXPECT_EQ(std::string(head[http::field::content_length]), std::to_string(index.body().size()));
  EXPECT_EQ(send(p, verb::get, "/../CMakeLists.txt").result(), status::not_found);
}

TEST(LiveServer, ARequestsTargetIsParsedOnce) {
  // Issue 14 point 4: the session parses the target once, and the Host
  // check, the token check, the choice of pool and the router all read that
  // parse. With a token set, the token check reads it too.
  constexpr const char* kToken = "parse-once-token-0123456789";
  TemporaryDirectory data;
  ServerSettings settings = test_settings(data.path());
  settings.access_token = kToken;
  LiveServer server(settings);
  const auto parses_of = [&](Request request) {
    request.set(http::field::authorization, std::string("Bearer ") + kToken);
    const long before = request_target_parses();
    const Response r = send_request(server.port(), std::move(request));
    EXPECT_LT(static_cast<int>(r.result()), 400) << r.body();
    return request_target_parses() - before;
  };
  EXPECT_EQ(parses_of(make_request(verb::get, "/api/v1/presets")), 1);  // answered on the I/O thread
  EXPECT_EQ(parses_of(make_request(verb::post, "/api/v1/simulations?points=10", scenario_text(0.5))), 1);  // workers
  EXPECT_EQ(parses_of(make_request(verb::get, "/index.html?v=1")), 1);  // a static file
  Request absolute = make_request(verb::get, "http://127.0.0.1:" + std::to_string(server.port()) + "/api/v1/health");
  EXPECT_EQ(parses_of(std::move(absolute)), 1);
}

TEST(LiveServer, KeepsAConnectionAliveAcrossRequests) {
  TemporaryDirectory data;
  LiveServer server(test_settings(data.path()));
  boost::asio::io_context io;
  boost::beast::tcp_stream stream(io);
  stream.expires_after(std::chrono::seconds(20));
  stream.connect(boost::asio::ip::tcp::endpoint(boost::asio::ip::make_address("127.0.0.1"), server.port()));
  boost::beast::flat_buffer buffer;
  for (int i = 0; i < 3; ++i) {
    Request request = make_request(verb::post, "/api/v1/simulations?points=0", scenario_text(0.9));
    request.keep_alive(true);
    http::write(stream, request);
    Response response;
    http::read(stream, buffer, response);
    EXPECT_EQ(response.result(), status::ok);
    EXPECT_TRUE(response.keep_alive());
  }
}

TEST(LiveServer, BodyOverOneMebibyteIs413) {
  TemporaryDirectory data;
  LiveServer server(test_settings(data.path()));
  // Only the header, announcing a body 2 bytes over the limit: the server
  // answers 413 from the header alone and closes, and a client still writing
  // the body would race that close (EPIPE or a reset that can discard the
  // answer). tests/load's faults suite sends real oversized bodies.
  boost::asio::io_context io;
  boost::beast::tcp_stream stream(io);
  stream.expires_after(std::chrono::seconds(10));
  stream.connect(boost::asio::ip::tcp::endpoint(boost::asio::ip::make_address("127.0.0.1"), server.port()));
  const std::string head = "POST /api/v1/simulations HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
                           "Content-Length: " + std::to_string(kMaxRequestBodyBytes + 2) + "\r\n\r\n[";
  boost::asio::write(stream, boost::asio::buffer(head));
  boost::beast::flat_buffer buffer;
  Response r;
  http::read(stream, buffer, r);
  EXPECT_EQ(r.result(), status::payload_too_large);
  EXPECT_EQ(r[http::field::content_type], "application/problem+json");
  const json problem = body_json(r);
  EXPECT_EQ(problem["errors"][0]["limit"], "must be at most 1048576 bytes");
  // The server goes on serving.
  EXPECT_EQ(send(server.port(), verb::get, "/api/v1/health").result(), status::ok);
}

/// One simulation slot, and a budget (s) that bounds the slow run below.
ServerSettings one_slot_settings(const std::filesystem::path& data) {
  ServerSettings settings = test_settings(data);
  settings.max_concurrent_simulations = 1;
  settings.simulation_budget_s = 1.5;
  return settings;
}

/// Starts a run that holds the server's only slot until the budget ends it
/// (60 s sampled at 10 kHz with CVODE takes far longer: about 5 s; the
/// default fixed step would finish in 0.4 s) and returns once it holds it.
std::future<Response> hold_the_only_slot(unsigned short port, const std::string& authorization = "") {
  json slow = json::parse(preset_text("paper-table4-sampled"));
  slow["duration_s"] = 60;
  slow["integrator"] = {{"method", "cvode"}};
  slow["laws"] = json::array({slow["laws"][0]});
  auto run = std::async(std::launch::async, [port, authorization, body = slow.dump()] {
    return send_request(port, with_authorization(make_request(verb::post, "/api/v1/simulations?points=0", body), authorization));
  });
  for (int i = 0; i < 200; ++i) {
    const Response health = send_request(port, with_authorization(make_request(verb::get, "/api/v1/health"), authorization));
    if (body_json(health)["simulations_in_progress"] == 1) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return run;
}

TEST(LiveServer, BeyondTheSimulationCapIs429) {
  TemporaryDirectory data;
  LiveServer server(one_slot_settings(data.path()));
  auto first = hold_the_only_slot(server.port());
  const Response refused = send(server.port(), verb::post, "/api/v1/simulations?points=0", scenario_text(0.9));
  EXPECT_EQ(refused.result(), status::too_many_requests);
  EXPECT_EQ(std::string(refused[http::field::retry_after]), "1");
  EXPECT_EQ(body_json(refused)["type"], "urn:flextune:problem:too-many-simulations");
  const Response slow_result = first.get();
  ASSERT_EQ(slow_result.result(), status::ok);
  EXPECT_EQ(body_json(slow_result)["laws"][0]["status"], "diverged");  // ended by the budget
  EXPECT_EQ(send(server.port(), verb::post, "/api/v1/simulations?points=0", scenario_text(0.9)).result(), status::ok);
}

TEST(LiveServer, WithoutTheTokenASimulationIsRefusedBeforeItWaitsForASlot) {
  // 401, not 429: a caller without the token learns nothing of the load,
  // and never takes a slot or a worker.
  constexpr const char* kToken = "slot-test-token-0123456789";
  TemporaryDirectory data;
  ServerSettings settings = one_slot_settings(data.path());
  settings.access_token = kToken;
  LiveServer server(settings);
  auto first = hold_the_only_slot(server.port(), std::string("Bearer ") + kToken);
  const Response refused = send(server.port(), verb::post, "/api/v1/simulations?points=0", scenario_text(0.9));
  EXPECT_EQ(refused.result(), status::unauthorized) << refused.body();
  EXPECT_EQ(first.get().result(), status::ok);
}

TEST(LiveServer, AnIdleConnectionIsClosedAfterTheReadTimeout) {
  TemporaryDirectory data;
  ServerSettings settings = test_settings(data.path());
  settings.io_timeout = std::chrono::seconds(1);
  LiveServer server(settings);
  boost::asio::io_context io;
  boost::beast::tcp_stream stream(io);
  stream.connect(boost::asio::ip::tcp::endpoint(boost::asio::ip::make_address("127.0.0.1"), server.port()));
  const auto started = std::chrono::steady_clock::now();
  stream.expires_after(std::chrono::seconds(10));
  char byte = 0;
  boost::beast::error_code ec;
  stream.socket().read_some(boost::asio::buffer(&byte, 1), ec);  // blocks until the server closes
  EXPECT_EQ(ec, boost::asio::error::eof);
  EXPECT_LT(std::chrono::steady_clock::now() - started, std::chrono::seconds(5));
}

TEST(LiveServer, UserPresetsSurviveARestart) {
  TemporaryDirectory data;
  std::string etag;
  {
    LiveServer server(test_settings(data.path()));
    const Response put = send(server.port(), verb::put, "/api/v1/presets/kept-across", scenario_text(1.25));
    ASSERT_EQ(put.result(), status::created);
    etag = std::string(put[http::field::etag]);
  }
  LiveServer again(test_settings(data.path()));
  const Response get = send(again.port(), verb::get, "/api/v1/presets/kept-across");
  ASSERT_EQ(get.result(), status::ok);
  EXPECT_EQ(std::string(get[http::field::etag]), etag);
  EXPECT_EQ(body_json(get)["duration_s"], 1.25);
}

TEST(LiveServer, OfConcurrentPutsWithOneIfMatchExactlyOneWins) {
  TemporaryDirectory data;
  LiveServer server(test_settings(data.path()));
  const Response created = send(server.port(), verb::put, "/api/v1/presets/contended", scenario_text(1.0));
  const std::string etag(created[http::field::etag]);
  constexpr int kWriters = 8;
  std::vector<std::future<Response>> puts;
  for (int i = 0; i < kWriters; ++i) {
    puts.push_back(std::async(std::launch::async, [&, i] {
      Request request = make_request(verb::put, "/api/v1/presets/contended", scenario_text(1.0 + 0.1 * (i + 1)));
      request.set(http::field::if_match, etag);
      return send_request(server.port(), request);
    }));
  }
  int won = 0;
  int refused = 0;
  std::string winner_etag;
  for (auto& f : puts) {
    const Response r = f.get();
    if (r.result() == status::ok) {
      ++won;
      winner_etag = std::string(r[http::field::etag]);
    } else if (r.result() == status::precondition_failed) {
      ++refused;
    }
  }
  EXPECT_EQ(won, 1);
  EXPECT_EQ(refused, kWriters - 1);
  EXPECT_EQ(std::string(send(server.port(), verb::get, "/api/v1/presets/contended")[http::field::etag]), winner_etag);
}

}  // namespace
}  // namespace flextune::server::test
