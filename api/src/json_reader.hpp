// Reading JSON into structs while collecting every structural issue: wrong
// types, unknown keys, missing required keys, bad enum names, non-finite
// numbers. Each issue names the field (a JSON path such as
// "laws[1].gains.kp[0]"), the value (as JSON text, cut to 60 characters) and
// the rule it broke. Internal to flextune_api.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "flextune/api/enum_names.hpp"
#include "flextune/api/value_text.hpp"
#include "flextune/errors.hpp"
#include "flextune/types.hpp"

namespace flextune::api::detail {

using nlohmann::json;

using api::json_text;
using api::kMaxValueText;
using api::truncate_text;

/// "key" below the document, "parent.key" below an object; a key is
/// truncated like a value so a hostile key cannot blow up a message.
std::string child_path(const std::string& parent, std::string_view key);
/// "parent[index]".
std::string index_path(const std::string& parent, std::size_t index);

/// The issues found so far: core's collector, plus the merging of a later
/// stage's issues the readers need.
class IssueList : public IssueCollector {
 public:
  /// Adds issues found by a later stage (core's semantic checks), except
  /// those about a field already reported or lying below one: a field that
  /// could not be read holds its default, and a complaint about that default
  /// would only repeat the first report in other words.
  void add_unreported(const std::vector<ValidationIssue>& issues);
  /// Drops later issues at exactly `field`: used where a member was given
  /// but unreadable, and core would complain about its absence from the
  /// parent ("laws[0] = mbc: needs tr5_s or gains" after a bad "gains").
  void suppress_later(std::string field) { suppressed_.push_back(std::move(field)); }

 private:
  [[nodiscard]] bool covered(const std::string& field) const;
  std::vector<std::string> suppressed_;
};

// Value readers: each checks the type of `value`, reports an issue at
// `field` and returns false when it is wrong, and leaves `out` untouched then.
bool read_number(IssueList& issues, const json& value, const std::string& field, double& out);
bool read_string(IssueList& issues, const json& value, const std::string& field, std::string& out);
bool read_bool(IssueList& issues, const json& value, const std::string& field, bool& out);
bool read_int(IssueList& issues, const json& value, const std::string& field, int& out);
bool read_long(IssueList& issues, const json& value, const std::string& field, long& out);
/// An array of exactly `entries` finite numbers ("must be an array of 3 numbers").
bool read_joint_vector(IssueList& issues, const json& value, const std::string& field, int entries,
                       JointVector& out);
/// An array of exactly two finite numbers.
bool read_pair(IssueList& issues, const json& value, const std::string& field, std::array<double, 2>& out);
bool read_vec2(IssueList& issues, const json& value, const std::string& field, Vec2& out);

template <class E, std::size_t N>
bool read_enum(IssueList& issues, const json& value, const std::string& field, const std::array<EnumName<E>, N>& names,
               E& out) {
  std::string name;
  if (!read_string(issues, value, field, name)) return false;
  const auto parsed = enum_from_name(names, name);
  if (!parsed) {
    issues.add(field, json_text(value), "must be one of: " + enum_name_list(names));
    return false;
  }
  out = *parsed;
  return true;
}

enum class Presence { optional, required };

/// A view of one JSON object: checks its type and its keys on construction,
/// then reads members. An absent optional object gives a reader that reads
/// nothing, so defaults stay in place.
class ObjectReader {
 public:
  /// `object` may be null (absent). `path` is "" for the document itself.
  ObjectReader(IssueList& issues, const json* object, std::string path, std::span<const std::string_view> allowed);

  [[nodiscard]] bool valid() const { return object_ != nullptr; }
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] std::string field(std::string_view key) const { return child_path(path_, key); }
  [[nodiscard]] IssueList& issues() const { return *issues_; }

  /// The member `key`, or null; a required absent member is reported.
  const json* find(std::string_view key, Presence presence = Presence::optional) const;

  // Members: true when present and well typed (then `out` is set).
  bool read(std::string_view key, double& out, Presence presence = Presence::optional) const;
  bool read(std::string_view key, std::optional<double>& out) const;
  bool read(std::string_view key, std::string& out, Presence presence = Presence::optional) const;
  bool read(std::string_view key, bool& out, Presence presence = Presence::optional) const;
  bool read(std::string_view key, int& out, Presence presence = Presence::optional) const;
  bool read(std::string_view key, long& out, Presence presence = Presence::optional) const;
  bool read(std::string_view key, Vec2& out, Presence presence = Presence::optional) const;
  bool read(std::string_view key, std::array<double, 2>& out, Presence presence = Presence::optional) const;
  /// An array of `entries` numbers (one per joint, or a tip's x and y).
  bool read(std::string_view key, JointVector& out, int entries, Presence presence = Presence::optional) const;

  template <class E, std::size_t N>
  bool read_enum(std::string_view key, const std::array<EnumName<E>, N>& names, E& out,
                 Presence presence = Presence::optional) const {
    const json* value = find(key, presence);
    return value != nullptr && detail::read_enum(*issues_, *value, field(key), names, out);
  }

  /// The member object `key` with its own allowed keys.
  [[nodiscard]] ObjectReader object(std::string_view key, std::span<const std::string_view> allowed,
                                    Presence presence = Presence::optional) const;

  /// The member array `key`, or null after reporting "must be an array".
  const json* array(std::string_view key, Presence presence = Presence::optional) const;

 private:
  IssueList* issues_;
  const json* object_;
  std::string path_;
};

}  // namespace flextune::api::detail
