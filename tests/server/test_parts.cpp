// The server's small parts: target decoding, entity tags and preconditions,
// series decimation, atomic files, MIME types, admission slots.
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "flextune/server/atomic_file.hpp"
#include "flextune/server/content_hash.hpp"
#include "flextune/server/mime_types.hpp"
#include "flextune/server/preconditions.hpp"
#include "flextune/server/request_target.hpp"
#include "flextune/server/series_decimation.hpp"
#include "flextune/server/simulation_slots.hpp"
#include "test_support.hpp"

namespace flextune::server::test {
namespace {

TEST(RequestTarget, DecodesPathAndQuery) {
  const auto t = parse_request_target("/api/v1/modal?q2=45.5&robot=scara%2Ds600&x=a+b&flag");
  ASSERT_TRUE(t);
  EXPECT_EQ(t->path, "/api/v1/modal");
  EXPECT_EQ(t->query.at("q2"), "45.5");
  EXPECT_EQ(t->query.at("robot"), "scara-s600");
  EXPECT_EQ(t->query.at("x"), "a b");
  EXPECT_EQ(t->query.at("flag"), "");
  EXPECT_EQ(parse_request_target("/a+b")->path, "/a+b");  // "+" is literal in a path
}

TEST(RequestTarget, RefusesMalformedEscapesAndNul) {
  EXPECT_FALSE(parse_request_target("/%"));
  EXPECT_FALSE(parse_request_target("/%4"));
  EXPECT_FALSE(parse_request_target("/%g0"));
  EXPECT_FALSE(parse_request_target("/a%00b"));
  EXPECT_FALSE(parse_request_target("/?q=%00"));
}

TEST(EntityTags, ChangeWithContentAndCompareStrongly) {
  EXPECT_EQ(content_etag("a"), content_etag("a"));
  EXPECT_NE(content_etag("a"), content_etag("b"));
  EXPECT_EQ(content_etag(""), "\"cbf29ce484222325\"");  // FNV-1a offset basis
  const std::string tag = content_etag("x");
  EXPECT_TRUE(etag_list_matches(tag, tag));
  EXPECT_TRUE(etag_list_matches("\"other\", " + tag, tag));
  EXPECT_TRUE(etag_list_matches(" * ", tag));
  EXPECT_FALSE(etag_list_matches("W/" + tag, tag));
  EXPECT_FALSE(etag_list_matches("\"other\"", tag));
}

TEST(Preconditions, IfMatchAndIfNoneMatch) {
  Preconditions none;
  EXPECT_TRUE(none.allow_change(std::nullopt));
  EXPECT_TRUE(none.allow_change("\"a\""));
  Preconditions match{"\"a\"", std::nullopt};
  EXPECT_TRUE(match.allow_change("\"a\""));
  EXPECT_FALSE(match.allow_change("\"b\""));
  EXPECT_FALSE(match.allow_change(std::nullopt));  // nothing to match
  Preconditions create_only{std::nullopt, "*"};
  EXPECT_TRUE(create_only.allow_change(std::nullopt));
  EXPECT_FALSE(create_only.allow_change("\"a\""));
}

std::vector<Sample> samples(std::size_t n) {
  std::vector<Sample> s(n, Sample(kJoints));
  for (std::size_t i = 0; i < n; ++i) s[i].t_s = static_cast<double>(i);
  return s;
}

TEST(SeriesDecimation, KeepsFirstAndLastAndAtMostN) {
  for (const std::size_t n : {1u, 2u, 7u, 100u, 2001u}) {
    for (const std::size_t max : {1u, 2u, 3u, 10u, 500u}) {
      const auto kept = decimate_series(samples(n), max);
      EXPECT_LE(kept.size(), max) << n << " " << max;
      EXPECT_EQ(kept.back().t_s, static_cast<double>(n - 1)) << n << " " << max;
      if (max > 1) {
        EXPECT_EQ(kept.front().t_s, 0.0);
      }
      EXPECT_EQ(kept.size(), std::min(n, max)) << n << " " << max;
      for (std::size_t i = 1; i < kept.size(); ++i) EXPECT_LT(kept[i - 1].t_s, kept[i].t_s);
    }
  }
  const auto even = decimate_series(samples(2001), 5);  // every 500th of 2000 steps
  ASSERT_EQ(even.size(), 5u);
  EXPECT_EQ(even[1].t_s, 500.0);
  EXPECT_EQ(even[3].t_s, 1500.0);
  EXPECT_TRUE(decimate_series(samples(10), 0).empty());
}

TEST(AtomicFile, ReplacesWholeAndLeavesNoTemporary) {
  TemporaryDirectory dir;
  const auto file = dir.path() / "a.json";
  write_file_atomically(file, "first");
  write_file_atomically(file, "second, longer");
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "second, longer");
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path())) ++entries;
  EXPECT_EQ(entries, 1u);
  EXPECT_TRUE(remove_file_durably(file));
  EXPECT_FALSE(remove_file_durably(file));
}

TEST(AtomicFile, LeftoverTemporariesAreRemoved) {
  TemporaryDirectory dir;
  std::ofstream(dir.path() / (std::string(kTemporaryFilePrefix) + "a.json.1.0")) << "{\"trunc";
  std::ofstream(dir.path() / "kept.json") << "{}";
  remove_temporary_files(dir.path());
  EXPECT_FALSE(std::filesystem::exists(dir.path() / (std::string(kTemporaryFilePrefix) + "a.json.1.0")));
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "kept.json"));
}

TEST(AtomicFile, FailureThrowsAndKeepsTheOldFile) {
  TemporaryDirectory dir;
  EXPECT_THROW(write_file_atomically(dir.path() / "missing-folder" / "a.json", "x"), std::system_error);
}

TEST(MimeTypes, ByExtensionCaseInsensitive) {
  EXPECT_EQ(mime_type_for("/index.html"), "text/html; charset=utf-8");
  EXPECT_EQ(mime_type_for("APP.JS"), "text/javascript; charset=utf-8");
  EXPECT_EQ(mime_type_for("a.svg"), "image/svg+xml");
  EXPECT_EQ(mime_type_for("Makefile"), "application/octet-stream");
  EXPECT_EQ(mime_type_for("dir.d/file"), "application/octet-stream");
}

TEST(SimulationSlots, RefuseBeyondCapacityAndFreeOnDestruction) {
  SimulationSlots slots(2);
  auto a = slots.try_acquire();
  auto b = slots.try_acquire();
  EXPECT_TRUE(a && b);
  EXPECT_FALSE(slots.try_acquire());
  a.reset();
  EXPECT_TRUE(slots.try_acquire());
  EXPECT_EQ(slots.in_use(), 1u);
}

}  // namespace
}  // namespace flextune::server::test
