// Checks shared by the handlers: content type, JSON body, query parameters.
// Each throws HttpError naming the field, the value and the limit.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "flextune/api/series_columns.hpp"
#include "flextune/server/http.hpp"
#include "flextune/server/request_target.hpp"

namespace flextune::server {

/// 415 unless Content-Type is application/json (parameters allowed).
void require_json_content_type(const Request& request);

/// The body as a JSON document within api's limits (depth, array length).
/// Syntax errors: 400 with the parser's position; limits: 422.
nlohmann::json parse_json_body(const Request& request);

/// An integer query parameter in [min, max]; `fallback` when absent. 400 otherwise.
std::size_t query_size(const RequestTarget& target, const std::string& key, std::size_t fallback, std::size_t min,
                       std::size_t max);

/// A number query parameter in [min, max]; nullopt when absent. 400 otherwise.
std::optional<double> query_number(const RequestTarget& target, const std::string& key, double min, double max);

/// The query parameter `key` as exactly `count` comma-separated decimal
/// numbers, each in [min, max]; nothing when absent; 400 naming it otherwise.
std::optional<std::vector<double>> query_numbers(const RequestTarget& target, const std::string& key, int count,
                                                 double min, double max);

/// A yes/no query parameter: "true" or "false"; `fallback` when absent. 400 otherwise.
bool query_flag(const RequestTarget& target, const std::string& key, bool fallback);

/// ?columns=a,b,...: the series columns to return for a robot of `joints`
/// joints (names of api::series_columns(joints), in that table's order, t_s
/// always first); every column when absent. 400 naming an unknown column
/// and the allowed names.
std::vector<api::SeriesColumn> query_series_columns(const RequestTarget& target, int joints, bool spatial = false);

/// Output formats a handler offers; `format` from ?format= wins over Accept.
enum class OutputFormat { json, csv, markdown, bundle };

/// ?format=json|csv|markdown|bundle (only those in `offered`, a list like
/// "json, csv"), else text/csv or text/markdown in Accept, else json.
OutputFormat output_format(const Request& request, const RequestTarget& target, const std::string& offered);

}  // namespace flextune::server
