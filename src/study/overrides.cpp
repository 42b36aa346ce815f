#include "study/overrides.hpp"

#include <algorithm>
#include <cctype>
#include <vector>

#include "base/strings.hpp"
#include "study/toml_reader.hpp"

namespace whirl {

namespace {

using toml_reader::check_toml_shape;
using toml_reader::format_node;
using toml_reader::override_prefix;
using toml_reader::quote;

bool is_bare_key(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
}

// A value with none of TOML's structural characters: `--set figures.preset=journal-page` means the string.
bool is_bare_word(std::string_view s) {
  return !s.empty() && std::none_of(s.begin(), s.end(), [](char c) {
    return std::string_view("\"'[]{}\\=#,").find(c) != std::string_view::npos ||
           std::iscntrl(static_cast<unsigned char>(c));
  });
}

}  // namespace

// Put one `KEY=VALUE` into the parsed file, creating tables as needed; the value keeps "--set KEY=VALUE"
// as its source path, so any later error names the override.
void apply_override(toml::table& root, const std::string& text) {
  const std::string origin = std::string(override_prefix) + text;
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos) throw StudyError(origin, "", "an override must read KEY=VALUE (e.g. model.U=0.25)");
  const std::string key = trim(std::string_view(text).substr(0, eq));
  const std::string value = trim(std::string_view(text).substr(eq + 1));
  std::vector<std::string> parts;
  for (std::size_t start = 0;;) {
    const std::size_t dot = key.find('.', start);
    parts.push_back(key.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  if (!std::all_of(parts.begin(), parts.end(), [](const std::string& p) { return is_bare_key(p); }))
    throw StudyError(origin, key, "KEY must be a dotted study key such as model.U (got " + quote(key) + ")");
  if (value.empty()) throw StudyError(origin, key, key + " must be given a TOML value (got nothing)");

  check_toml_shape("x = " + value, origin);
  toml::table doc;
  try {
    doc = toml::parse("x = " + value, std::string_view(origin));
  } catch (const toml::parse_error& e) {
    if (!is_bare_word(value))
      throw StudyError(origin, key,
                       key + " must be a TOML value (got " + value + ": " + std::string(e.description()) + ")");
    doc = toml::parse("x = " + quote(value), std::string_view(origin));
  }
  if (doc.size() != 1 || !doc.get("x"))
    throw StudyError(origin, key, key + " must be a single TOML value (got " + quote(value) + ")");

  toml::table* table = &root;
  std::string walked;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    walked += (i ? "." : "") + parts[i];
    toml::node* child = table->get(parts[i]);
    if (!child) child = &table->insert(parts[i], toml::table{}).first->second;
    if (!child->is_table())
      throw StudyError(origin, walked,
                       walked + " must be a table to set " + key + " (got " + format_node(*child) + ")");
    table = child->as_table();
  }
  doc.get("x")->visit([&](auto& node) { table->insert_or_assign(parts.back(), std::move(node)); });
}

}  // namespace whirl
