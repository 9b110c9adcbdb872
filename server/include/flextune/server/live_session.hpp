// One WebSocket connection of the live protocol (Beast's websocket server
// example: do_read / on_read, do_write / on_write on the connection's
// strand). A steady timer ticks the LivePlayer fps times a second. There is
// a single outstanding write: while it is in flight a tick sends nothing and
// is counted, so the next frame covers the longer interval (coalescing) and
// a slow client never grows a queue of frames. Replies to commands wait in
// a short queue; while it is full the session stops reading commands (TCP
// then holds the client back), so a fast sender that reads gets every reply.
// Only a client whose one write has not progressed for kWriteStall is
// closed, with 1008 (policy violation) when the close frame can still go.
#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <memory>
#include <string>

#include <boost/asio/steady_timer.hpp>
#include <boost/asio/thread_pool.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>

#include "flextune/server/context.hpp"
#include "flextune/server/http.hpp"
#include "flextune/server/live_player.hpp"
#include "flextune/server/simulation_slots.hpp"

namespace flextune::server {

class LiveSession : public std::enable_shared_from_this<LiveSession> {
 public:
  /// Replies queued beyond the message being written at which the session
  /// stops reading commands; it reads again below half of it.
  static constexpr std::size_t kMaxQueuedReplies = 64;
  /// A write pending this long means the client does not read: closed.
  static constexpr std::chrono::seconds kWriteStall{10};
  /// After the 1008 close frame is queued, the socket is closed this much
  /// later if the close handshake has not ended (the client may never read it).
  static constexpr std::chrono::seconds kCloseGrace{2};

  /// `slot` is a live-session place, `connection_place` the connection's
  /// (ServerSettings::max_connections), both held until the session ends.
  LiveSession(boost::beast::tcp_stream&& stream, boost::asio::thread_pool& workers, Context& context,
              SimulationSlots::Slot slot, SimulationSlots::Slot connection_place);

  /// Accepts the upgrade `request` (already read by the HTTP session).
  void run(Request request);

 private:
  void on_accept(boost::beast::error_code ec);
  void do_read();
  void on_read(boost::beast::error_code ec, std::size_t bytes);
  void schedule_tick();
  void on_tick(boost::beast::error_code ec);
  /// On the session's strand, posted by a worker: the run has news.
  void on_progress();
  /// Sends the player's frame for now (nothing when it has none).
  void send_frame();
  void queue_reply(std::string text);
  void do_write();
  void on_write(boost::beast::error_code ec, std::size_t bytes);
  void close(boost::beast::websocket::close_code code, const std::string& reason);
  void resume_reading_if_drained();

  boost::beast::websocket::stream<boost::beast::tcp_stream> ws_;
  boost::beast::flat_buffer buffer_;
  boost::asio::steady_timer timer_;
  Context& context_;
  SimulationSlots::Slot slot_;  ///< one of the server's live-session places, held for the connection
  SimulationSlots::Slot connection_place_;  ///< one of the server's connection places
  live::LivePlayer player_;
  std::uint64_t id_;
  std::deque<std::string> replies_;  ///< waiting to be written
  std::string writing_;              ///< the message being written; alive until on_write
  bool write_in_flight_ = false;
  std::chrono::steady_clock::time_point write_started_{};
  bool reading_paused_ = false;      ///< the reply queue was full: no read pending
  std::uint64_t coalesced_ = 0;      ///< ticks skipped since the last frame
  bool first_frame_due_ = false;     ///< the run reported samples while a write was in flight
  bool closing_ = false;
};

}  // namespace flextune::server
