#include "flextune/server/http_session.hpp"

#include <sys/socket.h>

#include <array>
#include <cerrno>

#include <boost/asio/dispatch.hpp>
#include <boost/asio/post.hpp>

#include "flextune/server/access_token.hpp"
#include "flextune/server/host_check.hpp"
#include "flextune/server/live_admission.hpp"
#include "flextune/server/live_session.hpp"
#include "flextune/server/problem.hpp"
#include "flextune/server/request_log.hpp"
#include "flextune/server/router.hpp"
#include "flextune/server/transfer_coding.hpp"

namespace flextune::server {

namespace beast = boost::beast;
namespace net = boost::asio;

HttpSession::HttpSession(net::ip::tcp::socket&& socket, WorkerPools pools, Context& context, SimulationSlots::Slot place,
                         Admission admission)
    : stream_(std::move(socket)), pools_(pools), context_(context), place_(std::move(place)), admission_(admission) {
  // A response's last segment would otherwise wait for the client's delayed ACK of the one
  // before (Nagle's algorithm, about 40 ms on Linux): the page's previews are 0.1 to 1 MB.
  beast::error_code ignored;
  stream_.socket().set_option(net::ip::tcp::no_delay(true), ignored);
}

void HttpSession::run() {
  // The socket's executor is this connection's strand: run every step there.
  net::dispatch(stream_.get_executor(), beast::bind_front_handler(&HttpSession::do_read, shared_from_this()));
}

void HttpSession::do_read() {
  parser_.emplace();
  parser_->body_limit(kMaxRequestBodyBytes);
  request_ = {};
  target_.reset();
  // A connection over the cap holds its descriptor briefly.
  stream_.expires_after(admission_ == Admission::over_capacity
                            ? std::min<std::chrono::steady_clock::duration>(context_.settings.io_timeout, kRefusalReadTimeout)
                            : context_.settings.io_timeout);
  http::async_read(stream_, buffer_, *parser_, beast::bind_front_handler(&HttpSession::on_read, shared_from_this()));
}

void HttpSession::on_read(beast::error_code ec, std::size_t /*bytes*/) {
  if (ec == http::error::end_of_stream || ec == beast::error::timeout || ec == net::error::operation_aborted) {
    return do_close();
  }
  if (ec == http::error::body_limit) {
    const std::string limit = std::to_string(kMaxRequestBodyBytes);
    return send_problem_and_close(http::status::payload_too_large, "the request body is larger than " + limit + " bytes",
                                  {{"(body)", "more than " + limit + " bytes", "must be at most " + limit + " bytes"}});
  }
  if (ec) {
    // A malformed request: answer once (the write fails harmlessly when the
    // peer is gone), then close.
    if (ec.category() == make_error_code(http::error::bad_target).category()) {
      return send_problem_and_close(http::status::bad_request, "malformed HTTP request: " + ec.message(), {});
    }
    return do_close();
  }
  // Before the body is trusted: a framing this server does not decode left
  // the rest of the body in buffer_ as if it were the next request.
  if (auto refusal = transfer_coding_refusal(parser_->get())) {
    return send_problem_and_close(refusal->status(), refusal->what(), refusal->issues());
  }
  started_ = std::chrono::steady_clock::now();
  request_ = parser_->release();
  if (admission_ == Admission::over_capacity) return refuse_over_capacity();
  // Parsed once: every check below and the router read this.
  target_ = parse_request_target(to_std(request_.target()));
  if (!target_) return send(problem_for(request_, malformed_target_error(to_std(request_.target()))));
  // Before anything else, the live endpoint's Origin check included (it trusts Host).
  if (auto refusal = host_refusal(request_, *target_, context_.settings)) return send(problem_for(request_, *refusal));
  if (targets_live_endpoint(*target_)) return upgrade_to_live();
  dispatch_request();
}

void HttpSession::upgrade_to_live() {
  // The router checks the token of every other /api request; an upgrade
  // never reaches the router.
  if (!has_valid_token(request_, *target_, context_.settings)) return send(problem_for(request_, token_refusal()));
  if (auto refusal = live_upgrade_refusal(request_, *target_, context_.settings)) {
    return send(problem_for(request_, *refusal));
  }
  auto slot = context_.live_slots.try_acquire();
  if (!slot) {
    const std::string capacity = std::to_string(context_.live_slots.capacity());
    HttpError busy(http::status::service_unavailable, "all " + capacity + " live sessions are taken; retry shortly",
                   {{"live sessions", capacity, "must not exceed " + capacity + " (flextune serve --max-live-sessions)"}});
    busy.headers.emplace_back(http::field::retry_after, "5");
    return send(problem_for(request_, busy));
  }
  log_request(*context_.log, to_std(request_.method_string()), to_std(request_.target()), 101, 0,
              std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started_).count());
  // The connection now belongs to the live session; this HTTP session ends
  // when the last handler holding it returns.
  std::make_shared<LiveSession>(std::move(stream_), pools_.live, context_, std::move(*slot), std::move(place_))
      ->run(std::move(request_));
}

