// docs/study.md is what the schema generates, and every key the shipped studies use is in the schema.
#include "study/study_reference.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "study/study.hpp"
#include "study/study_schema.hpp"

namespace whirl {
namespace {

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(StudyReference, DocsStudyMdIsWhatTheSchemaGenerates) {
  const std::string docs = read(std::filesystem::path(WHIRL_SOURCE_DIR) / "docs" / "study.md");
  EXPECT_TRUE(docs == study_reference_markdown())
      << "docs/study.md differs from the schema (src/study/study_schema.cpp): run scripts/update-study-reference";
}

TEST(StudyReference, DocumentsEveryKeyOfTheShippedStudies) {
  int keys = 0;
  const std::string md = study_reference_markdown();
  for (const char* name : {"reports/paper.toml", "reports/quick.toml", "tests/golden/quick/study.toml"}) {
    const std::filesystem::path path = std::filesystem::path(WHIRL_SOURCE_DIR) / name;
    for (const auto& [key, value] : study_file_keys(read(path), path.string())) {
      const StudyKey* k = find_study_key(key);
      EXPECT_TRUE(k && !k->doc.empty()) << name << ": " << key << " is not in the study-key schema";
      std::string quoted(1, '`');
      quoted.append(schema_name(key)).push_back('`');
      EXPECT_NE(md.find(quoted), std::string::npos) << key;
      ++keys;
    }
  }
  EXPECT_GT(keys, 200);
}

TEST(StudyReference, NamesEachTableAndOption) {
  const std::string md = study_reference_markdown();
  for (const char* s : {"## [report]", "## [model]", "## [controller]", "## [simulation]", "## [[runup]]", "## [drop]",
                        "## [units]", "## [standards]", "## [attractors]", "## [[map]]", "`--jobs`", "`--starts`",
                        "`report.notice`", "`paper.figures[].caption`", "`detail.reasons`"})
    EXPECT_NE(md.find(s), std::string::npos) << s;
}

}  // namespace
}  // namespace whirl
