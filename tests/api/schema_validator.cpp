#include "schema_validator.hpp"

#include <cmath>
#include <fstream>
#include <regex>
#include <set>
#include <stdexcept>

namespace flextune::api::test {

using nlohmann::json;

SchemaValidator::SchemaValidator(std::filesystem::path dir) {
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.size() > 12 && name.substr(name.size() - 12) == ".schema.json") {
      std::ifstream in(entry.path());
      schemas_[name] = json::parse(in);
    }
  }
}

const json& SchemaValidator::schema(const std::string& name) const {
  const auto it = schemas_.find(name);
  if (it == schemas_.end()) throw std::runtime_error("no schema " + name);
  return it->second;
}

const json& SchemaValidator::resolve(const std::string& ref, std::string& base) const {
  const auto hash = ref.find('#');
  const std::string file = ref.substr(0, hash);
  const std::string fragment = hash == std::string::npos ? "" : ref.substr(hash + 1);
  if (!file.empty()) base = file;
  const json& document = schema(base);
  return fragment.empty() ? document : document.at(json::json_pointer(fragment));
}

namespace {

bool has_type(const json& instance, const std::string& type) {
  if (type == "object") return instance.is_object();
  if (type == "array") return instance.is_array();
  if (type == "string") return instance.is_string();
  if (type == "boolean") return instance.is_boolean();
  if (type == "null") return instance.is_null();
  if (type == "number") return instance.is_number();
  if (type == "integer") {
    if (instance.is_number_integer()) return true;
    if (!instance.is_number_float()) return false;
    const double v = instance.get<double>();
    return std::isfinite(v) && std::floor(v) == v;
  }
  throw std::runtime_error("unknown type " + type);
}

// Keywords that only annotate, and those this validator checks.
const std::set<std::string> kAnnotations{"$schema", "$id", "$comment", "$defs", "title", "description",
                                         "default", "examples", "deprecated", "readOnly", "writeOnly"};
const std::set<std::string> kAssertions{"type",     "enum",     "const",    "properties", "required",
                                        "additionalProperties", "items",    "minItems",   "maxItems",
                                        "minimum",  "maximum",  "exclusiveMinimum", "exclusiveMaximum",
                                        "minLength", "maxLength", "pattern", "oneOf", "anyOf", "allOf", "$ref"};

}  // namespace

std::vector<std::string> SchemaValidator::validate(const json& instance, const std::string& schema_name) const {
  std::vector<std::string> errors;
  check(instance, schema(schema_name), schema_name, "", errors);
  return errors;
}

void SchemaValidator::check(const json& instance, const json& s, const std::string& base, const std::string& pointer,
                            std::vector<std::string>& errors) const {
  const std::string at = pointer.empty() ? "/" : pointer;
  if (s.is_boolean()) {
    if (!s.get<bool>()) errors.push_back(at + ": not allowed");
    return;
  }
  for (const auto& [keyword, value] : s.items()) {
    if (!kAnnotations.count(keyword) && !kAssertions.count(keyword)) {
      throw std::runtime_error("schema keyword '" + keyword + "' at " + at + " is not supported by the test validator");
    }
  }
  if (s.contains("$ref")) {
    std::string target_base = base;
    const json& target = resolve(s["$ref"].get<std::string>(), target_base);
    check(instance, target, target_base, pointer, errors);
  }
  if (s.contains("type")) {
    const json& t = s["type"];
    bool ok = false;
    if (t.is_string()) {
      ok = has_type(instance, t.get<std::string>());
    } else {
      for (const auto& one : t) ok = ok || has_type(instance, one.get<std::string>());
    }
    if (!ok) {
      errors.push_back(at + ": " + instance.dump() + " is not of type " + t.dump());
      return;
    }
  }
  if (s.contains("enum")) {
    bool found = false;
    for (const auto& v : s["enum"]) found = found || v == instance;
    if (!found) errors.push_back(at + ": " + instance.dump() + " is not one of " + s["enum"].dump());
  }
  if (s.contains("const") && s["const"] != instance) errors.push_back(at + ": must be " + s["const"].dump());
  if (instance.is_number()) {
    const double v = instance.get<double>();
    if (s.contains("minimum") && v < s["minimum"].get<double>()) errors.push_back(at + ": below minimum");
    if (s.contains("maximum") && v > s["maximum"].get<double>()) errors.push_back(at + ": above maximum");
    if (s.contains("exclusiveMinimum") && v <= s["exclusiveMinimum"].get<double>()) {
      errors.push_back(at + ": not above exclusiveMinimum");
    }
    if (s.contains("exclusiveMaximum") && v >= s["exclusiveMaximum"].get<double>()) {
      errors.push_back(at + ": not below exclusiveMaximum");
    }
  }
  if (instance.is_string()) {
    // Lengths count code points in JSON Schema; the schemas' strings are ASCII where it matters.
    const auto n = instance.get<std::string>().size();
    if (s.contains("minLength") && n < s["minLength"].get<size_t>()) errors.push_back(at + ": too short");
    if (s.contains("maxLength") && n > s["maxLength"].get<size_t>()) errors.push_back(at + ": too long");
    if (s.contains("pattern") &&
        !std::regex_search(instance.get<std::string>(), std::regex(s["pattern"].get<std::string>()))) {
      errors.push_back(at + ": does not match " + s["pattern"].get<std::string>());
    }
  }
  if (instance.is_array()) {
    if (s.contains("minItems") && instance.size() < s["minItems"].get<size_t>()) errors.push_back(at + ": too few items");
    if (s.contains("maxItems") && instance.size() > s["maxItems"].get<size_t>()) {
      errors.push_back(at + ": too many items");
    }
    if (s.contains("items")) {
      for (size_t i = 0; i < instance.size(); ++i) {
        check(instance[i], s["items"], base, pointer + "/" + std::to_string(i), errors);
      }
    }
  }
  if (instance.is_object()) {
    if (s.contains("required")) {
      for (const auto& key : s["required"]) {
        if (!instance.contains(key.get<std::string>())) errors.push_back(at + ": lacks required " + key.dump());
      }
    }
    for (const auto& [key, value] : instance.items()) {
      const std::string child = pointer + "/" + key;
      if (s.contains("properties") && s["properties"].contains(key)) {
        check(value, s["properties"][key], base, child, errors);
      } else if (s.contains("additionalProperties")) {
        check(value, s["additionalProperties"], base, child, errors);
      }
    }
  }
  auto count_valid = [&](const json& list) {
    int valid = 0;
    for (const auto& sub : list) {
      std::vector<std::string> sub_errors;
      check(instance, sub, base, pointer, sub_errors);
      if (sub_errors.empty()) ++valid;
    }
    return valid;
  };
  if (s.contains("oneOf") && count_valid(s["oneOf"]) != 1) errors.push_back(at + ": does not match exactly one of oneOf");
  if (s.contains("anyOf") && count_valid(s["anyOf"]) == 0) errors.push_back(at + ": matches none of anyOf");
  if (s.contains("allOf")) {
    for (const auto& sub : s["allOf"]) check(instance, sub, base, pointer, errors);
  }
}

}  // namespace flextune::api::test
