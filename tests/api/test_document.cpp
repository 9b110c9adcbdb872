// Documents before interpretation: syntax errors, the depth and array-length
// limits, and scenario files.
#include <filesystem>
#include <fstream>
#include <string>

#include "flextune/api/document.hpp"
#include "flextune/api/scenario_file.hpp"
#include "test_support.hpp"

namespace flextune::api::test {
namespace {

std::filesystem::path write_temp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::path(testing::TempDir()) / name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

TEST(Document, SyntaxErrorNamesTheBytePositionAndTheParserMessage) {
  const auto issues = issues_of([] { (void)parse_json_document(R"({"name": "x",})"); });
  EXPECT_TRUE(only_issue(issues, "(document)",
                         "byte 14 (line 1, column 14): syntax error while parsing object key - unexpected '}'; "
                         "expected string literal",
                         "must be valid JSON"));
}

TEST(Document, EmptyInputIsASyntaxError) {
  const auto issues = issues_of([] { (void)parse_json_document(""); });
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].field, "(document)");
  EXPECT_EQ(issues[0].value,
            "byte 1 (line 1, column 1): syntax error while parsing value - unexpected end of input; expected '[', "
            "'{', or a literal");
  EXPECT_EQ(issues[0].limit, "must be valid JSON");
}

TEST(Document, SyntaxErrorOnALaterLineGivesLineAndColumn) {
  const auto issues = issues_of([] { (void)parse_json_document("{\n  \"a\": 1,\n  \"b\": }"); });
  EXPECT_TRUE(only_issue(issues, "(document)",
                         "byte 20 (line 3, column 8): syntax error while parsing value - unexpected '}'; expected "
                         "'[', '{', or a literal",
                         "must be valid JSON"));
}

std::string nested_arrays(int depth) { return std::string(static_cast<size_t>(depth), '[') + std::string(static_cast<size_t>(depth), ']'); }

// nlohmann 3.11 does not read 1e400 as inf: it throws out_of_range.406
// without a position. The parser locates the number and names its field.
TEST(Document, ANumberOverflowingADoubleNamesItsField) {
  const auto issues =
      issues_of([] { (void)parse_json_document(R"({"laws": [{"law": "mbc"}, {"gains": {"kp": [1, 1e400]}}]})"); });
  EXPECT_TRUE(only_issue(issues, "laws[1].gains.kp[1]", "1e400", "must be a finite number"));
  EXPECT_TRUE(only_issue(issues_of([] { (void)parse_json_document("-1e999"); }), "(document)", "-1e999",
                         "must be a finite number"));
  EXPECT_TRUE(only_issue(issues_of([] { (void)parse_json_document(R"({"a": {"b": 2e308}})", "robot"); }),
                         "robot.a.b", "2e308", "must be a finite number"));
}

TEST(Document, AnOverflowInARequestBodyNamesTheFieldAsEveryOtherIssueDoes) {
  // "(body)" is a placeholder, not a path: the issue names duration_s, not (body).duration_s.
  EXPECT_TRUE(only_issue(issues_of([] { (void)parse_json_document(R"({"duration_s": 1e400})", "(body)"); }),
                         "duration_s", "1e400", "must be a finite number"));
  EXPECT_TRUE(only_issue(issues_of([] { (void)parse_json_document("1e400", "(body)"); }), "(body)", "1e400",
                         "must be a finite number"));
}

TEST(Document, ARepeatedKeyIsRefusedNamingItsPath) {
  const std::string limit(kRepeatedKey);
  EXPECT_TRUE(only_issue(issues_of([] { (void)parse_json_document(R"({"duration_s": 2, "duration_s": 60})"); }),
                         "duration_s", "duration_s", limit));
  EXPECT_TRUE(only_issue(
      issues_of([] { (void)parse_json_document(R"({"laws": [{"law": "mbc"}, {"law": "rigid", "tr5_s": 1, "tr5_s": 2}]})"); }),
      "laws[1].tr5_s", "tr5_s", limit));
  EXPECT_TRUE(only_issue(issues_of([] { (void)parse_json_document(R"({"a": {"b": [[{"c": 1, "c": 1}]]}})", "preset"); }),
                         "preset.a.b[0][0].c", "c", limit));
  // The same key in two objects is no repetition.
  EXPECT_NO_THROW((void)parse_json_document(R"({"a": {"k": 1}, "b": {"k": 2}, "k": [{"k": 3}, {"k": 4}]})"));
}

