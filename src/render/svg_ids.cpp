#include "render/svg_ids.hpp"

#include <array>
#include <cctype>
#include <map>
#include <string_view>

namespace whirl {
namespace {

constexpr std::array<std::string_view, 2> prefixes{"surface", "image"};

// The id starting at `at` ("surface12"), if one of the prefixes followed by digits starts there: its length.
std::size_t id_length(const std::string& svg, std::size_t at, std::size_t& prefix) {
  for (std::size_t p = 0; p < prefixes.size(); ++p) {
    if (svg.compare(at, prefixes[p].size(), prefixes[p]) != 0) continue;
    std::size_t end = at + prefixes[p].size();
    while (end < svg.size() && std::isdigit(static_cast<unsigned char>(svg[end]))) ++end;
    if (end == at + prefixes[p].size()) return 0;
    prefix = p;
    return end - at;
  }
  return 0;
}

}  // namespace

std::string number_svg_ids(const std::string& svg) {
  constexpr std::string_view definition = "id=\"";
  std::map<std::string, std::string> renamed;
  std::array<int, prefixes.size()> next{};
  for (std::size_t at = svg.find(definition); at != std::string::npos; at = svg.find(definition, at + 1)) {
    const std::size_t start = at + definition.size();
    std::size_t prefix = 0;
    const std::size_t length = id_length(svg, start, prefix);
    if (length == 0 || start + length >= svg.size() || svg[start + length] != '"') continue;
    const std::string id = svg.substr(start, length);
    if (!renamed.contains(id)) renamed[id] = std::string(prefixes[prefix]) + std::to_string(++next[prefix]);
  }
  if (renamed.empty()) return svg;
  std::string out;
  out.reserve(svg.size());
  std::size_t copied = 0;
  for (std::size_t at = 0; at < svg.size(); ++at) {
    const bool after_marker = at > 0 && (svg[at - 1] == '#' || (at >= 4 && svg.compare(at - 4, 4, definition) == 0));
    if (!after_marker) continue;
    std::size_t prefix = 0;
    const std::size_t length = id_length(svg, at, prefix);
    if (length == 0) continue;
    const auto it = renamed.find(svg.substr(at, length));
    if (it == renamed.end()) continue;
    out.append(svg, copied, at - copied).append(it->second);
    copied = at + length;
    at = copied - 1;
  }
  out.append(svg, copied, std::string::npos);
  return out;
}

}  // namespace whirl
