// A small blocking HTTP/1.1 client over Beast for the tests: one connection
// per request to 127.0.0.1, with a timeout so a stuck server fails the test
// instead of hanging it.
#pragma once

#include <chrono>
#include <string>

#include "flextune/server/http.hpp"

namespace flextune::server::test {

/// Sends `request` to 127.0.0.1:`port` and reads the whole response
/// (HEAD responses without a body). Throws boost::system::system_error.
Response send_request(unsigned short port, Request request,
                      std::chrono::seconds timeout = std::chrono::seconds(30));

/// Shorthand: builds the request with make_request and sends it.
Response send(unsigned short port, http::verb method, const std::string& target, const std::string& body = "",
              const std::string& content_type = "application/json");

}  // namespace flextune::server::test
