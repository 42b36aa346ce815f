#include "study/toml_reader.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace whirl::toml_reader {
namespace {

const std::string file = "s.toml";

// The what() of the StudyError that `read` throws, or "no error".
template <class Read>
std::string error_of(Read read) {
  try {
    read();
  } catch (const StudyError& e) {
    return e.what();
  }
  return "no error";
}

TEST(TomlReader, ValuesOutOfRangeAreReportedAtTheirLineAndColumn) {
  const toml::table root = toml::parse("[sweep]\ncount = 1\nfrom = -2.5\n", std::string_view(file));
  const Section top(file, &root, &root, "");
  const Section sweep = top.sub("sweep");
  EXPECT_EQ(error_of([&] { sweep.integer("count", 200, 2); }), "s.toml:2:9: sweep.count must be ≥ 2 (got 1)");
  EXPECT_EQ(error_of([&] { sweep.number("from", 0.1, above(0.0)); }), "s.toml:3:8: sweep.from must be > 0 (got -2.5)");
  EXPECT_EQ(sweep.number("to", 2.0), 2.0);  // absent: the fallback
  EXPECT_EQ(error_of([&] { sweep.required_number("to", "a sweep has an end"); }),
            "s.toml:1:1: sweep.to must be set (a sweep has an end)");
}

TEST(TomlReader, UnknownKeysSuggestTheNearestKnownOne) {
  const toml::table root = toml::parse("[model]\nU = 0.2\nKcc = 3\n", std::string_view(file));
  const Section model = Section(file, &root, &root, "").sub("model");
  EXPECT_EQ(error_of([&] { model.allow({"U", "Kc"}); }), "s.toml:3:1: unknown key model.Kcc (did you mean model.Kc?)");
  EXPECT_EQ(error_of([&] {
              model.allow({"U", "alpha"});
            }),
            "s.toml:3:1: unknown key model.Kcc ([model] takes U, alpha)");
  EXPECT_EQ(error_of([&] { model.allow({"U", "Kcc"}); }), "no error");
}

TEST(TomlReader, ArraysOfTablesAreReadInOrderAndNamedByIndex) {
  const toml::table root = toml::parse("[[map]]\nparam = \"a\"\n[[map]]\nparam = 3\n", std::string_view(file));
  const Section top(file, &root, &root, "");
  std::vector<std::string> keys;
  const std::string error = error_of([&] {
    top.for_each_table("map", "an array of tables", [&](const Section& t) {
      keys.push_back(t.key("param"));
      t.string("param", "");
    });
  });
  EXPECT_EQ(keys, (std::vector<std::string>{"map[0].param", "map[1].param"}));
  EXPECT_EQ(error, "s.toml:4:9: map[1].param must be a string (got 3)");
}

TEST(TomlReader, ChoicesMustBeDistinctOptions) {
  const toml::table root = toml::parse("d = [\"up\", \"up\"]\ne = [\"up\", \"left\"]\n", std::string_view(file));
  const Section top(file, &root, &root, "");
  EXPECT_EQ(error_of([&] {
              top.choices("d", {}, {"up", "down"}, true);
            }),
            "s.toml:1:12: d[1] must be distinct from the items before it (got \"up\")");
  EXPECT_EQ(error_of([&] {
              top.choices("e", {}, {"up", "down"}, true);
            }),
            "s.toml:2:12: e[1] must be one of \"up\", \"down\" (got \"left\")");
}

TEST(TomlReader, NodesAndRangesReadAsTheUserWroteThem) {
  const toml::table root = toml::parse("a = 20.0\nb = [0.1, 0]\nc = \"q\\\"\"\n", std::string_view(file));
  EXPECT_EQ(format_node(*root.get("a")), "20.0");
  EXPECT_EQ(format_node(*root.get("b")), "[0.1, 0]");
  EXPECT_EQ(format_node(*root.get("c")), "\"q\\\"\"");
  EXPECT_EQ((Range{1e-3, 1e3, false, false}.text()), "in [0.001, 1000]");
  EXPECT_EQ(above(0.0).text(), "> 0");
  EXPECT_EQ(at_least(1.5).text(), "≥ 1.5");
}

TEST(TomlReader, DeepNestingIsRefusedBeforeParsing) {
  EXPECT_EQ(error_of([] { check_toml_shape("x = " + std::string(40, '[') + std::string(40, ']'), file); }),
            "s.toml:1:37: tables or arrays nest deeper than 32 levels");
  EXPECT_EQ(error_of([] { check_toml_shape("x = [[1], [2]]\n", file); }), "no error");
}

// A study is a few kilobytes: at most 4 MiB, and lines of at most 4096 characters (the last one too, without a
// newline), each refusal naming the file, and for a line its number and first column.
TEST(TomlReader, OversizedFilesAndLinesAreRefusedBeforeParsing) {
  const std::size_t max_bytes = 4 << 20;
  const std::string line(4000, '#');  // a comment: each line within the bound
  std::string big;
  while (big.size() <= max_bytes) big += line + "\n";
  EXPECT_EQ(error_of([&] { check_toml_shape(big, file); }), "s.toml: the study file is " + std::to_string(big.size()) +
                                                                " bytes; at most 4194304 (a study is a few kilobytes)");
  EXPECT_EQ(error_of([&] { check_toml_shape(big.substr(0, max_bytes), file); }), "no error");  // exactly at it

  const std::string at_limit = "x = \"" + std::string(4096 - 6, 'a') + "\"";  // 4096 characters
  ASSERT_EQ(at_limit.size(), 4096u);
  EXPECT_EQ(error_of([&] { check_toml_shape("a = 1\n" + at_limit + "\nb = 2\n", file); }), "no error");
  EXPECT_EQ(error_of([&] { check_toml_shape("a = 1\n" + at_limit + "a\nb = 2\n", file); }),
            "s.toml:2:1: line 2 is longer than 4096 characters");
  EXPECT_EQ(error_of([&] { check_toml_shape("a = 1\nb = 2\n" + at_limit + "a", file); }),  // no final newline
            "s.toml:3:1: line 3 is longer than 4096 characters");
  EXPECT_EQ(error_of([&] { check_toml_shape("a = 1\n" + at_limit, file); }), "no error");
}

}  // namespace
}  // namespace whirl::toml_reader
