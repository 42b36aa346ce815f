#include "study/comparison_roles.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "base/number_text.hpp"
#include "study/schema_reader.hpp"

namespace whirl {

namespace {

bool same_value(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(std::abs(a), std::abs(b)); }

const ControllerSpec* named(const std::vector<ControllerSpec>& controllers, const std::string& name) {
  for (const ControllerSpec& c : controllers)
    if (c.name == name) return &c;
  return nullptr;
}

// Fill each empty role by the default rule, around the ones already set: modulated first, then the mean-gain
// control (not the baseline), then the baseline (not the mean-gain control).
void fill_roles(const std::vector<ControllerSpec>& controllers, ComparisonRoles& roles) {
  if (roles.modulated.empty())
    for (const ControllerSpec& c : controllers)
      if (time_varying(c.gains.kind)) {
        roles.modulated = c.name;
        break;
      }
  const ControllerSpec* tvs = named(controllers, roles.modulated);
  if (roles.mean_gain.empty() && tvs)
    for (const ControllerSpec& c : controllers)
      if (c.name != roles.baseline && is_mean_gain_of(c.gains, tvs->gains)) {
        roles.mean_gain = c.name;
        break;
      }
  if (roles.baseline.empty())
    for (const ControllerSpec& c : controllers)
      if (!time_varying(c.gains.kind) && c.name != roles.mean_gain) {
        roles.baseline = c.name;
        break;
      }
}

}  // namespace

bool is_mean_gain_of(const ControllerGains& pd, const ControllerGains& tvs) {
  return pd.kind == ControllerKind::pd && tvs.kind == ControllerKind::tvs && same_value(pd.p, tvs.P1) &&
         same_value(pd.d, tvs.d);
}

ComparisonRoles infer_roles(const std::vector<ControllerSpec>& controllers) {
  ComparisonRoles roles;
  fill_roles(controllers, roles);
  return roles;
}

void read_comparison(const toml_reader::Section& top, Study& study) {
  using toml_reader::quote;
  using toml_reader::Section;
  const Section s = top.sub("comparison");
  schema::allow(s);
  ComparisonRoles roles;
  roles.declared = s.table() != nullptr;
  struct Role {
    const char* key;
    std::string ComparisonRoles::*slot;
    ControllerKind kind;
  };
  for (const Role& role : {Role{"baseline", &ComparisonRoles::baseline, ControllerKind::pd},
                           Role{"modulated", &ComparisonRoles::modulated, ControllerKind::tvs},
                           Role{"mean_gain", &ComparisonRoles::mean_gain, ControllerKind::pd}}) {
    const toml::node* n = s.node(role.key);
    if (!n) continue;
    const std::string name = s.to_string(n, s.key(role.key), true);
    const ControllerSpec* c = named(study.controllers, name);
    if (!c) s.fail(n, s.key(role.key), s.key(role.key) + " = " + quote(name) + " is not a [controller.NAME] table");
    if (c->gains.kind != role.kind)
      s.fail(n, s.key(role.key),
             s.key(role.key) + " = " + quote(name) + " is a " + quote(to_string(c->gains.kind)) +
                 " controller; the role needs " + quote(to_string(role.kind)));
    roles.*role.slot = name;
  }
  fill_roles(study.controllers, roles);
  if (s.has("baseline") && s.has("mean_gain") && roles.baseline == roles.mean_gain)
    s.fail(s.node("mean_gain"), s.key("mean_gain"),
           "comparison.baseline and comparison.mean_gain name one controller, " + quote(roles.baseline) +
               "; the control case must be another PD controller");
  study.roles = std::move(roles);
}

}  // namespace whirl
