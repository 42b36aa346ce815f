// `whirl diff`'s two outputs: Markdown (the verdict, the inputs, one row per kind, then the differences) and
// the same as JSON.
#include <nlohmann/json.hpp>

#include "output/report_diff.hpp"

#include "base/number_text.hpp"
#include "output/summary_markdown.hpp"

namespace whirl {

using nlohmann::json;

namespace {

std::string state_cell(const DiffKind& k) {
  switch (k.state()) {
    case DiffState::same: return "✅ no change";
    case DiffState::within:
      return "✅ within tolerance (" + std::to_string(k.rows.size()) +
             (k.rows.size() == 1 ? " difference)" : " differences)");
    case DiffState::changed:
      return "❌ changed (" + std::to_string(k.changes()) + (k.changes() == 1 ? " change)" : " changes)");
    case DiffState::not_compared: return "➖ not compared: " + k.note;
  }
  return "";
}

}  // namespace

std::string diff_markdown(const ReportDiff& d) {
  std::string md = "## whirl diff: `" + markdown_cell(d.old_name) + "` → `" + markdown_cell(d.new_name) + "`\n\n";
  const std::string tol = fixed(d.tolerance, 4) + ", from " + d.tolerance_from;
  const std::vector<std::string> changed = d.changed_kinds();
  if (!changed.empty()) {
    std::string kinds;
    for (const std::string& id : changed) kinds += (kinds.empty() ? "" : ", ") + id;
    md += "**❌ Changed: " + kinds + "** (tolerance " + tol + ").\n";
  } else if (!d.uncompared().empty()) {
    std::string kinds;
    for (const std::string& id : d.uncompared()) kinds += (kinds.empty() ? "" : ", ") + id;
    md += "**❌ Not compared: " + kinds +
          "** (see below why); what could not be compared is not \"no change\" (tolerance " + tol + ").\n";
  } else {
    int compared = 0;
    for (const DiffKind& k : d.kinds) compared += k.state() != DiffState::not_compared;
    md +=
        "**✅ No change** in the " + std::to_string(compared) + " compared kinds (tolerance " + tol + ")" +
        (d.compared_speeds > 0 ? ", " + std::to_string(d.compared_speeds) + " sweep speeds compared" : std::string()) +
        ".\n";
  }
  md += "\n### Inputs\n\n";
  if (d.inputs.empty()) {
    md +=
        "No change in the inputs (study keys, overrides, parameters, sweep, numerics revision, whirl version, "
        "commit).\n";
  } else {
    md += "| input | old | new |\n|---|---|---|\n";
    for (const InputChange& i : d.inputs)
      md += "| " + markdown_cell(i.input) + " | " + markdown_cell(i.old_value) + " | " + markdown_cell(i.new_value) +
            " |\n";
  }
  md += "\n### Verdicts\n\n| kind | compared | result |\n|---|---|---|\n";
  for (const DiffKind& k : d.kinds)
    md += "| " + k.id + " | " + markdown_cell(k.compared) + " | " + markdown_cell(state_cell(k)) + " |\n";
  for (const DiffKind& k : d.kinds) {
    if (k.rows.empty()) continue;
    md += "\n### " + k.id + "\n\n|";
    for (const std::string& c : k.columns) md += " " + c + " |";
    md += "\n|";
    for (std::size_t i = 0; i < k.columns.size(); ++i) md += "---|";
    md += "\n";
    for (const DiffRow& r : k.rows) {
      md += "|";
      for (const std::string& c : r.cells) {
        md += ' ';
        md += markdown_cell(c);
        md += " |";
      }
      md += "\n";
    }
  }
  std::vector<std::string> notes = d.notes;
  for (const DiffKind& k : d.kinds)
    if (k.state() != DiffState::not_compared && !k.note.empty()) notes.push_back(k.id + ": " + k.note);
  if (!notes.empty()) {
    md += "\n";
    for (const std::string& n : notes) md += "- " + markdown_cell(n) + "\n";
  }
  return md;
}

json diff_json(const ReportDiff& d) {
  json inputs = json::array();
  for (const InputChange& i : d.inputs)
    inputs.push_back({{"input", i.input}, {"old", i.old_value}, {"new", i.new_value}});
  json kinds = json::array();
  bool empty = true;
  for (const DiffKind& k : d.kinds) {
    json rows = json::array();
    for (const DiffRow& r : k.rows) rows.push_back(r.json);
    empty = empty && k.rows.empty();
    kinds.push_back({{"kind", k.id},
                     {"state", to_string(k.state())},
                     {"compared", k.compared},
                     {"changes", k.changes()},
                     {"differences", rows},
                     {"note", k.note}});
  }
  return {{"old", d.old_name},
          {"new", d.new_name},
          {"tolerance", d.tolerance},
          {"tolerance_from", d.tolerance_from},
          {"changed", d.changed()},
          {"beyond_tolerance", d.changed()},
          {"changed_kinds", d.changed_kinds()},
          {"not_compared_kinds", d.uncompared()},
          {"empty", empty && d.inputs.empty()},
          {"inputs", inputs},
          {"kinds", kinds},
          {"compared_speeds", d.compared_speeds},
          {"notes", d.notes}};
}

}  // namespace whirl
