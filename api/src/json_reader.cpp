#include "json_reader.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

#include "flextune/api/document.hpp"

namespace flextune::api::detail {

std::string child_path(const std::string& parent, std::string_view key) {
  std::string segment = truncate_text(std::string(key));
  return parent.empty() ? segment : parent + "." + segment;
}

std::string index_path(const std::string& parent, std::size_t index) {
  return parent + "[" + std::to_string(index) + "]";
}

bool IssueList::covered(const std::string& field) const {
  for (const auto& f : suppressed_) {
    if (f == field) return true;
  }
  for (const auto& issue : issues()) {
    const std::string& f = issue.field;
    if (f == kDocumentField || f == field) return true;
    if (field.size() > f.size() && field.compare(0, f.size(), f) == 0 &&
        (field[f.size()] == '.' || field[f.size()] == '[')) {
      return true;
    }
  }
  return false;
}

void IssueList::add_unreported(const std::vector<ValidationIssue>& issues) {
  // Decide against the issues reported before this call only: two core
  // issues about one field are both kept.
  std::vector<ValidationIssue> kept;
  for (const auto& issue : issues) {
    if (!covered(issue.field)) kept.push_back(issue);
  }
  for (auto& issue : kept) add(std::move(issue.field), std::move(issue.value), std::move(issue.limit));
}

bool read_number(IssueList& issues, const json& value, const std::string& field, double& out) {
  if (!value.is_number()) {
    issues.add(field, json_text(value), "must be a number");
    return false;
  }
  const double v = value.get<double>();
  if (!std::isfinite(v)) {
    issues.add(field, json_text(value), "must be a finite number");
    return false;
  }
  out = v;
  return true;
}

bool read_string(IssueList& issues, const json& value, const std::string& field, std::string& out) {
  if (!value.is_string()) {
    issues.add(field, json_text(value), "must be a string");
    return false;
  }
  out = value.get<std::string>();
  return true;
}

bool read_bool(IssueList& issues, const json& value, const std::string& field, bool& out) {
  if (!value.is_boolean()) {
    issues.add(field, json_text(value), "must be a boolean");
    return false;
  }
  out = value.get<bool>();
  return true;
}

namespace {

/// Integers may be written 3 or 3.0 (JSON Schema's "integer" accepts both);
/// anything else, or a value outside Int's range, is reported.
template <class Int>
bool read_integer(IssueList& issues, const json& value, const std::string& field, Int& out) {
  using Limits = std::numeric_limits<Int>;
  const std::string range =
      "must be an integer in [" + std::to_string(Limits::min()) + ", " + std::to_string(Limits::max()) + "]";
  if (value.is_number_unsigned()) {
    const auto v = value.get<std::uint64_t>();
    if (v > static_cast<std::uint64_t>(Limits::max())) {
      issues.add(field, json_text(value), range);
      return false;
    }
    out = static_cast<Int>(v);
    return true;
  }
  if (value.is_number_integer()) {
    const auto v = value.get<std::int64_t>();
    if (v < static_cast<std::int64_t>(Limits::min()) || v > static_cast<std::int64_t>(Limits::max())) {
      issues.add(field, json_text(value), range);
      return false;
    }
    out = static_cast<Int>(v);
    return true;
  }
  if (value.is_number_float()) {
    const double v = value.get<double>();
    if (!std::isfinite(v) || std::floor(v) != v) {
      issues.add(field, json_text(value), "must be an integer");
      return false;
    }
    // min() is a power of two and exact; max() + 1 is too, so compare with it.
    const double lower = static_cast<double>(Limits::min());
    const double upper_exclusive = -lower;
    if (v < lower || v >= upper_exclusive) {
      issues.add(field, json_text(value), range);
      return false;
    }
    out = static_cast<Int>(v);
    return true;
  }
  issues.add(field, json_text(value), "must be an integer");
  return false;
}

}  // namespace

bool read_int(IssueList& issues, const json& value, const std::string& field, int& out) {
  return read_integer(issues, value, field, out);
}

bool read_long(IssueList& issues, const json& value, const std::string& field, long& out) {
  return read_integer(issues, value, field, out);
}

bool read_joint_vector(IssueList& issues, const json& value, const std::string& field, int entries,
                       JointVector& out) {
  if (!value.is_array() || value.size() != static_cast<std::size_t>(entries)) {
    issues.add(field, json_text(value), "must be an array of " + std::to_string(entries) + " numbers");
    return false;
  }
  JointVector v = JointVector::Zero(entries);
  bool ok = true;
  for (int i = 0; i < entries; ++i) {
    ok = read_number(issues, value[static_cast<std::size_t>(i)], index_path(field, static_cast<std::size_t>(i)), v(i)) &&
         ok;
  }
  if (ok) out = v;
  return ok;
}

bool read_pair(IssueList& issues, const json& value, const std::string& field, std::array<double, 2>& out) {
  JointVector v;
  if (!read_joint_vector(issues, value, field, 2, v)) return false;
  out = {v(0), v(1)};
  return true;
}

bool read_vec2(IssueList& issues, const json& value, const std::string& field, Vec2& out) {
  std::array<double, 2> v{};
  if (!read_pair(issues, value, field, v)) return false;
  out = Vec2(v[0], v[1]);
  return true;
}

ObjectReader::ObjectReader(IssueList& issues, const json* object, std::string path,
                           std::span<const std::string_view> allowed)
    : issues_(&issues), object_(object), path_(std::move(path)) {
  if (object_ == nullptr) return;
  if (!object_->is_object()) {
    issues_->add(path_.empty() ? std::string(kDocumentField) : path_, json_text(*object_), "must be an object");
    object_ = nullptr;
    return;
  }
  std::string allowed_list;
  for (const auto& key : allowed) {
    if (!allowed_list.empty()) allowed_list += ", ";
    allowed_list += key;
  }
  for (const auto& [key, member] : object_->items()) {
    bool known = false;
    for (const auto& a : allowed) known = known || a == key;
    // An empty key is named "" so that the issue still says where it is.
    const std::string shown_key = key.empty() ? "\"\"" : key;
    if (!known) issues_->add(field(shown_key), truncate_text(shown_key), "unknown field; allowed: " + allowed_list);
  }
}

const json* ObjectReader::find(std::string_view key, Presence presence) const {
  if (object_ == nullptr) return nullptr;
  const auto it = object_->find(key);
  if (it == object_->end()) {
    if (presence == Presence::required) issues_->add(field(key), "(missing)", "is required");
    return nullptr;
  }
  return &*it;
}

bool ObjectReader::read(std::string_view key, double& out, Presence presence) const {
  const json* v = find(key, presence);
  return v != nullptr && read_number(*issues_, *v, field(key), out);
}

bool ObjectReader::read(std::string_view key, std::optional<double>& out) const {
  double value = 0;
  if (!read(key, value)) return false;
  out = value;
  return true;
}

bool ObjectReader::read(std::string_view key, std::string& out, Presence presence) const {
  const json* v = find(key, presence);
  return v != nullptr && read_string(*issues_, *v, field(key), out);
}

bool ObjectReader::read(std::string_view key, bool& out, Presence presence) const {
  const json* v = find(key, presence);
  return v != nullptr && read_bool(*issues_, *v, field(key), out);
}

bool ObjectReader::read(std::string_view key, int& out, Presence presence) const {
  const json* v = find(key, presence);
  return v != nullptr && read_int(*issues_, *v, field(key), out);
}

bool ObjectReader::read(std::string_view key, long& out, Presence presence) const {
  const json* v = find(key, presence);
  return v != nullptr && read_long(*issues_, *v, field(key), out);
}

bool ObjectReader::read(std::string_view key, Vec2& out, Presence presence) const {
  const json* v = find(key, presence);
  return v != nullptr && read_vec2(*issues_, *v, field(key), out);
}

bool ObjectReader::read(std::string_view key, JointVector& out, int entries, Presence presence) const {
  const json* v = find(key, presence);
  return v != nullptr && read_joint_vector(*issues_, *v, field(key), entries, out);
}

bool ObjectReader::read(std::string_view key, std::array<double, 2>& out, Presence presence) const {
  const json* v = find(key, presence);
  return v != nullptr && read_pair(*issues_, *v, field(key), out);
}

ObjectReader ObjectReader::object(std::string_view key, std::span<const std::string_view> allowed,
                                  Presence presence) const {
  return ObjectReader(*issues_, find(key, presence), field(key), allowed);
}

const json* ObjectReader::array(std::string_view key, Presence presence) const {
  const json* v = find(key, presence);
  if (v != nullptr && !v->is_array()) {
    issues_->add(field(key), json_text(*v), "must be an array");
    return nullptr;
  }
  return v;
}

}  // namespace flextune::api::detail
