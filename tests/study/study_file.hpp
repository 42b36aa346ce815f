// A test fixture that writes small study files into a fresh temporary folder per test and reads back the
// message load_study refuses one with — shared by the study tests (study, [[runup]]/[drop], [units]).
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "study/study.hpp"

namespace whirl::test {

class StudyFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("whirl-" + std::string(info->test_suite_name()) + "-" + std::to_string(::getpid()) + "-" + info->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::filesystem::path write(const std::string& text, const std::string& name = "x.toml") {
    const std::filesystem::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

  // The message load_study throws for this text, with the file path replaced by "FILE".
  std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
    const std::filesystem::path path = write(text);
    try {
      load_study(path, overrides);
    } catch (const StudyError& e) {
      std::string message = e.what();
      const std::string p = path.string();
      if (message.starts_with(p)) message = "FILE" + message.substr(p.size());
      return message;
    }
    return "no error";
  }

  std::filesystem::path dir_;
};

}  // namespace whirl::test
