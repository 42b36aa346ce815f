// The peer of `whirl sweep` as a whole process: one upward sweep done as a user would write it with
// Boost.odeint — runge_kutta_fehlberg78 at tolerance 1e-9, 1,200 forcing periods per speed from the
// previous speed's state, no event location (a state past the pole face restarts the next speed from
// rest, as whirl does), the last 128 stroboscopic points per speed printed as CSV for a bifurcation
// diagram. The right-hand side is whirl's own (model/rhs.hpp), so the two differ only in how they
// integrate and decide. docs/numerics.md ("Against a user's odeint script") times the pair:
//
//   odeint_peer pd|tvs FROM:TO:COUNT > points.csv
//   whirl sweep reports/paper.toml --controller pd --omega FROM:TO:COUNT --direction up > points.csv
#include <array>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>

#include "model/rhs.hpp"
#include "model/rotor_system.hpp"

namespace {

using PeerState = std::array<double, 4>;

struct Struck {};

int usage() {
  std::fprintf(stderr, "usage: odeint_peer pd|tvs FROM:TO:COUNT\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  namespace odeint = boost::numeric::odeint;
  using whirl::ControllerGains;
  using whirl::ControllerKind;
  if (argc != 3) return usage();
  const std::string controller = argv[1];
  if (controller != "pd" && controller != "tvs") return usage();
  double from = 0, to = 0;
  int count = 0;
  if (std::sscanf(argv[2], "%lf:%lf:%d", &from, &to, &count) != 3 || count < 2) return usage();
  // The gains of reports/paper.toml's [controller.pd] and [controller.tvs].
  const ControllerGains gains = controller == "pd" ? ControllerGains{ControllerKind::pd, 1.255, 1.80, 0.05, 0.045}
                                                   : ControllerGains{ControllerKind::tvs, 0.0, 1.80, 0.05, 0.045};
  const whirl::RotorParams rotor;
  constexpr int periods_per_speed = 1200, printed_periods = 128;
  std::printf("omega,x,y\n");
  PeerState x{0.0, 0.0, 0.0, 0.0};
  for (int i = 0; i < count; ++i) {
    const double Omega = from + (to - from) * i / (count - 1);
    const double period = 2.0 * std::numbers::pi / Omega;
    auto system = [&](const PeerState& s, PeerState& ds, double tau) {
      const whirl::State d = whirl::derivative(rotor, gains, Omega, tau, whirl::State(s[0], s[1], s[2], s[3]));
      for (int k = 0; k < 4; ++k) ds[k] = d[k];
    };
    auto on_pole_face = [](const PeerState& s, double) {
      if (!(std::abs(s[0]) < whirl::pole_face_limit && std::abs(s[1]) < whirl::pole_face_limit)) throw Struck{};
    };
    auto stepper = odeint::make_controlled(1e-9, 1e-9, odeint::runge_kutta_fehlberg78<PeerState>());
    try {
      for (int k = 0; k < periods_per_speed; ++k) {
        odeint::integrate_adaptive(stepper, system, x, k * period, (k + 1) * period, period / 100.0, on_pole_face);
        if (k >= periods_per_speed - printed_periods) std::printf("%.10g,%.10g,%.10g\n", Omega, x[0], x[1]);
      }
    } catch (const Struck&) {
      x = {0.0, 0.0, 0.0, 0.0};
      std::printf("%.10g,,\n", Omega);
    } catch (const odeint::step_adjustment_error&) {
      x = {0.0, 0.0, 0.0, 0.0};
      std::printf("%.10g,,\n", Omega);
    }
  }
  return 0;
}
