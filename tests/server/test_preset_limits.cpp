// The preset store's bounds (issue 12, item 8): the list kept in memory and
// updated by put and remove, descriptions cut there at a character, and a
// preset over kMaxPresetBytes refused as stored.
#include <string>

#include <gtest/gtest.h>

#include "flextune/server/preset_store.hpp"
#include "flextune/server/problem.hpp"
#include "test_support.hpp"

namespace flextune::server::test {
namespace {

std::string with_description(const std::string& description) {
  nlohmann::json scenario = nlohmann::json::parse(preset_text("paper-table4"));
  scenario["description"] = description;
  return scenario.dump(2) + "\n";
}

TEST(PresetLimits, AListedDescriptionIsCutAtACharacterAndAShortOneIsWhole) {
  std::string long_text;
  while (long_text.size() < 5000) long_text += "ab\xE2\x82\xAC";  // U+20AC, three bytes
  const std::string cut = listed_description(with_description(long_text));
  EXPECT_LE(cut.size(), kMaxListedDescriptionBytes);
  EXPECT_GT(cut.size(), kMaxListedDescriptionBytes - 8);
  EXPECT_TRUE(cut.ends_with("..."));
  EXPECT_NO_THROW((void)nlohmann::json(cut).dump());  // strict: throws on a cut character
  EXPECT_EQ(cut.substr(0, cut.size() - 3), long_text.substr(0, cut.size() - 3));
  const std::string story = nlohmann::json::parse(preset_text("paper-claim"))["description"];
  EXPECT_EQ(listed_description(preset_text("paper-claim")), story);  // the longest built-in, whole
  EXPECT_EQ(listed_description("not json"), "");
}

TEST(PresetLimits, TheListFollowsPutAndRemoveAndAPresetOverTheLimitIsRefused) {
  TemporaryDirectory data;
  PresetStore store(FLEXTUNE_PRESET_DIR, data.path() / "presets");
  const auto count = store.list().size();
  std::string etag;
  ASSERT_EQ(store.put("mine", with_description("short"), {}, etag), PutOutcome::created);
  auto list = store.list();
  ASSERT_EQ(list.size(), count + 1);
  EXPECT_EQ(list.back().name, "mine");
  EXPECT_EQ(list.back().etag, store.find("mine")->etag);
  EXPECT_EQ(list.back().description, "short");
  ASSERT_EQ(store.put("mine", with_description("longer"), {}, etag), PutOutcome::replaced);
  EXPECT_EQ(store.list().back().description, "longer");
  EXPECT_EQ(store.list().back().etag, etag);
  // A restart reads the same list from disk.
  EXPECT_EQ(PresetStore(FLEXTUNE_PRESET_DIR, data.path() / "presets").list().back().etag, etag);
  store.remove("mine", {});
  EXPECT_EQ(store.list().size(), count);

  const std::string too_large = with_description(std::string(kMaxPresetBytes, 'x'));
  try {
    store.put("too-large", too_large, {}, etag);
    FAIL() << "stored";
  } catch (const HttpError& e) {
    EXPECT_EQ(e.status(), http::status::payload_too_large);
    ASSERT_EQ(e.issues().size(), 1u);
    EXPECT_EQ(e.issues()[0].field, "(body)");
    EXPECT_EQ(e.issues()[0].value, std::to_string(too_large.size()) + " bytes as stored (indented JSON)");
    EXPECT_EQ(e.issues()[0].limit, "must be at most 262144 bytes (a preset)");
  }
  EXPECT_FALSE(store.find("too-large"));
  EXPECT_EQ(store.list().size(), count);
}

}  // namespace
}  // namespace flextune::server::test
