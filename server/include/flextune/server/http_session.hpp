// One HTTP/1.1 connection (Beast's advanced server: do_read / on_read,
// do_write / on_write). The connection's strand runs every step; a request
// that simulates is posted to the worker pool and its response posted back to
// the strand, a preset write likewise through the preset pool. One request
// is handled at a time, so there is a single outstanding write and the next
// read starts when it is done. While a request runs on the workers, the
// socket is watched: a client that leaves (its FIN or RST) cancels the
// request's work (RunControl), which frees the slot within milliseconds
// instead of at the end of the run.
#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <boost/asio/thread_pool.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>

#include "flextune/errors.hpp"
#include "flextune/server/context.hpp"
#include "flextune/server/http.hpp"
#include "flextune/server/request_target.hpp"
#include "flextune/server/simulation_slots.hpp"
#include "flextune/server/worker_pools.hpp"

namespace flextune::server {

class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  enum class Admission {
    admitted,       ///< holds one of the connection places: served
    over_capacity,  ///< every place taken: its request is read (kRefusalReadTimeout) and answered 503
  };

  /// `place` is held for the connection's life (handed to the live session
  /// on an upgrade): a connection place, or for `over_capacity` a refusal's.
  HttpSession(boost::asio::ip::tcp::socket&& socket, WorkerPools pools, Context& context, SimulationSlots::Slot place,
              Admission admission = Admission::admitted);

  void run();

  /// After its last answer a connection reads and drops what the client
  /// still sends for at most this long and this much (do_close).
  static constexpr std::chrono::seconds kLingerTime{2};
  static constexpr std::size_t kLingerBytes = std::size_t{64} << 20;

 private:
  void do_read();
  void on_read(boost::beast::error_code ec, std::size_t bytes);
  void dispatch_request();
  void upgrade_to_live();
  void refuse_over_capacity();
  void run_on_workers(std::optional<SimulationSlots::Slot> slot);
  void watch_for_departure(const std::shared_ptr<RunControl>& control);
  void stop_watching();
  void run_preset_write(SimulationSlots::Slot slot);
  void send(Response&& response);
  template <class Message>
  void do_write(Message&& message);
  void on_write(bool close, boost::beast::error_code ec, std::size_t bytes);
  void do_close();
  void drain(std::size_t drained);
  void send_problem_and_close(http::status status, const std::string& detail,
                              const std::vector<ValidationIssue>& issues);

  boost::beast::tcp_stream stream_;
  boost::beast::flat_buffer buffer_;
  WorkerPools pools_;
  Context& context_;
  SimulationSlots::Slot place_;
  Admission admission_;
  std::optional<http::request_parser<http::string_body>> parser_;
  Request request_;
  std::optional<RequestTarget> target_;  ///< request_'s target, parsed once (set before any check reads it)
  std::shared_ptr<void> response_;  ///< the message being written; alive until on_write
  std::chrono::steady_clock::time_point started_;
};

}  // namespace flextune::server
