// Pages whose scripts, styles and modules are named by their content, so a
// browser may keep them for good and a reload asks only for the page.
// An HTML page is served with
// - every local script and stylesheet it names (src="x.js", href="y.css")
//   as "x.js?v=<version>", the version being content_version of the file;
// - an import map, before its first <script> or <link>, that maps every
//   module below the web root ("/js/charts.js", found by walking the root,
//   node_modules left out) to "/js/charts.js?v=<version>", so the modules'
//   own imports ("./js/charts.js", resolved to that URL) and the dynamic
//   ones get the versioned URL too.
// static_files.cpp answers a "?v=" that is the file's current version with
// Cache-Control immutable; the page itself stays no-cache, so an edited file
// gets a new URL at the next load.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace flextune::server {

/// `html` (the text of a page whose folder has the URL path `page_url_dir`,
/// "/" for the web root, "/sub/" below it) with its local .js and .css
/// references versioned and the import map inserted. References that are
/// absolute URLs, carry a query, fragment or escape, or name no file inside
/// the root are left as they are.
std::string versioned_page(std::string_view html, const std::filesystem::path& web_root,
                           std::string_view page_url_dir);

/// The import map alone: {"imports": {"/app.js": "/app.js?v=...", ...}},
/// keys sorted, every .js and .mjs file below `web_root` outside node_modules.
std::string module_import_map(const std::filesystem::path& web_root);

}  // namespace flextune::server
