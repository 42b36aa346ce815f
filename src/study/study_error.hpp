// Bad user input in a study file or an override: the one error type of the study layer.
#pragma once

#include <stdexcept>
#include <string>

namespace whirl {

// what() is `where: message`, where `where` is `path:line:column` (or just `path`, or `--set KEY=VALUE` for
// an override).
class StudyError : public std::runtime_error {
 public:
  StudyError(std::string where, std::string key, const std::string& message)
      : std::runtime_error(where + ": " + message), where_(std::move(where)), key_(std::move(key)) {}
  const std::string& where() const { return where_; }
  const std::string& key() const { return key_; }  // the study key at fault ("sweep.count"), or empty

 private:
  std::string where_;
  std::string key_;
};

}  // namespace whirl