void HttpSession::refuse_over_capacity() {
  request_.keep_alive(false);  // the place it used is needed by the next one over the cap
  const std::string capacity = std::to_string(context_.connection_slots.capacity());
  HttpError full(http::status::service_unavailable, "all " + capacity + " connections are open; retry shortly",
                 {{"open connections", capacity, "must not exceed " + capacity + " (flextune serve --max-connections)"}});
  full.headers.emplace_back(http::field::retry_after, "1");
  send(problem_for(request_, full));
}

void HttpSession::dispatch_request() {
  // Without the token the router answers 401 at once, here: a refused
  // request must not wait for (or take) a simulation slot or a worker.
  // Every request that would leave the I/O thread is under /api.
  const Work kind =
      has_valid_token(request_, *target_, context_.settings) ? work_kind(request_.method(), *target_) : Work::io_thread;
  switch (kind) {
    case Work::io_thread:
      return send(handle_request(request_, *target_, context_));
    case Work::preset_write: {
      auto slot = context_.preset_write_slots.try_acquire();
      if (!slot) {
        const std::string capacity = std::to_string(context_.preset_write_slots.capacity());
        HttpError busy(http::status::too_many_requests, capacity + " preset writes are already waiting; retry shortly",
                       {{"queued preset writes", capacity, "must not exceed " + capacity}});
        busy.headers.emplace_back(http::field::retry_after, "1");
        return send(problem_for(request_, busy));
      }
      return run_preset_write(std::move(*slot));
    }
    case Work::simulation:
    case Work::analysis: {
      SimulationSlots& slots = kind == Work::simulation ? context_.simulation_slots : context_.analysis_slots;
      const std::string what = kind == Work::simulation ? "simulation" : "analysis";
      auto slot = slots.try_acquire();
      if (!slot) {
        Response busy = problem_response(
            http::status::too_many_requests,
            "all " + std::to_string(slots.capacity()) + " " + what + " slots are busy; retry shortly",
            {{"concurrent " + what + "s", std::to_string(slots.capacity()),
              "must not exceed " + std::to_string(slots.capacity())}},
            std::string(request_.target()), request_.version());
        busy.set(http::field::retry_after, "1");
        return send(std::move(busy));
      }
      return run_on_workers(std::move(slot));
    }
  }
}

void HttpSession::run_on_workers(std::optional<SimulationSlots::Slot> slot) {
  // The request's deadline covers the work of its simulation slot.
  auto control = std::make_shared<RunControl>(slot ? context_.settings.request_budget_s : 0.0);
  watch_for_departure(control);
  // No read is pending while the work runs, so request_ is not touched
  // elsewhere; the response comes back to the strand for the write.
  net::post(pools_.requests, [self = shared_from_this(), slot = std::move(slot), control]() mutable {
    Response response = handle_request(self->request_, *self->target_, self->context_, *control);
    slot.reset();  // free the slot before the (possibly slow) write
    net::post(self->stream_.get_executor(), [self, control, response = std::move(response)]() mutable {
      self->stop_watching();
      if (!control->cancelled()) return self->send(std::move(response));
      // Nobody to answer: logged as nginx's 499 (client closed request).
      log_request(*self->context_.log, to_std(self->request_.method_string()), to_std(self->request_.target()), 499,
                  0, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - self->started_).count());
      self->do_close();
    });
  });
}

