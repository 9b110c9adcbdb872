// A real server in this process on a free 127.0.0.1 port, run by a thread
// and stopped (and joined) on destruction.
#pragma once

#include <thread>

#include "flextune/server/server.hpp"

namespace flextune::server::test {

class LiveServer {
 public:
  explicit LiveServer(ServerSettings settings) : server_(std::move(settings)), thread_([this] { server_.run(); }) {}
  ~LiveServer() {
    server_.stop();
    thread_.join();
  }
  LiveServer(const LiveServer&) = delete;
  LiveServer& operator=(const LiveServer&) = delete;

  [[nodiscard]] unsigned short port() const { return server_.port(); }

 private:
  Server server_;
  std::thread thread_;
};

}  // namespace flextune::server::test
