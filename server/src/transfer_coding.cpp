#include "flextune/server/transfer_coding.hpp"

#include <algorithm>
#include <string>
#include <string_view>
#include <vector>

#include <boost/beast/core/string.hpp>

namespace flextune::server {
namespace {

/// The codings of every Transfer-Encoding field, in order: the list elements
/// split at commas, optional whitespace trimmed, empty elements dropped
/// (RFC 9110 section 5.6.1).
std::vector<std::string_view> codings_of(const Request& request, std::string& joined) {
  std::vector<std::string_view> codings;
  const auto [first, last] = request.equal_range(http::field::transfer_encoding);
  for (auto it = first; it != last; ++it) {
    if (!joined.empty()) joined += ", ";
    joined += to_std(it->value());
  }
  std::string_view rest = joined;
  while (!rest.empty()) {
    const auto comma = rest.find(',');
    std::string_view element = rest.substr(0, comma);
    while (!element.empty() && (element.front() == ' ' || element.front() == '\t')) element.remove_prefix(1);
    while (!element.empty() && (element.back() == ' ' || element.back() == '\t')) element.remove_suffix(1);
    if (!element.empty()) codings.push_back(element);
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  return codings;
}

bool is_chunked(std::string_view coding) {
  return boost::beast::iequals(boost::beast::string_view(coding.data(), coding.size()), "chunked");
}

}  // namespace

std::optional<HttpError> transfer_coding_refusal(const Request& request) {
  if (request.find(http::field::transfer_encoding) == request.end()) return std::nullopt;
  std::string value;
  const std::vector<std::string_view> codings = codings_of(request, value);
  const std::string rule = "must be chunked, once and last (RFC 9112 section 6.3)";
  if (request.version() < 11) {
    return HttpError(http::status::bad_request, "an HTTP/1.0 request must not use Transfer-Encoding (RFC 9112 section 6.1)",
                     {{"Transfer-Encoding", value, "must be absent in HTTP/1.0"}});
  }
  const auto chunked = std::count_if(codings.begin(), codings.end(), is_chunked);
  if (codings.empty() || !is_chunked(codings.back()) || chunked > 1) {
    return HttpError(http::status::bad_request,
                     "the request body's length cannot be determined: chunked must be the final transfer coding, "
                     "applied once",
                     {{"Transfer-Encoding", value, rule}});
  }
  if (codings.size() > 1) {
    return HttpError(http::status::not_implemented, "this server decodes no transfer coding but chunked",
                     {{"Transfer-Encoding", value, "must be chunked alone (RFC 9112 section 6.1)"}});
  }
  return std::nullopt;
}

}  // namespace flextune::server
