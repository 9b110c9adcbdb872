#include "live_client.hpp"

#include <stdexcept>

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>

#include "http_client.hpp"

namespace flextune::server::test {

namespace beast = boost::beast;
namespace net = boost::asio;
namespace websocket = beast::websocket;
using nlohmann::json;

namespace {

void connect_and_upgrade(websocket::stream<beast::tcp_stream>& ws, unsigned short port, const std::string& origin,
                         const std::string& target, websocket::response_type& response, beast::error_code& ec) {
  beast::get_lowest_layer(ws).connect(net::ip::tcp::endpoint(net::ip::make_address("127.0.0.1"), port));
  beast::get_lowest_layer(ws).socket().set_option(net::ip::tcp::no_delay(true));
  if (!origin.empty()) {
    ws.set_option(websocket::stream_base::decorator(
        [origin](websocket::request_type& request) { request.set(beast::http::field::origin, origin); }));
  }
  ws.handshake(response, "127.0.0.1:" + std::to_string(port), target, ec);
}

}  // namespace

LiveClient::LiveClient(unsigned short port, const std::string& origin, const std::string& target) : ws_(io_) {
  websocket::response_type response;
  beast::error_code ec;
  connect_and_upgrade(ws_, port, origin, target, response, ec);
  // Beast 1.74 leaves `response` untouched when the handshake fails, so its
  // status is not known here; refused_upgrade_status() reads it.
  if (ec) throw boost::system::system_error(ec, "live upgrade refused");
  ws_.text(true);
}

void LiveClient::send(const json& message) { send_text(message.dump()); }

void LiveClient::send_text(const std::string& text) { ws_.write(net::buffer(text)); }

std::optional<json> LiveClient::read(std::chrono::milliseconds timeout) {
  // A read that timed out stays pending and is picked up by the next call:
  // cancelling it would break the websocket stream.
  if (!read_pending_) {
    read_pending_ = true;
    read_done_ = false;
    ws_.async_read(buffer_, [this](beast::error_code ec, std::size_t) {
      read_result_ = ec;
      read_done_ = true;
    });
  }
  io_.restart();
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!read_done_ && io_.run_one_until(deadline) > 0) {
  }
  if (!read_done_) return std::nullopt;
  read_pending_ = false;
  if (read_result_) throw boost::system::system_error(read_result_, "live read");
  json message = json::parse(beast::buffers_to_string(buffer_.data()));
  buffer_.consume(buffer_.size());
  return message;
}

json LiveClient::read_until(const std::string& type, std::chrono::milliseconds timeout, std::vector<json>* skipped) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) break;
    auto message = read(left);
    if (!message) break;
    if ((*message)["type"] == type) return *message;
    if (skipped) skipped->push_back(std::move(*message));
  }
  throw std::runtime_error("no \"" + type + "\" message within " + std::to_string(timeout.count()) + " ms");
}

void LiveClient::drop() {
  beast::error_code ignored;
  beast::get_lowest_layer(ws_).socket().close(ignored);
}

unsigned refused_upgrade_status(unsigned short port, const std::string& origin, const std::string& target,
                                const std::string& host) {
  // A hand-made upgrade request (RFC 6455 section 1.3's sample key), so the
  // status of a refusal can be read.
  Request request(http::verb::get, target, 11);
  request.set(http::field::host, host.empty() ? "127.0.0.1:" + std::to_string(port) : host);
  request.set(http::field::connection, "Upgrade");
  request.set(http::field::upgrade, "websocket");
  request.set(http::field::sec_websocket_version, "13");
  request.set(http::field::sec_websocket_key, "dGhlIHNhbXBsZSBub25jZQ==");
  if (!origin.empty()) request.set(http::field::origin, origin);
  const Response response = send_request(port, std::move(request), std::chrono::seconds(10));
  return response.result() == http::status::switching_protocols ? 0 : response.result_int();
}

json live_message(const std::string& type, json fields) {
  json message = {{"v", 1}, {"type", type}};
  message.update(fields);
  return message;
}

}  // namespace flextune::server::test
