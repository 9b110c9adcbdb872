// A small JSON Schema (draft 2020-12) validator for the tests: the subset of
// keywords api/schemas/*.schema.json use, and an error for any other
// assertion keyword, so a schema cannot rely on a rule the tests ignore.
// Not a general validator: no dynamic references, no formats, no
// unevaluated*, no dependent* keywords.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace flextune::api::test {

class SchemaValidator {
 public:
  /// Loads every *.schema.json of `dir`; references between them are by file name.
  explicit SchemaValidator(std::filesystem::path dir);

  /// Errors of `instance` against schema file `schema_name` ("scenario.schema.json"),
  /// each "<JSON pointer>: <what failed>"; empty when valid.
  [[nodiscard]] std::vector<std::string> validate(const nlohmann::json& instance, const std::string& schema_name) const;

  [[nodiscard]] const nlohmann::json& schema(const std::string& name) const;

  /// Resolves a "$ref" written in file `base`: returns the target schema and
  /// sets `base` to the file it lives in.
  [[nodiscard]] const nlohmann::json& resolve(const std::string& ref, std::string& base) const;

 private:
  void check(const nlohmann::json& instance, const nlohmann::json& schema, const std::string& base,
             const std::string& pointer, std::vector<std::string>& errors) const;

  std::map<std::string, nlohmann::json> schemas_;
};

}  // namespace flextune::api::test
