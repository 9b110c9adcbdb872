// Content types of the static files, by extension.
#pragma once

#include <string_view>

namespace flextune::server {

/// "text/html; charset=utf-8" for ".html", ...; "application/octet-stream"
/// for an unknown extension.
std::string_view mime_type_for(std::string_view path);

}  // namespace flextune::server
