// One client connection to 127.0.0.1 for the fault tests: well-formed
// requests over keep-alive, raw bytes (malformed, slow, cut short), and an
// abortive close. Every operation has a deadline, so a stuck server fails
// the test instead of hanging it.
#pragma once

#include <chrono>
#include <optional>
#include <string_view>

#include <boost/asio/io_context.hpp>
#include <boost/beast/core.hpp>

#include "flextune/server/http.hpp"

namespace flextune::server::test {

class Connection {
 public:
  /// Connects; throws boost::system::system_error when the server refuses.
  explicit Connection(unsigned short port, std::chrono::milliseconds timeout = std::chrono::seconds(10));

  /// Writes `request` (keep-alive) and reads its response; throws on any error.
  Response round_trip(Request request);

  /// Writes bytes as they are; false when the server has closed or reset.
  bool send_raw(std::string_view bytes);

  /// Reads one response; nullopt when the connection ends or the deadline
  /// passes first.
  std::optional<Response> read_response(std::chrono::milliseconds timeout);

  /// True when the server closes (or resets) the connection within `timeout`
  /// without sending anything more than an optional response.
  bool closed_by_server(std::chrono::milliseconds timeout);

  /// True when the server ends the connection (EOF or reset) within
  /// `timeout`; anything it sends first is read and dropped. Uses poll(), not
  /// Beast's timer, so the connection stays usable when it returns false.
  bool ended_within(std::chrono::milliseconds timeout);

  /// Closes with a TCP reset (SO_LINGER 0): the server sees an abrupt end.
  void reset();

 private:
  boost::asio::io_context io_;
  boost::beast::tcp_stream stream_;
  boost::beast::flat_buffer buffer_;
  std::chrono::milliseconds timeout_;
};

}  // namespace flextune::server::test
