// A WebSocket client of the live protocol for the tests, over Beast: every
// read has a timeout, so a server that stops sending fails the test instead
// of hanging it.
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <nlohmann/json.hpp>

namespace flextune::server::test {

class LiveClient {
 public:
  /// Connects to ws://127.0.0.1:port/api/v1/live (with `origin` when not
  /// empty); throws boost::system::system_error when the upgrade is refused.
  explicit LiveClient(unsigned short port, const std::string& origin = "", const std::string& target = "/api/v1/live");

  void send(const nlohmann::json& message);
  void send_text(const std::string& text);

  /// The next message, or nullopt when none arrives within `timeout`.
  std::optional<nlohmann::json> read(std::chrono::milliseconds timeout = std::chrono::seconds(20));

  /// Reads until a message of `type` arrives (within `timeout` in all);
  /// the messages read before it are appended to `skipped` when given.
  nlohmann::json read_until(const std::string& type, std::chrono::milliseconds timeout = std::chrono::seconds(30),
                            std::vector<nlohmann::json>* skipped = nullptr);

  /// Closes without the closing handshake (an abrupt disconnect).
  void drop();

  /// The server's close frame, once a read ended with websocket::error::closed.
  [[nodiscard]] boost::beast::websocket::close_reason close_reason() const { return ws_.reason(); }

 private:
  boost::asio::io_context io_;
  boost::beast::websocket::stream<boost::beast::tcp_stream> ws_;
  boost::beast::flat_buffer buffer_;
  bool read_pending_ = false;
  bool read_done_ = false;
  boost::beast::error_code read_result_;
};

/// The HTTP status with which an upgrade to `target` is refused (0: accepted);
/// `host` is the Host sent (empty: 127.0.0.1:port).
unsigned refused_upgrade_status(unsigned short port, const std::string& origin,
                                const std::string& target = "/api/v1/live", const std::string& host = "");

/// {"v": 1, "type": type} plus `fields`.
nlohmann::json live_message(const std::string& type, nlohmann::json fields = nlohmann::json::object());

}  // namespace flextune::server::test
