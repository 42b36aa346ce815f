// Splitting, joining and trimming text: the few string operations every layer needs, written once.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace whirl {

// The fields between separators: split("a,,b,", ',') → {"a", "", "b", ""}; an empty text has no field.
std::vector<std::string> split(std::string_view text, char separator);

// The items with the separator between neighbours: join({"a", "", "b"}, ", ") → "a, , b".
std::string join(const std::vector<std::string>& items, std::string_view separator);

// The text without leading and trailing spaces, tabs, carriage returns and newlines.
std::string trim(std::string_view text);

}  // namespace whirl
