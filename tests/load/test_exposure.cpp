// Exposure: `flextune serve` refuses a --host beyond loopback without
// --expose, and --expose without a token (these runs never bind); with a
// token, served on 127.0.0.1 as the tests must, every /api request without
// "Authorization: Bearer <token>" gets 401 and the page's static files stay
// open. The token check itself (has_valid_token) against built requests.
#include <gtest/gtest.h>

#include "fault_support.hpp"
#include "flextune/server/access_token.hpp"
#include "server_process.hpp"
#include "test_support.hpp"

namespace flextune::server::test {
namespace {

using http::status;
using http::verb;

constexpr const char* kToken = "0123456789abcdef-test-token";

TEST(Exposure, AHostBeyondLoopbackIsRefusedWithoutExpose) {
  TemporaryDirectory data;
  for (const char* host : {"0.0.0.0", "::", "192.0.2.1"}) {
    const ProgramRun run = run_flextune({"serve", "--host", host, "--port", "0", "--data-dir", data.path().string()});
    EXPECT_EQ(run.exit_code, 2) << host << ": " << run.stderr_text;
    EXPECT_NE(run.stderr_text.find("--host = " + std::string(host) + ": must be a loopback address"), std::string::npos)
        << run.stderr_text;
  }
}

TEST(Exposure, ExposeNeedsAToken) {
  TemporaryDirectory data;
  const ProgramRun none = run_flextune({"serve", "--host", "0.0.0.0", "--port", "0", "--expose"});
  EXPECT_EQ(none.exit_code, 2) << none.stderr_text;
  EXPECT_NE(none.stderr_text.find("--token = (absent): is required with --expose"), std::string::npos) << none.stderr_text;
  const ProgramRun short_token = run_flextune({"serve", "--host", "0.0.0.0", "--port", "0", "--expose", "--token", "abc"});
  EXPECT_EQ(short_token.exit_code, 2) << short_token.stderr_text;
  EXPECT_NE(short_token.stderr_text.find("--token = (3 characters): must be at least 16"), std::string::npos)
      << short_token.stderr_text;
  EXPECT_EQ(short_token.stderr_text.find("abc"), std::string::npos) << "the token must not be echoed";
}

void expect_refused(unsigned short port, Request request) {
  Connection c(port);
  const Response r = c.round_trip(std::move(request));
  EXPECT_EQ(r.result(), status::unauthorized) << r.body();
  EXPECT_EQ(std::string(r[http::field::www_authenticate]), "Bearer");
  EXPECT_TRUE(nlohmann::json::accept(r.body()));
}

void check_token_enforced(unsigned short port) {
  expect_refused(port, make_request(verb::get, "/api/v1/health"));
  expect_refused(port, make_request(verb::get, "/api/v1/presets"));
  expect_refused(port, make_request(verb::post, "/api/v1/simulations", preset_text("paper-table4")));
  expect_refused(port, make_request(verb::put, "/api/v1/presets/intruder", preset_text("paper-table4")));
  expect_refused(port, with_authorization(make_request(verb::get, "/api/v1/health"), "Bearer wrong-token-0123456789"));
  expect_refused(port, with_authorization(make_request(verb::get, "/api/v1/health"), std::string("Basic ") + kToken));
  expect_refused(port, with_authorization(make_request(verb::get, "/api/v1/health"), std::string("Bearer ") + kToken + "x"));
  // The query form is for the live endpoint only.
  expect_refused(port, make_request(verb::get, std::string("/api/v1/health?token=") + kToken));

  Connection c(port);
  const auto bearer = std::string("Bearer ") + kToken;
  EXPECT_EQ(c.round_trip(with_authorization(make_request(verb::get, "/api/v1/health"), bearer)).result(), status::ok);
  EXPECT_EQ(c.round_trip(with_authorization(make_request(verb::get, "/api/v1/presets/paper-table4"), bearer)).result(),
            status::ok);
  EXPECT_EQ(c.round_trip(make_request(verb::get, "/")).result(), status::ok);  // the page itself
}

TEST(Exposure, WithATokenEveryApiRequestMustCarryIt) {
  TemporaryDirectory data;
  ServerProcess server(data.path(), {"--token", kToken});
  check_token_enforced(server.port());
  EXPECT_FALSE(std::filesystem::exists(data.path() / "presets" / "intruder.json"));
}

TEST(Exposure, TheTokenMayComeFromTheEnvironment) {
  TemporaryDirectory data;
  ServerProcess server(data.path(), {}, {std::string("FLEXTUNE_TOKEN=") + kToken});
  check_token_enforced(server.port());
}

ServerSettings token_settings() {
  ServerSettings settings;
  settings.access_token = kToken;
  return settings;
}

TEST(AccessToken, HeaderEverywhereQueryOnTheLiveEndpointOnly) {
  const ServerSettings settings = token_settings();
  Request header = make_request(verb::get, "/api/v1/presets");
  header.set(http::field::authorization, std::string("Bearer ") + kToken);
  EXPECT_TRUE(has_valid_token(header, settings));
  EXPECT_TRUE(has_valid_token(make_request(verb::get, std::string("/api/v1/live?token=") + kToken), settings));
  EXPECT_TRUE(has_valid_token(make_request(verb::get, std::string("/api/v1/live?a=1&token=") + kToken), settings));
  EXPECT_FALSE(has_valid_token(make_request(verb::get, "/api/v1/live?token=nope"), settings));
  EXPECT_FALSE(has_valid_token(make_request(verb::get, "/api/v1/live"), settings));
  EXPECT_FALSE(has_valid_token(make_request(verb::get, std::string("/api/v1/presets?token=") + kToken), settings));
  EXPECT_TRUE(has_valid_token(make_request(verb::get, "/api/v1/presets"), ServerSettings{}));  // no token set
}

TEST(AccessToken, OnlyApiPathsNeedIt) {
  const ServerSettings settings = token_settings();
  EXPECT_TRUE(needs_token("/api/v1/health", settings));
  EXPECT_TRUE(needs_token("/api/v1", settings));
  EXPECT_TRUE(needs_token("/api/v1/live", settings));
  EXPECT_FALSE(needs_token("/", settings));
  EXPECT_FALSE(needs_token("/app.js", settings));
  EXPECT_FALSE(needs_token("/api/v12", settings));
  EXPECT_FALSE(needs_token("/api/v1/health", ServerSettings{}));
}

TEST(AccessToken, ConstantTimeEqualIsEquality) {
  EXPECT_TRUE(constant_time_equal("abc", "abc"));
  EXPECT_TRUE(constant_time_equal("", ""));
  EXPECT_FALSE(constant_time_equal("abc", "abd"));
  EXPECT_FALSE(constant_time_equal("ab", "abc"));
  EXPECT_FALSE(constant_time_equal("abcabc", "abc"));  // `expected` repeated must not match
  EXPECT_FALSE(constant_time_equal("", "abc"));
  EXPECT_FALSE(constant_time_equal("abc", ""));
}

TEST(AccessToken, LoopbackHosts) {
  for (const char* host : {"127.0.0.1", "127.1.2.3", "::1", "localhost"}) EXPECT_TRUE(is_loopback_host(host)) << host;
  for (const char* host : {"0.0.0.0", "::", "192.0.2.1", "example.org", ""}) EXPECT_FALSE(is_loopback_host(host)) << host;
}

TEST(AccessToken, CheckExposureNamesTheFlag) {
  ServerSettings settings;
  EXPECT_NO_THROW(check_exposure(settings));
  settings.host = "0.0.0.0";
  EXPECT_THROW(check_exposure(settings), ValidationError);
  settings.expose = true;
  EXPECT_THROW(check_exposure(settings), ValidationError);
  settings.access_token = kToken;
  EXPECT_NO_THROW(check_exposure(settings));
  settings.access_token = "has a space in it, so no";
  EXPECT_THROW(check_exposure(settings), ValidationError);
}

}  // namespace
}  // namespace flextune::server::test
