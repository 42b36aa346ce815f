#include "study/overrides.hpp"

#include <gtest/gtest.h>

#include <string>

#include "study/study_error.hpp"

namespace whirl {
namespace {

std::string error_of(toml::table& root, const std::string& text) {
  try {
    apply_override(root, text);
  } catch (const StudyError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Overrides, SetValuesCreatingTablesAndKeepTheOverrideAsTheirSource) {
  toml::table root = toml::parse("[model]\nU = 0.2\n");
  apply_override(root, "model.U = 0.25");
  apply_override(root, "figures.preset=journal-page");  // a bare word is a string
  apply_override(root, "sweep.directions=[\"up\", \"down\"]");
  EXPECT_EQ(root.at_path("model.U").value<double>(), 0.25);
  EXPECT_EQ(root.at_path("figures.preset").value<std::string>(), "journal-page");
  EXPECT_EQ(root.at_path("sweep.directions").as_array()->size(), 2u);
  EXPECT_EQ(*root.at_path("model.U").node()->source().path, "--set model.U = 0.25");
}

TEST(Overrides, BadOverridesNameTheOverride) {
  toml::table root = toml::parse("[model]\nU = 0.2\n");
  EXPECT_EQ(error_of(root, "model.U"), "--set model.U: an override must read KEY=VALUE (e.g. model.U=0.25)");
  EXPECT_EQ(error_of(root, "model..U=1"),
            "--set model..U=1: KEY must be a dotted study key such as model.U (got \"model..U\")");
  EXPECT_EQ(error_of(root, "model.U="), "--set model.U=: model.U must be given a TOML value (got nothing)");
  EXPECT_EQ(error_of(root, "model.U.x=1"), "--set model.U.x=1: model.U must be a table to set model.U.x (got 0.2)");
}

}  // namespace
}  // namespace whirl
