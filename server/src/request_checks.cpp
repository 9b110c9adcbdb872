#include "flextune/server/request_checks.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>

#include "flextune/api/document.hpp"
#include "flextune/errors.hpp"
#include "flextune/server/problem.hpp"

namespace flextune::server {
namespace {

std::string lowercase(std::string_view text) {
  std::string out(text);
  for (auto& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

/// The media type of a Content-Type or Accept item, without parameters.
std::string media_type(std::string_view value) {
  const auto semicolon = value.find(';');
  std::string_view type = value.substr(0, semicolon);
  while (!type.empty() && type.front() == ' ') type.remove_prefix(1);
  while (!type.empty() && type.back() == ' ') type.remove_suffix(1);
  return lowercase(type);
}

bool accept_lists(const Request& request, const std::string& type) {
  const auto it = request.find(http::field::accept);
  if (it == request.end()) return false;
  std::string_view accept = to_std(it->value());
  while (!accept.empty()) {
    const auto comma = accept.find(',');
    if (media_type(accept.substr(0, comma)) == type) return true;
    if (comma == std::string_view::npos) break;
    accept.remove_prefix(comma + 1);
  }
  return false;
}

}  // namespace

void require_json_content_type(const Request& request) {
  const auto it = request.find(http::field::content_type);
  const std::string type = it == request.end() ? std::string() : media_type(to_std(it->value()));
  if (type != "application/json") {
    throw HttpError(http::status::unsupported_media_type, "the body must be JSON",
                    {{"Content-Type", type.empty() ? "(absent)" : type, "must be application/json"}});
  }
}

nlohmann::json parse_json_body(const Request& request) {
  require_json_content_type(request);
  try {
    return api::parse_json_document(request.body(), "(body)");
  } catch (const ValidationError& e) {
    // A syntax error or a repeated key is a malformed request (400); a document over api's
    // depth or length limits is well-formed but refused (422, by the router).
    for (const auto& issue : e.issues()) {
      if (issue.limit == api::kInvalidJson || issue.limit == api::kRepeatedKey) {
        throw HttpError(http::status::bad_request, "the body is not valid JSON", e.issues());
      }
    }
    throw;
  }
}

std::size_t query_size(const RequestTarget& target, const std::string& key, std::size_t fallback, std::size_t min,
                       std::size_t max) {
  const auto it = target.query.find(key);
  if (it == target.query.end()) return fallback;
  const std::string& text = it->second;
  std::size_t value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  const std::string rule = "must be a whole number in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
  if (ec != std::errc() || end != text.data() + text.size() || value < min || value > max) {
    throw HttpError(http::status::bad_request, "query parameter " + key + " is out of range", {{key, text, rule}});
  }
  return value;
}

namespace {

/// `text` as a finite decimal number in [min, max], or nothing: strtod also
/// reads hexadecimal ("0x10" as 16), "inf" and "nan", which are refused.
std::optional<double> decimal_in_range(const std::string& text, double min, double max) {
  const bool decimal = !text.empty() && text.find_first_not_of("0123456789+-.eE") == std::string::npos;
  if (!decimal) return std::nullopt;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(value) || value < min || value > max) return std::nullopt;
  return value;
}

std::string range_rule(double min, double max) {
  return "[" + format_number(min) + ", " + format_number(max) + "]";
}

}  // namespace

std::optional<double> query_number(const RequestTarget& target, const std::string& key, double min, double max) {
  const auto it = target.query.find(key);
  if (it == target.query.end()) return std::nullopt;
  const auto value = decimal_in_range(it->second, min, max);
  if (!value) {
    throw HttpError(http::status::bad_request, "query parameter " + key + " is out of range",
                    {{key, it->second, "must be a number in " + range_rule(min, max)}});
  }
  return value;
}

std::optional<std::vector<double>> query_numbers(const RequestTarget& target, const std::string& key, int count,
                                                 double min, double max) {
  const auto it = target.query.find(key);
  if (it == target.query.end()) return std::nullopt;
  std::vector<double> values;
  std::string_view rest = it->second;
  bool well_formed = true;
  // At most count + 1 entries are read: enough to tell that there are too many.
  for (int i = 0; well_formed && i <= count; ++i) {
    const std::size_t comma = rest.find(',');
    const auto value = decimal_in_range(std::string(rest.substr(0, comma)), min, max);
    well_formed = value.has_value();
    if (value) values.push_back(*value);
    if (comma == std::string_view::npos) break;
    rest = rest.substr(comma + 1);
  }
  if (!well_formed || static_cast<int>(values.size()) != count) {
    throw HttpError(http::status::bad_request, "query parameter " + key + " is not " + std::to_string(count) + " numbers",
                    {{key, it->second,
                      "must be " + std::to_string(count) + " comma-separated numbers in " + range_rule(min, max)}});
  }
  return values;
}

bool query_flag(const RequestTarget& target, const std::string& key, bool fallback) {
  const auto it = target.query.find(key);
  if (it == target.query.end()) return fallback;
  if (it->second == "true") return true;
  if (it->second == "false") return false;
  throw HttpError(http::status::bad_request, "query parameter " + key + " is not true or false",
                  {{key, it->second, "must be true or false"}});
}

std::vector<api::SeriesColumn> query_series_columns(const RequestTarget& target, int joints, bool spatial) {
  const auto all = api::series_columns(joints, spatial);
  const auto it = target.query.find("columns");
  if (it == target.query.end()) return {all.begin(), all.end()};
  std::vector<std::string_view> asked;
  std::string_view rest = it->second;
  while (!rest.empty()) {
    const std::size_t comma = rest.find(',');
    asked.push_back(rest.substr(0, comma));
    rest = comma == std::string_view::npos ? std::string_view() : rest.substr(comma + 1);
  }
  std::string allowed;
  for (const auto& column : all) allowed += (allowed.empty() ? "" : ", ") + std::string(column.name);
  for (const std::string_view name : asked) {
    const bool known = std::any_of(all.begin(), all.end(), [&](const api::SeriesColumn& c) { return c.name == name; });
    if (!known) {
      throw HttpError(http::status::bad_request, "query parameter columns names an unknown column",
                      {{"columns", std::string(name), "must be a comma-separated list of: " + allowed}});
    }
  }
  std::vector<api::SeriesColumn> kept;
  for (const auto& column : all) {
    if (column.name == "t_s" || std::find(asked.begin(), asked.end(), column.name) != asked.end()) kept.push_back(column);
  }
  return kept;
}

OutputFormat output_format(const Request& request, const RequestTarget& target, const std::string& offered) {
  const auto offers = [&](const std::string& name) { return offered.find(name) != std::string::npos; };
  if (const auto it = target.query.find("format"); it != target.query.end()) {
    const std::string& f = it->second;
    if (f == "json" && offers("json")) return OutputFormat::json;
    if (f == "csv" && offers("csv")) return OutputFormat::csv;
    if (f == "markdown" && offers("markdown")) return OutputFormat::markdown;
    if (f == "bundle" && offers("bundle")) return OutputFormat::bundle;
    throw HttpError(http::status::bad_request, "unknown format", {{"format", f, "must be one of: " + offered}});
  }
  if (offers("csv") && accept_lists(request, "text/csv")) return OutputFormat::csv;
  if (offers("markdown") && accept_lists(request, "text/markdown")) return OutputFormat::markdown;
  return OutputFormat::json;
}

}  // namespace flextune::server
