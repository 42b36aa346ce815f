#include "figure/markup.hpp"

namespace whirl {
namespace {

// Length in bytes of the UTF-8 sequence starting with lead byte c.
std::size_t sequence_length(unsigned char c) {
  if (c < 0x80) return 1;
  if ((c >> 5) == 0x6) return 2;
  if ((c >> 4) == 0xe) return 3;
  if ((c >> 3) == 0x1e) return 4;
  return 1;
}

void append(std::vector<TextRun>& runs, std::string_view text, int level) {
  if (text.empty()) return;
  if (!runs.empty() && runs.back().level == level)
    runs.back().text.append(text);
  else
    runs.push_back({std::string(text), level});
}

}  // namespace

std::vector<TextRun> parse_markup(std::string_view s) {
  std::vector<TextRun> runs;
  std::size_t i = 0;
  while (i < s.size()) {
    char c = s[i];
    if (c == '\\' && i + 1 < s.size()) {
      std::size_t n = sequence_length(static_cast<unsigned char>(s[i + 1]));
      append(runs, s.substr(i + 1, n), 0);
      i += 1 + n;
    } else if ((c == '_' || c == '^') && i + 1 < s.size()) {
      int level = c == '_' ? -1 : 1;
      if (s[i + 1] == '{') {
        auto close = s.find('}', i + 2);
        if (close == std::string_view::npos) close = s.size();
        append(runs, s.substr(i + 2, close - (i + 2)), level);
        i = close + 1;
      } else {
        std::size_t n = sequence_length(static_cast<unsigned char>(s[i + 1]));
        append(runs, s.substr(i + 1, n), level);
        i += 1 + n;
      }
    } else {
      std::size_t n = sequence_length(static_cast<unsigned char>(c));
      append(runs, s.substr(i, n), 0);
      i += n;
    }
  }
  return runs;
}

std::string markup_plain(std::string_view markup) {
  std::string out;
  for (const auto& run : parse_markup(markup)) out += run.text;
  return out;
}

std::size_t utf8_length(std::string_view s) {
  std::size_t n = 0;
  for (unsigned char c : s) n += (c & 0xC0) != 0x80;
  return n;
}

}  // namespace whirl
