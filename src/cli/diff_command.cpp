// whirl diff OLD NEW [--format md|json] [--tolerance T] [--out DIR]
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/exit_status.hpp"
#include "figure/diff_figure.hpp"
#include "output/publish.hpp"
#include "output/report_diff.hpp"
#include "render/cairo_renderer.hpp"
#include "render/output_file.hpp"
#include "study/study_schema.hpp"

namespace whirl::cli {

namespace {

namespace fs = std::filesystem;

bool number_in(const nlohmann::json& j, const char* table, const char* key) {
  return j.contains(table) && j[table].is_object() && j[table].contains(key) && j[table][key].is_number();
}

const SweepTable* overlay_sweep(const ReportSide& side, const std::string& controller) {
  const SweepTable* found = nullptr;
  for (const SweepTable& t : side.sweeps)
    if (t.controller == controller && (!found || t.direction == Direction::up)) found = &t;
  return found;
}

OverlayLayer layer_of(const ReportSide& side, const SweepTable& table) {
  OverlayLayer layer;
  for (const SweepSpeed& s : table.speeds) {
    if (s.points.empty()) {
      layer.omega.push_back(s.omega);
      layer.value.push_back(std::nan(""));
      layer.response_class.push_back(s.response_class);
    }
    for (const auto& p : s.points) {
      layer.omega.push_back(s.omega);
      layer.value.push_back(p[0]);
      layer.response_class.push_back(s.response_class);
    }
  }
  const nlohmann::json& onset = side.summary["controllers"][table.controller]["onset"];
  const char* direction = to_string(table.direction);
  if (onset.contains(direction) && onset[direction].is_number()) layer.onset = onset[direction].get<double>();
  return layer;
}

// DIR/diff.md, DIR/diff.json and one overlay per controller that both sides have sweep tables for, into
// the staging folder `dir` (controller names validated as a study's when the sides were read).
void write_outputs(const fs::path& dir, const ReportDiff& diff, const ReportSide& old_side,
                   const ReportSide& new_side) {
  write_output_file(dir / "diff.md", diff_markdown(diff));
  write_output_file(dir / "diff.json", diff_json(diff).dump(2) + "\n");
  for (const SweepTable& t : new_side.sweeps) {
    if (t.direction != overlay_sweep(new_side, t.controller)->direction) continue;
    const SweepTable* old_table = overlay_sweep(old_side, t.controller);
    if (!old_table) continue;
    BifurcationOverlayInput in;
    const nlohmann::json& c = new_side.summary["controllers"][t.controller];
    in.label = c.contains("label") && c["label"].is_string() ? c["label"].get<std::string>() : t.controller;
    in.old_name = "old";
    in.new_name = "new";
    in.old_layer = layer_of(old_side, *old_table);
    in.new_layer = layer_of(new_side, t);
    const Figure fig = bifurcation_overlay_figure(in);
    const std::string stem = t.controller + "-diff-bifurcation-x";
    write_output_file(dir / (stem + ".svg"), render_svg(fig));
    write_output_file(dir / (stem + ".png"), render_png(fig, 150));
  }
}

}  // namespace

int run_diff_command(const DiffOptions& options) {
  if (options.tolerance && option_problem("--tolerance", *options.tolerance)) {
    std::cerr << "--tolerance must be a finite number > 0 (got " << *options.tolerance << ")\n";
    return exit_status::bad_input;
  }
  ReportSide old_side, new_side;
  try {
    old_side = load_report_side(options.old_report);
    new_side = load_report_side(options.new_report);
  } catch (const DiffInputError& e) {
    std::cerr << "whirl diff: " << e.what() << '\n';
    return exit_status::bad_input;
  }
  // --out is whirl's own folder, as every command's (output/publish.hpp); neither side may be inside it.
  const auto folder_of = [](const std::string& side) {
    std::error_code error;
    return fs::is_directory(side, error) ? fs::path(side) : fs::absolute(side).parent_path();
  };
  OutputFolder output("diff", options.out, {folder_of(options.old_report), folder_of(options.new_report)},
                      "--out " + options.out, options.force);
  // The tolerance is the command line's or OLD's (the reference), never NEW's: the side under test must not
  // loosen its own gate.
  const double tolerance = options.tolerance ? *options.tolerance : default_tolerance(old_side);
  const std::string from = options.tolerance                                          ? "--tolerance"
                           : number_in(old_side.summary, "status", "onset_tolerance") ? "OLD's status.onset_tolerance"
                                                                                      : "the default";
  const ReportDiff diff = diff_reports(old_side, new_side, tolerance, from);
  if (output.wanted()) {
    write_outputs(output.staging(), diff, old_side, new_side);
    output.publish("diff");
  }
  if (options.format == "json")
    std::cout << diff_json(diff).dump(2) << '\n';
  else
    std::cout << diff_markdown(diff);
  // What could not be compared is never "no differences": exit 4 with the reason in the output.
  return diff.changed() || !diff.uncompared().empty() ? exit_status::changed : exit_status::done;
}

}  // namespace whirl::cli
