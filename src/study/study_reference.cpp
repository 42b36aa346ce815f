#include "study/study_reference.hpp"

#include <cmath>
#include <sstream>

#include "base/number_text.hpp"
#include "figure/naming.hpp"
#include "study/study.hpp"
#include "study/study_schema.hpp"

namespace whirl {

namespace {

std::string type_text(const StudyKey& k) {
  switch (k.type) {
    case KeyType::table: return "table";
    case KeyType::tables: return "array of tables";
    case KeyType::number: return "number";
    case KeyType::integer: return "integer";
    case KeyType::boolean: return "boolean";
    case KeyType::string: return "string";
    case KeyType::choice: return "string";
    case KeyType::choices: return "array of strings";
    case KeyType::numbers: return "array";
    case KeyType::strings: return "array of strings";
  }
  return "";
}

std::string choices_text(const StudyKey& k) {
  std::vector<std::string> names;
  if (k.key == "figures.include")
    for (FigureKind f : figure_kinds) names.emplace_back(kind_name(f));
  else
    for (std::string_view c : schema_choices(k)) names.emplace_back(c);
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + ("`" + names[i] + "`");
  return out;
}

std::string range_column(const StudyKey& k) {
  if (k.type == KeyType::number || k.type == KeyType::integer) return range_text(k);
  if (k.type == KeyType::choice || k.type == KeyType::choices) return choices_text(k);
  return "";
}

std::string default_column(const StudyKey& k) {
  if (!k.fallback.empty()) return std::string(k.fallback);
  if (std::isnan(k.value)) return "";
  if (k.type == KeyType::boolean) return k.value != 0.0 ? "true" : "false";
  return round_trip_text(k.value);
}

std::string escaped(std::string_view s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

std::string row(const StudyKey& k) {
  std::string meaning = escaped(k.doc);
  if (k.mappable) meaning += " (a map may vary it)";
  return "| `" + std::string(k.key) + "` | " + type_text(k) + " | " + escaped(range_column(k)) + " | " +
         escaped(default_column(k)) + " | " + escaped(k.unit) + " | " + meaning + " |\n";
}

constexpr const char* header =
    "| Key | Type | Range or choices | Default | Unit | Meaning |\n|---|---|---|---|---|---|\n";

// The section a key belongs to: its first component, a top-level table its own ("" for a top-level value).
std::string section_of(const StudyKey& k) {
  const std::string_view key = k.key;
  const std::size_t end = key.find_first_of(".[");
  if (end == std::string_view::npos && (k.type == KeyType::table || k.type == KeyType::tables)) return std::string(key);
  return end == std::string_view::npos ? std::string() : std::string(key.substr(0, end));
}

}  // namespace

std::string study_reference_markdown() {
  std::ostringstream out;
  out << "# Study keys\n\n"
      << "<!-- Generated from src/study/study_schema.cpp by scripts/update-study-reference; do not edit. -->\n\n"
      << "Every key a study file (TOML) may hold, with its type, range, default and unit. The loader refuses any "
         "other key, and any value outside its range, with the file, line, key and value (exit 2) before it "
         "computes anything. `--set KEY=VALUE` sets a key as the file would. NAME is a name the study chooses "
         "(a controller's), `[]` any index of an array (`[[runup]]` tables are `runup[]`). Units: lengths in the "
         "magnet gap g0, speeds as Ω = ω/ω_n, time τ = ω_n t (docs/model.md). A coupled range (\"> 1 + α/2\") "
         "also depends on another key.\n";
  std::string section = "-";
  for (const StudyKey& k : study_keys()) {
    const std::string s = section_of(k);
    if (s.empty() && section != "") {
      out << "\n## Top level\n\n" << header;
    } else if (!s.empty() && s != section) {
      const StudyKey& table = study_key(s);
      out << "\n## " << (table.type == KeyType::tables ? "[[" + s + "]]" : "[" + s + "]") << "\n\n"
          << table.doc << ".\n\n"
          << header;
      section = s;
      continue;
    }
    section = s;
    out << row(k);
  }
  out << "\n## Command-line options\n\nThe numeric options, checked against the same table (exit 2 outside it).\n\n"
      << "| Option | Type | Range | Commands | Unit | Meaning |\n|---|---|---|---|---|---|\n";
  for (const StudyKey& k : option_keys())
    out << "| `" << k.key << "` | " << type_text(k) << " | " << escaped(range_text(k)) << " | " << k.fallback << " | "
        << escaped(k.unit) << " | " << escaped(k.doc) << " |\n";
  return out.str();
}

}  // namespace whirl
