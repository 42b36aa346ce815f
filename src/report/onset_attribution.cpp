#include "report/onset_attribution.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "base/number_text.hpp"
#include "study/map_study.hpp"

namespace whirl {

const char* to_string(OnsetDriver driver) {
  switch (driver) {
    case OnsetDriver::mean_gain: return "mean gain";
    case OnsetDriver::modulation: return "modulation";
    case OnsetDriver::both: break;
  }
  return "both";
}

OnsetDriver onset_driver(double mean_share) {
  return mean_share >= mean_gain_driver_share    ? OnsetDriver::mean_gain
         : mean_share <= modulation_driver_share ? OnsetDriver::modulation
                                                 : OnsetDriver::both;
}

std::string follows_text(OnsetDriver driver) {
  return driver == OnsetDriver::both ? "both the mean gain and the modulation"
                                     : std::string("the ") + to_string(driver);
}

std::optional<OnsetAttribution> attribute_onset(const MapResult& mean_map, const MapResult& modulation_map,
                                                double mean_from, double mean_to, double modulation_step) {
  const OnsetSlope mean = onset_slope(mean_map.chains, mean_map.spec.directions.front());
  const OnsetSlope modulation = onset_slope(modulation_map.chains, modulation_map.spec.directions.front());
  if (mean.rows < 2 || modulation.rows < 2 || !std::isfinite(mean.slope) || !std::isfinite(modulation.slope))
    return std::nullopt;
  OnsetAttribution a;
  a.mean_param = mean_map.spec.param;
  a.mean_fit = mean;
  a.modulation_fit = modulation;
  a.mean_from = mean_from;
  a.mean_to = mean_to;
  a.mean_step = mean_to - mean_from;
  a.modulation_step = modulation_step;
  a.mean_slope = mean.slope;
  a.modulation_slope = modulation.slope;
  const auto within = [](double v, const OnsetSlope& fit) {
    const double slack = 1e-9 * std::max(1.0, std::abs(fit.value_to - fit.value_from));
    return v >= std::min(fit.value_from, fit.value_to) - slack && v <= std::max(fit.value_from, fit.value_to) + slack;
  };
  a.steps_inside = within(mean_from, mean) && within(mean_to, mean) && within(0.0, modulation) &&
                   within(modulation_step, modulation);
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(3);
  const auto shown = [](double v) { return std::abs(v) < 5e-4 ? 0.0 : v; };  // no "-0.000"
  const std::string& mean_name = mean_map.spec.param.field;
  const std::string slopes_text = [&] {
    std::ostringstream t;
    t.setf(std::ios::fixed);
    t.precision(3);
    t << shown(a.mean_slope) << " per unit of mean gain (" << mean.rows << " rows, " << mean_name << " "
      << decimal_text(mean.value_from) << "–" << decimal_text(mean.value_to) << ") and by " << shown(a.modulation_slope)
      << " per unit of P2 (" << modulation.rows << " rows, " << decimal_text(modulation.value_from) << "–"
      << decimal_text(modulation.value_to) << ")";
    return t.str();
  }();
  a.slopes_sentence = "Inside the maps the onset moves by " + slopes_text + ".";
  if (!a.steps_inside) {
    a.mean_shift = a.modulation_shift = a.mean_share = std::nan("");
    s << a.slopes_sentence << " The step from PD to TVS (" << mean_name << " " << decimal_text(mean_from) << " to "
      << decimal_text(mean_to) << ", P2 0 to " << decimal_text(modulation_step)
      << ") leaves the values the fits used, and the onset is not linear in the gain (it follows √(gain − 1 − α/2)), "
         "so the maps do not say how much of the delay each step buys.";
    a.sentence = s.str();
    return a;
  }
  a.mean_shift = mean.slope * a.mean_step;
  a.modulation_shift = modulation.slope * modulation_step;
  const double total = std::abs(a.mean_shift) + std::abs(a.modulation_shift);
  const double mean_share = total > 0 ? std::abs(a.mean_shift) / total : 0.0;
  a.mean_share = mean_share;
  a.verdict = onset_driver(mean_share);
  s << "The onset follows " << follows_text(a.verdict) << ": across the maps it moves by " << slopes_text
    << ", so the step in mean gain from PD to TVS (" << decimal_text(a.mean_step) << ") shifts it by "
    << shown(a.mean_shift) << " and the modulation (P2 = " << decimal_text(modulation_step) << ") by "
    << shown(a.modulation_shift) << " (" << std::lround(100 * mean_share)
    << " % of the combined shift from the mean gain).";
  a.sentence = s.str();
  return a;
}

std::optional<MapAttribution> attribute_from_maps(const Study& study, const std::vector<MapResult>& maps) {
  // The baseline: the study's baseline PD controller (study.roles), not the mean-gain control.
  const ControllerSpec* pd = study.find_controller(study.roles.baseline);
  for (std::size_t m = 0; m < maps.size(); ++m) {
    const ControllerSpec* tvs = study.find_controller(maps[m].spec.controller);
    if (!tvs || !time_varying(tvs->gains.kind) || maps[m].spec.param.field != "P2" || !pd) continue;
    // The mean-gain map: TVS's P1 (the step PD p → TVS P1 on its axis), else PD's p (the same step on PD's
    // axis); of the two, the first whose fit contains the whole step, else the first there is.
    std::optional<std::size_t> mean;
    std::optional<OnsetAttribution> result;
    for (const bool tvs_axis : {true, false})
      for (std::size_t k = 0; k < maps.size(); ++k) {
        const bool fits = tvs_axis ? maps[k].spec.controller == tvs->name && maps[k].spec.param.field == "P1"
                                   : maps[k].spec.controller == pd->name && maps[k].spec.param.field == "p";
        if (!fits) continue;
        auto a = attribute_onset(maps[k], maps[m], pd->gains.p, tvs->gains.P1, tvs->gains.P2);
        if (!a) continue;
        if (!result || (!result->steps_inside && a->steps_inside)) {
          result = a;
          mean = k;
        }
      }
    if (!result) continue;
    return MapAttribution{*mean, m, *result};
  }
  return std::nullopt;
}

}  // namespace whirl
