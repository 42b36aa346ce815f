#include "figure/naming.hpp"

#include <algorithm>
#include <map>

#include "base/number_text.hpp"

namespace whirl {

std::string_view kind_name(FigureKind kind) { return figure_kind_info(kind).name; }

std::vector<FigureKind> all_figure_kinds() {
  std::vector<FigureKind> kinds;
  for (const FigureKindInfo& row : figure_kind_table) kinds.push_back(row.kind);
  return kinds;
}

std::optional<FigureKind> figure_kind_named(std::string_view name) {
  for (FigureKind k : all_figure_kinds())
    if (kind_name(k) == name) return k;
  return std::nullopt;
}

std::string format_omega(double omega) { return decimal_text(omega); }

std::string figure_stem(std::string_view controller, FigureKind kind, std::optional<double> omega) {
  std::string name(controller);
  name += '-';
  name += kind_name(kind);
  if (omega) {
    name += '-';
    name += format_omega(*omega);
  }
  return name;
}

std::string compare_stem(FigureKind kind) {
  return std::string(section_name(FigureSection::compare)) + "-" + std::string(kind_name(kind));
}

std::string map_stem(std::string_view controller, std::string_view param) {
  return std::string(controller) + "-map-" + std::string(param);
}

std::string sweep_table_stem(std::string_view controller, std::string_view direction) {
  return std::string(controller) + "-sweep-" + std::string(direction);
}

std::string branch_table_stem(std::string_view controller) { return std::string(controller) + "-branch"; }

std::optional<NameCollision> figure_name_collision(const std::vector<std::string>& controllers) {
  // Comparing the stems without Ω is enough: Ω (> 0) is a number without '-', and no kind ends in a
  // number, so two names agree with their Ω suffixes exactly when their stems agree.
  std::map<std::string, std::string> owner;  // stem → controller
  std::vector<std::string> names = controllers;
  const std::string compare(section_name(FigureSection::compare));  // the comparison figures' prefix
  names.insert(names.begin(), compare);
  for (const std::string& c : names) {
    std::vector<std::string> stems;
    for (FigureKind k : all_figure_kinds()) stems.push_back(c + "-" + std::string(kind_name(k)));
    if (c != compare)
      stems.push_back(sweep_table_stem(c, "up")), stems.push_back(sweep_table_stem(c, "down")),
          stems.push_back(branch_table_stem(c));
    for (const std::string& stem : stems) {
      auto [it, fresh] = owner.emplace(stem, c);
      if (!fresh && it->second != c) return NameCollision{it->second, c, stem};
    }
  }
  return std::nullopt;
}

}  // namespace whirl
