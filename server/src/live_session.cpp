#include "flextune/server/live_session.hpp"

#include <atomic>

#include <boost/asio/dispatch.hpp>
#include <boost/asio/post.hpp>

#include "flextune/server/live_messages.hpp"
#include "flextune/server/live_replies.hpp"

namespace flextune::server {

namespace beast = boost::beast;
namespace net = boost::asio;
namespace websocket = beast::websocket;

namespace {

std::uint64_t next_session_id() {
  static std::atomic<std::uint64_t> counter{0};
  return ++counter;
}

}  // namespace

LiveSession::LiveSession(beast::tcp_stream&& stream, net::thread_pool& workers, Context& context,
                         SimulationSlots::Slot slot, SimulationSlots::Slot connection_place)
    : ws_(std::move(stream)),
      timer_(ws_.get_executor()),
      context_(context),
      slot_(std::move(slot)),
      connection_place_(std::move(connection_place)),
      player_(context, workers),
      id_(next_session_id()) {}

void LiveSession::run(Request request) {
  // The HTTP session's deadline no longer applies: the websocket stream has
  // its own timeouts (handshake, and a ping every 15 s answered within 30 s).
  beast::get_lowest_layer(ws_).expires_never();
  // Frames are small and frequent: without TCP_NODELAY, Nagle's algorithm
  // holds a frame until the client's delayed ACK (about 40 ms on Linux).
  beast::error_code ignored;
  beast::get_lowest_layer(ws_).socket().set_option(net::ip::tcp::no_delay(true), ignored);
  websocket::stream_base::timeout timeouts{};
  timeouts.handshake_timeout = std::chrono::seconds(30);
  timeouts.idle_timeout = std::chrono::seconds(30);
  timeouts.keep_alive_pings = true;
  ws_.set_option(timeouts);
  ws_.set_option(websocket::stream_base::decorator(
      [](websocket::response_type& response) { response.set(http::field::server, kServerName); }));
  ws_.read_message_max(live::LiveLimits::kMaxMessageBytes);
  ws_.text(true);
  // The run's workers tell the session when samples exist (as Beast's
  // chat-multi example hands messages to each session's strand); a worker
  // must not touch the session itself, and the session may be gone.
  player_.set_progress_listener([weak = weak_from_this(), executor = ws_.get_executor()] {
    net::post(executor, [weak] {
      if (const auto self = weak.lock()) self->on_progress();
    });
  });
  context_.log->info("live session {} opened", id_);
  ws_.async_accept(request, beast::bind_front_handler(&LiveSession::on_accept, shared_from_this()));
}

void LiveSession::on_accept(beast::error_code ec) {
  if (ec) return;
  queue_reply(live::to_text(live::hello_message(id_)));
  do_read();
  schedule_tick();
}

void LiveSession::do_read() {
  ws_.async_read(buffer_, beast::bind_front_handler(&LiveSession::on_read, shared_from_this()));
}

void LiveSession::on_read(beast::error_code ec, std::size_t /*bytes*/) {
  if (ec) {
    // Closed by the client, timed out, or a message over the limit (Beast
    // closes with 1009): the session ends; the timer holds no reference past
    // its next expiry.
    closing_ = true;
    timer_.cancel();
    if (ec != websocket::error::closed) context_.log->info("live session {} ended: {}", id_, ec.message());
    return;
  }
  const std::string text = beast::buffers_to_string(buffer_.data());
  buffer_.consume(buffer_.size());
  if (!ws_.got_text()) {
    queue_reply(live::to_text(live::error_message({}, "Invalid message", "messages must be JSON text frames",
                                                  {{"(message)", "binary frame", "must be a text frame"}})));
  } else {
    try {
      const live::LiveCommand command = live::parse_live_command(text);
      for (const auto& reply : player_.handle(command, live::LivePlayer::Clock::now())) queue_reply(live::to_text(reply));
    } catch (const live::LiveMessageError& e) {
      queue_reply(live::to_text(live::error_message(e.id(), "Invalid message", "the message was ignored", e.issues())));
    }
  }
  if (closing_) return;
  if (replies_.size() >= kMaxQueuedReplies) {
    // Let TCP hold the client back until the queue drains (on_write).
    reading_paused_ = true;
    return;
  }
  do_read();
}

void LiveSession::resume_reading_if_drained() {
  if (!reading_paused_ || closing_ || replies_.size() > kMaxQueuedReplies / 2) return;
  reading_paused_ = false;
  do_read();
}

void LiveSession::schedule_tick() {
  if (closing_) return;
  // Frames follow at the session's rate; a new run's first frame goes out
  // when the run reports its first samples (on_progress), not at a tick.
  timer_.expires_after(std::chrono::microseconds(1'000'000 / player_.fps()));
  timer_.async_wait(beast::bind_front_handler(&LiveSession::on_tick, shared_from_this()));
}

void LiveSession::on_progress() {
  // After the first frame, frames follow at the session's rate: the
  // listener is not re-armed, so the run's workers post nothing more.
  if (closing_ || !player_.awaiting_first_frame()) return;
  player_.progress_seen();
  if (write_in_flight_ || !replies_.empty()) {
    first_frame_due_ = true;  // sent when the queue drains (on_write)
    return;
  }
  send_frame();
}

void LiveSession::send_frame() {
  for (auto& message : player_.tick(live::LivePlayer::Clock::now(), coalesced_)) queue_reply(live::to_text(message));
  coalesced_ = 0;
}

void LiveSession::on_tick(beast::error_code ec) {
  if (closing_) return;
  if (ec) return;  // cancelled: only by a session that closes
  if (write_in_flight_ && std::chrono::steady_clock::now() - write_started_ > kWriteStall) {
    return close(websocket::close_code::policy_error, "the client has not read a message for " +
                                                          std::to_string(kWriteStall.count()) + " s");
  }
  if (write_in_flight_ || !replies_.empty()) {
    // The client has not taken the last message: fold this tick into the next.
    if (player_.state() == live::PlayerState::running) ++coalesced_;
  } else {
    send_frame();
  }
  schedule_tick();
}

void LiveSession::queue_reply(std::string text) {
  if (closing_) return;
  // Bounded without a check: commands are not read while kMaxQueuedReplies
  // wait, one command queues at most two replies, and frames wait for an
  // empty queue.
  replies_.push_back(std::move(text));
  if (!write_in_flight_) do_write();
}

void LiveSession::do_write() {
  write_in_flight_ = true;
  write_started_ = std::chrono::steady_clock::now();
  writing_ = std::move(replies_.front());
  replies_.pop_front();
  ws_.async_write(net::buffer(writing_), beast::bind_front_handler(&LiveSession::on_write, shared_from_this()));
}

void LiveSession::on_write(beast::error_code ec, std::size_t /*bytes*/) {
  write_in_flight_ = false;
  writing_.clear();
  if (ec) {
    closing_ = true;
    timer_.cancel();
    return;
  }
  if (closing_) return;
  if (!replies_.empty()) {
    do_write();
  } else if (first_frame_due_) {
    first_frame_due_ = false;
    if (player_.awaiting_first_frame()) send_frame();
  }
  resume_reading_if_drained();
}

void LiveSession::close(websocket::close_code code, const std::string& reason) {
  closing_ = true;
  timer_.cancel();
  replies_.clear();
  context_.log->warn("live session {} closed: {}", id_, reason);
  // Beast sends the close frame once the pending write ends; a client that
  // reads nothing never lets it, so the socket is closed after kCloseGrace.
  ws_.async_close(websocket::close_reason(code, reason), [self = shared_from_this()](beast::error_code) {});
  auto grace = std::make_shared<net::steady_timer>(ws_.get_executor());
  grace->expires_after(kCloseGrace);
  grace->async_wait([self = shared_from_this(), grace](beast::error_code ec) {
    if (ec) return;
    beast::error_code ignored;
    beast::get_lowest_layer(self->ws_).socket().close(ignored);
  });
}

}  // namespace flextune::server