TEST(Document, ANumberThatUnderflowsIsZeroNotAnError) {
  EXPECT_EQ(parse_json_document("[1e-400]")[0].get<double>(), 0.0);
}

TEST(Document, ThirtyTwoLevelsAreAccepted) { EXPECT_NO_THROW((void)parse_json_document(nested_arrays(32))); }

TEST(Document, ThirtyThreeLevelsAreRejectedNamingTheContainer) {
  std::string path;
  for (int i = 0; i < 32; ++i) path += "[0]";
  const auto issues = issues_of([] { (void)parse_json_document(nested_arrays(33)); });
  EXPECT_TRUE(only_issue(issues, path, "nested 33 levels deep", "must be nested at most 32 levels deep"));
}

TEST(Document, DepthCountsObjectsToo) {
  json doc = json::object();
  json* cursor = &doc;
  for (int i = 0; i < 32; ++i) cursor = &((*cursor)["a"] = json::object());
  const auto issues = issues_of([&] { check_document_limits(doc); });
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].value, "nested 33 levels deep");
  EXPECT_EQ(issues[0].field.substr(0, 6), "a.a.a.");
}

TEST(Document, AHundredThousandLevelsFailCleanlyWithoutExhaustingTheStack) {
  const auto issues = issues_of([] { (void)parse_json_document(nested_arrays(100000)); });
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].limit, "must be nested at most 32 levels deep");
}

TEST(Document, ArraysOfTenThousandElementsAreAcceptedAndLongerOnesRejected) {
  json ok = {{"laws", json::array()}};
  for (int i = 0; i < 10000; ++i) ok["laws"].push_back(i);
  EXPECT_NO_THROW(check_document_limits(ok));
  ok["laws"].push_back(0);
  EXPECT_TRUE(only_issue(issues_of([&] { check_document_limits(ok); }), "laws", "10001 elements",
                         "must have at most 10000 elements"));
}

TEST(Document, ScenarioFromJsonAppliesTheLimitsToDocumentsBuiltInCode) {
  json doc = minimal_scenario();
  doc["description"] = json::array();
  for (int i = 0; i < 10001; ++i) doc["description"].push_back(1);
  EXPECT_TRUE(only_issue(scenario_issues(doc), "description", "10001 elements", "must have at most 10000 elements"));
}

TEST(ScenarioFile, LoadsAValidFile) {
  const auto path = write_temp("valid.json", minimal_scenario().dump(2));
  const Scenario s = load_scenario_file(path, paper_resolver());
  EXPECT_EQ(s.robot.id, "scara-s600");
  ASSERT_EQ(s.laws.size(), 1u);
}

TEST(ScenarioFile, SyntaxErrorIsAValidationErrorOnTheDocument) {
  const auto path = write_temp("broken.json", "{\"robot\": \"scara-s600\" \"move\": {}}");
  const auto issues = issues_of([&] { (void)load_scenario_file(path, paper_resolver()); });
  EXPECT_TRUE(only_issue(issues, "(document)",
                         "byte 29 (line 1, column 29): syntax error while parsing object - unexpected string "
                         "literal; expected '}'",
                         "must be valid JSON"));
}

TEST(ScenarioFile, AMissingFileNamesThePath) {
  const auto path = std::filesystem::path(testing::TempDir()) / "does-not-exist.json";
  const auto issues = issues_of([&] { (void)load_scenario_file(path, paper_resolver()); });
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].field, "(document)");
  EXPECT_EQ(issues[0].value, path.string());
  EXPECT_EQ(issues[0].limit.rfind("cannot be read: ", 0), 0u) << issues[0].limit;
}

TEST(ScenarioFile, AFileOverTheSizeLimitIsRejectedBeforeParsing) {
  const auto path = write_temp("huge.json", std::string(kMaxDocumentBytes + 1, ' '));
  const auto issues = issues_of([&] { (void)load_scenario_file(path, paper_resolver()); });
  EXPECT_TRUE(only_issue(issues, "(document)", path.string() + " (4194305 bytes)", "must be at most 4194304 bytes"));
}

TEST(ScenarioFile, StructuralIssuesOfAFileAreReportedLikeThoseOfADocument) {
  json doc = minimal_scenario();
  doc["duraton_s"] = 1;
  const auto path = write_temp("typo.json", doc.dump());
  const auto issues = issues_of([&] { (void)load_scenario_file(path, paper_resolver()); });
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].field, "duraton_s");
}

}  // namespace
}  // namespace flextune::api::test