void HttpSession::watch_for_departure(const std::shared_ptr<RunControl>& control) {
  // No read is pending while the work runs: a wait for readability sees the
  // client's FIN or RST, or the next request of a pipelining client.
  stream_.socket().async_wait(net::socket_base::wait_read, [self = shared_from_this(), control](beast::error_code ec) {
    if (ec) return;  // operation_aborted: the work ended first (stop_watching)
    // A peek that never blocks (Asio's own receive would wait on EAGAIN).
    char byte = 0;
    const ssize_t bytes = ::recv(self->stream_.socket().native_handle(), &byte, 1, MSG_PEEK | MSG_DONTWAIT);
    if (bytes < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) {
      return self->watch_for_departure(control);  // woken with nothing to read: wait again
    }
    // End of stream (0) or a reset (< 0): the client left. Bytes: a
    // pipelined request, read after this response; the client is still there.
    if (bytes <= 0) control->cancel();
  });
}

void HttpSession::stop_watching() {
  // Only the departure wait is pending on the socket here (no read, no write yet).
  beast::error_code ignored;
  stream_.socket().cancel(ignored);
}


void HttpSession::run_preset_write(SimulationSlots::Slot slot) {
  // Its own pool: a write must not wait behind simulations on the request workers.
  net::post(pools_.presets, [self = shared_from_this(), slot = std::optional(std::move(slot))]() mutable {
    Response response = handle_request(self->request_, *self->target_, self->context_);
    slot.reset();  // the next write may queue while this response is written
    net::post(self->stream_.get_executor(),
              [self, response = std::move(response)]() mutable { self->send(std::move(response)); });
  });
}

void HttpSession::send(Response&& response) {
  response.set(http::field::server, kServerName);
  response.keep_alive(request_.keep_alive());
  const double duration_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started_).count();
  log_request(*context_.log, to_std(request_.method_string()), to_std(request_.target()), response.result_int(),
              response.body().size(), duration_ms);
  if (request_.method() == http::verb::head) {
    // Same header fields (Content-Length included), no body.
    http::response<http::empty_body> head(std::move(response.base()));
    return do_write(std::move(head));
  }
  do_write(std::move(response));
}

template <class Message>
void HttpSession::do_write(Message&& message) {
  auto shared = std::make_shared<std::decay_t<Message>>(std::forward<Message>(message));
  response_ = shared;
  stream_.expires_after(context_.settings.io_timeout);
  http::async_write(stream_, *shared,
                    beast::bind_front_handler(&HttpSession::on_write, shared_from_this(), shared->need_eof()));
}

void HttpSession::on_write(bool close, beast::error_code ec, std::size_t /*bytes*/) {
  if (ec) return do_close();
  response_.reset();
  if (close) return do_close();
  do_read();
}

void HttpSession::send_problem_and_close(http::status status, const std::string& detail,
                                         const std::vector<ValidationIssue>& issues) {
  started_ = std::chrono::steady_clock::now();
  // The header was read (or partly read): keep its method and target for the log.
  request_ = {};
  // Beast throws on verb::unknown (a request line that did not parse): keep
  // only a method it knows, so a garbage request cannot end the process.
  if (const http::verb method = parser_->get().method(); method != http::verb::unknown) request_.method(method);
  request_.target(parser_->get().target());
  request_.keep_alive(false);
  Response response = problem_response(status, detail, issues, std::string(request_.target()), 11);
  response.set(http::field::connection, "close");
  send(std::move(response));
}

void HttpSession::do_close() {
  beast::error_code ec;
  stream_.socket().shutdown(net::ip::tcp::socket::shutdown_send, ec);
  // A socket closed with unread bytes sends a reset, which can reach the
  // client before it has read the answer: a 413 to a client still sending
  // its body looked like a broken pipe. So what it still sends is read and
  // dropped for a bounded while (a lingering close, as Apache's and nginx's).
  stream_.expires_after(kLingerTime);
  drain(0);
}

void HttpSession::drain(std::size_t drained) {
  auto scratch = std::make_shared<std::array<char, 16384>>();
  stream_.async_read_some(net::buffer(*scratch), [self = shared_from_this(), scratch, drained](beast::error_code ec,
                                                                                               std::size_t bytes) {
    // The end of the stream, the timeout or enough: the session ends and the socket closes.
    if (ec || drained + bytes > kLingerBytes) return;
    self->drain(drained + bytes);
  });
}

}  // namespace flextune::server
