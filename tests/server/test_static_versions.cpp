// Content-versioned static files (versioned_page.hpp): a page names its
// scripts, styles and modules with their current content version, a request
// that asks for the current version may be cached for good, and any other
// (no version, a stale one, a page) is revalidated.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "flextune/server/content_hash.hpp"
#include "flextune/server/router.hpp"
#include "flextune/server/versioned_page.hpp"
#include "test_support.hpp"

namespace flextune::server::test {
namespace {

namespace fs = std::filesystem;
using http::verb;

constexpr const char* kImmutable = "public, max-age=31536000, immutable";

std::string file_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_file(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << text;
}

std::string version_of(const fs::path& file) { return content_version(file_text(file)); }

class StaticVersions : public ::testing::Test {
 protected:
  StaticVersions() : context_(test_settings(data_.path())) {}

  Response get(const std::string& target) { return handle_request(make_request(verb::get, target), context_); }

  TemporaryDirectory data_;
  Context context_;
};

TEST_F(StaticVersions, TheDashboardsImportMapGivesEveryModuleItsCurrentVersion) {
  const Response index = get("/");
  ASSERT_EQ(index.result(), http::status::ok);
  const std::string& page = index.body();
  const auto map_at = page.find("<script type=\"importmap\">");
  ASSERT_NE(map_at, std::string::npos);
  // Before every other script and link: an import map after a module started loading is ignored.
  EXPECT_LT(map_at, page.find("<script>"));
  EXPECT_LT(map_at, page.find("<link"));
  const fs::path web = FLEXTUNE_WEB_DIR;
  int modules = 0;
  for (const auto& entry : fs::recursive_directory_iterator(web)) {
    const std::string url = "/" + entry.path().lexically_relative(web).generic_string();
    if (url.starts_with("/node_modules/")) {
      EXPECT_EQ(page.find("\"" + url + "\":"), std::string::npos) << url;
      continue;
    }
    if (entry.path().extension() != ".js") continue;
    ++modules;
    EXPECT_NE(page.find("\"" + url + "\": \"" + url + "?v=" + version_of(entry.path()) + "\""), std::string::npos) << url;
  }
  EXPECT_GE(modules, 30);  // app.js, identify.js and js/*.js
}

TEST_F(StaticVersions, TheDashboardNamesItsScriptsAndStylesByVersion) {
  const std::string page = get("/").body();
  const fs::path web = FLEXTUNE_WEB_DIR;
  for (const std::string reference : {"node_modules/uplot/dist/uPlot.iife.min.js", "node_modules/uplot/dist/uPlot.min.css",
                                      "style.css", "app.js", "js/charts.js"}) {
    EXPECT_NE(page.find("=\"" + reference + "?v=" + version_of(web / reference) + "\""), std::string::npos) << reference;
  }
  // Not a local script or style: as written.
  for (const std::string kept : {"href=\"data:,\"", "href=\"identify.html\"", "href=\"/api/v1/health\"", "href=\"#details\""}) {
    EXPECT_NE(page.find(kept), std::string::npos) << kept;
  }
}

TEST_F(StaticVersions, OnlyTheCurrentVersionIsCachedForGood) {
  const std::string version = version_of(fs::path(FLEXTUNE_WEB_DIR) / "js/charts.js");
  const Response current = get("/js/charts.js?v=" + version);
  ASSERT_EQ(current.result(), http::status::ok);
  EXPECT_EQ(current[http::field::cache_control], kImmutable);
  EXPECT_EQ(current.body(), file_text(fs::path(FLEXTUNE_WEB_DIR) / "js/charts.js"));
  EXPECT_EQ(get("/js/charts.js?v=0123456789abcdef")[http::field::cache_control], "no-cache");  // stale
  EXPECT_EQ(get("/js/charts.js")[http::field::cache_control], "no-cache");
  EXPECT_EQ(get("/js/charts.js?v=")[http::field::cache_control], "no-cache");
  // A page is never cached unrevalidated, whatever it is asked with: it names the versions.
  const Response page = get("/");
  EXPECT_EQ(page[http::field::cache_control], "no-cache");
  EXPECT_EQ(get("/index.html?v=" + content_version(page.body()))[http::field::cache_control], "no-cache");
  // A revalidation of the current version: 304, still cacheable for good.
  Request again = make_request(verb::get, "/js/charts.js?v=" + version);
  again.set(http::field::if_none_match, std::string(current[http::field::etag]));
  const Response not_modified = handle_request(again, context_);
  EXPECT_EQ(not_modified.result(), http::status::not_modified);
  EXPECT_EQ(not_modified[http::field::cache_control], kImmutable);
}

TEST(VersionedPage, AnEditedFileGetsANewURLAndTheMapLeavesPackagesOut) {
  TemporaryDirectory root;
  write_file(root.path() / "a.js", "export const a = 1;\n");
  write_file(root.path() / "js/b.mjs", "export const b = 2;\n");
  write_file(root.path() / "s.css", "body {}\n");
  write_file(root.path() / "node_modules/pkg/p.js", "var p;\n");
  write_file(root.path() / "sub/c.js", "var c;\n");
  const std::string html = "<html><head>\n  <link rel=\"stylesheet\" href=\"s.css\">\n"
                           "  <script type=\"module\" src=\"a.js\"></script>\n"
                           "  <script src=\"missing.js\"></script><script src=\"a.js?x=1\"></script></head></html>";
  const std::string before = versioned_page(html, root.path(), "/");
  const std::string a1 = version_of(root.path() / "a.js");
  EXPECT_NE(before.find("src=\"a.js?v=" + a1 + "\""), std::string::npos) << before;
  EXPECT_NE(before.find("href=\"s.css?v=" + version_of(root.path() / "s.css") + "\""), std::string::npos) << before;
  EXPECT_NE(before.find("src=\"missing.js\""), std::string::npos) << before;  // no such file: as written
  EXPECT_NE(before.find("src=\"a.js?x=1\""), std::string::npos) << before;    // a query of its own: as written
  EXPECT_NE(before.find("\"/js/b.mjs\": \"/js/b.mjs?v=" + version_of(root.path() / "js/b.mjs") + "\""), std::string::npos);
  EXPECT_NE(before.find("\"/sub/c.js\": \"/sub/c.js?v="), std::string::npos);
  EXPECT_EQ(before.find("node_modules"), std::string::npos) << before;
  EXPECT_LT(before.find("<script type=\"importmap\">"), before.find("<link"));

  write_file(root.path() / "a.js", "export const a = 3;\n");
  const std::string after = versioned_page(html, root.path(), "/");
  const std::string a2 = version_of(root.path() / "a.js");
  ASSERT_NE(a1, a2);
  EXPECT_NE(after.find("src=\"a.js?v=" + a2 + "\""), std::string::npos) << after;
  EXPECT_NE(after.find("\"/a.js\": \"/a.js?v=" + a2 + "\""), std::string::npos) << after;

  // A page in a folder: its references are relative to the folder; none leaves the root.
  const std::string sub = versioned_page("<head><script src=\"c.js\"></script><script src=\"../a.js\"></script></head>",
                                         root.path(), "/sub/");
  EXPECT_NE(sub.find("src=\"c.js?v=" + version_of(root.path() / "sub/c.js") + "\""), std::string::npos) << sub;
  EXPECT_NE(sub.find("src=\"../a.js\""), std::string::npos) << sub;
}

}  // namespace
}  // namespace flextune::server::test
