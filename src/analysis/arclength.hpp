// Pseudo-arclength continuation (Keller) of the period-n fixed points of a stroboscopic map in (x, p), p a
// scalar parameter (the speed ratio Ω for the rotor): a tangent predictor, a Newton corrector on
// F(x, p) = Φ_n(x; p) − x = 0 bordered by the arclength constraint, and step control. Unlike stepping in p
// it passes folds and follows the unstable parts. Between two points it detects a fold (the tangent's
// p-component changes sign) and a period doubling (det(M + I) changes sign: a real multiplier crosses −1),
// and locates each by bisection along the arc until the bracket is shorter than the tolerance (which bounds
// the error in p as well, |dp/ds| ≤ 1). At a period doubling it can switch onto the doubled branch: the
// 2n-fold map from x ± ε·v₋₁ (v₋₁ the multiplier's eigenvector). Generic over any periodically forced
// System (the shooting's interface), so that oscillators with known answers test the rotor's code.
#pragma once

#include <algorithm>
#include <cmath>
#include <complex>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "analysis/arclength_branch.hpp"
#include "analysis/bifurcation.hpp"
#include "analysis/shooting.hpp"
#include "base/bisection.hpp"
#include "integrate/flow.hpp"
#include "integrate/solver.hpp"

namespace whirl {

namespace arclength_detail {

// The n-fold map at parameter p from x, with ∂Φ/∂x and (when asked) ∂F/∂p; `ok` false when a trajectory
// stopped (struck, diverged, budget).
template <int N>
struct MapEvaluation {
  bool ok = false;
  Eigen::Matrix<double, N, 1> F;
  Eigen::Matrix<double, N, N> M;
  Eigen::Matrix<double, N, 1> Fp;
};

template <class Make, class Period>
class NFoldMap {
 public:
  using System = std::decay_t<decltype(std::declval<Make>()(0.0))>;
  static constexpr int dim = System::dim;
  using Vector = Eigen::Matrix<double, dim, 1>;
  using Matrix = Eigen::Matrix<double, dim, dim>;

  NFoldMap(const Make& make, const Period& period, int n, const SolverSettings& solver, double delta,
           double section_fraction, IntegrationStats& stats)
      : make_(make),
        period_(period),
        n_(n),
        solver_(solver),
        delta_(delta),
        section_fraction_(section_fraction),
        stats_(stats) {}

  std::optional<Vector> image(const Vector& x, double p, Matrix* jacobian) const {
    const System system = make_(p);
    const double T = period_(p);
    const double t0 = section_fraction_ * T;
    Vector s = x;
    if (jacobian) jacobian->setIdentity();
    for (int k = 0; k < n_; ++k) {
      const auto step = flow(system, t0 + k * T, s, T, with_budget_left(solver_, stats_), T, jacobian != nullptr);
      stats_ += step.stats;
      if (step.outcome != Outcome::running) return std::nullopt;
      if (jacobian) *jacobian = step.jacobian * *jacobian;
      s = step.end;
    }
    return s;
  }

  MapEvaluation<dim> evaluate(const Vector& x, double p) const {
    MapEvaluation<dim> e;
    const auto end = image(x, p, &e.M);
    if (!end) return e;
    const auto up = image(x, p + delta_, nullptr);
    const auto down = image(x, p - delta_, nullptr);
    if (!up || !down) return e;
    e.F = *end - x;
    e.Fp = (*up - *down) / (2.0 * delta_);
    e.ok = true;
    return e;
  }

  int n() const { return n_; }

 private:
  const Make& make_;
  const Period& period_;
  int n_;
  SolverSettings solver_;
  double delta_;
  double section_fraction_;
  IntegrationStats& stats_;
};

template <int N>
using Augmented = Eigen::Matrix<double, N + 1, 1>;

template <int N>
Eigen::Matrix<double, N + 1, N + 1> bordered(const MapEvaluation<N>& e, const Augmented<N>& t) {
  Eigen::Matrix<double, N + 1, N + 1> J;
  J.template topLeftCorner<N, N>() = e.M - Eigen::Matrix<double, N, N>::Identity();
  J.template topRightCorner<N, 1>() = e.Fp;
  J.template bottomRows<1>() = t.transpose();
  return J;
}

// The unit tangent at a point, oriented along `previous`.
template <int N>
Augmented<N> tangent(const MapEvaluation<N>& e, const Augmented<N>& previous) {
  Augmented<N> rhs = Augmented<N>::Zero();
  rhs[N] = 1.0;
  Augmented<N> t = bordered(e, previous).fullPivLu().solve(rhs);
  return t / t.norm();
}

template <int N>
struct Corrected {
  bool converged = false;
  Augmented<N> u;
  MapEvaluation<N> map;
  int iterations = 0;
};

// Newton on [F(u); t·(u − predicted)] = 0 from the prediction.
template <class Map, int N = Map::dim>
Corrected<N> correct(const Map& map, const Augmented<N>& predicted, const Augmented<N>& t,
                     const ArclengthSettings& settings) {
  Corrected<N> c;
  c.u = predicted;
  for (int iteration = 0; iteration <= settings.max_iterations; ++iteration) {
    c.map = map.evaluate(c.u.template head<N>(), c.u[N]);
    if (!c.map.ok) return c;
    c.iterations = iteration;
    if (c.map.F.cwiseAbs().maxCoeff() < settings.residual_tol) {
      c.converged = true;
      return c;
    }
    if (iteration == settings.max_iterations) break;
    Augmented<N> G;
    G.template head<N>() = c.map.F;
    G[N] = t.dot(c.u - predicted);
    const Augmented<N> update = bordered(c.map, t).fullPivLu().solve(-G);
    if (!update.allFinite()) break;
    c.u += update;
  }
  return c;
}

template <int N>
ArcPoint<N> make_point(const Corrected<N>& c, const Augmented<N>& t) {
  ArcPoint<N> point;
  point.p = c.u[N];
  point.x = c.u.template head<N>();
  point.multipliers = sorted_eigenvalues<N>(c.map.M);
  point.max_multiplier = std::abs(point.multipliers.front());
  point.stable = point.max_multiplier < 1.0;
  point.tangent_p = t[N];
  point.iterations = c.iterations;
  return point;
}

template <int N>
std::complex<double> nearest_multiplier(const std::vector<std::complex<double>>& values, double target) {
  return *std::min_element(values.begin(), values.end(),
                           [&](const auto& a, const auto& b) { return std::abs(a - target) < std::abs(b - target); });
}

// Follow the branch from a first corrected point with tangent orientation `orient` until p leaves
// [p_min, p_max] or the step or point budget runs out.
template <class Map, int N = Map::dim>
void follow(const Map& map, Corrected<N> current, const Augmented<N>& orient, double p_min, double p_max,
            const ArclengthSettings& settings, ArcBranch<N>& branch) {
  Augmented<N> t = tangent(current.map, orient);
  branch.points.push_back(make_point(current, t));
  double h = settings.initial_step;
  auto det_plus = [](const MapEvaluation<N>& e) {
    return (e.M + Eigen::Matrix<double, N, N>::Identity()).determinant();
  };
  while (static_cast<int>(branch.points.size()) < settings.max_points) {
    const Augmented<N> predicted = current.u + h * t;
    Corrected<N> next = correct(map, predicted, t, settings);
    // A correction longer than the step is taken as a jump to another branch.
    if (!next.converged || (next.u - predicted).norm() > h) {
      h *= 0.5;
      if (!(h >= settings.min_step) || h == 0.0) {  // a min_step of 0 still ends: h underflows to 0
        branch.stop = ArcStop::step_too_small;
        return;
      }
      continue;
    }
    const Augmented<N> t_next = tangent(next.map, t);
    // Events between current and next, bisected along the arc s ∈ (0, h) from current with tangent t.
    const bool fold = t[N] * t_next[N] < 0.0;
    const bool doubling = det_plus(current.map) * det_plus(next.map) < 0.0;
    for (const bool is_fold : {true, false}) {
      if (is_fold ? !fold : !doubling) continue;
      auto indicator = [&](const Corrected<N>& c) { return is_fold ? tangent(c.map, t)[N] : det_plus(c.map); };
      const double sign_lo = indicator(current) > 0.0 ? 1.0 : -1.0;
      double lo = 0.0, hi = h;
      Corrected<N> at = next;
      for (int halving = 0; keep_halving(lo, hi, settings.locate_tol, halving); ++halving) {
        const double mid = 0.5 * (lo + hi);
        Corrected<N> c = correct(map, current.u + mid * t, t, settings);
        if (!c.converged) break;
        (indicator(c) * sign_lo > 0.0 ? lo : hi) = mid;
        at = std::move(c);
      }
      ArcEvent<N> event;
      event.type = is_fold ? BifurcationType::fold : BifurcationType::period_doubling;
      event.p = at.u[N];
      event.x = at.u.template head<N>();
      event.bracket = hi - lo;
      const auto values = sorted_eigenvalues<N>(at.map.M);
      event.multiplier = nearest_multiplier<N>(values, is_fold ? 1.0 : -1.0);
      if (!is_fold) {
        Eigen::EigenSolver<Eigen::Matrix<double, N, N>> eigen(at.map.M);
        int best = 0;
        for (int i = 1; i < N; ++i)
          if (std::abs(eigen.eigenvalues()[i] + 1.0) < std::abs(eigen.eigenvalues()[best] + 1.0)) best = i;
        const Eigen::Matrix<double, N, 1> v = eigen.eigenvectors().col(best).real();
        event.direction = v / v.cwiseAbs().maxCoeff();
      }
      event.segment = branch.points.size();
      branch.events.push_back(event);
    }
    if (next.u[N] < p_min || next.u[N] > p_max) {
      branch.stop = ArcStop::reached_end;
      return;
    }
    branch.points.push_back(make_point(next, t_next));
    if (settings.max_multiplier > 0.0 && branch.points.back().max_multiplier > settings.max_multiplier) {
      branch.stop = ArcStop::multiplier_limit;
      return;
    }
    if (next.iterations <= settings.easy_iterations) h = std::min(1.5 * h, settings.max_step);
    current = std::move(next);
    t = t_next;
  }
  branch.stop = ArcStop::max_points;
}

}  // namespace arclength_detail

// Continue the period-n fixed point of the stroboscopic map from the guess x0 at p0 (corrected at fixed p0
// first) towards increasing p (`upward`) or decreasing p, until p leaves [p_min, p_max]. `make(p)` builds
// the System at p, `period(p)` its forcing period; the section is at t ≡ 0.
template <class Make, class Period>
auto continue_arclength(const Make& make, const Period& period, double p0,
                        const typename std::decay_t<decltype(make(0.0))>::Vector& x0, int n, bool upward, double p_min,
                        double p_max, const SolverSettings& solver, const ArclengthSettings& settings = {}) {
  using namespace arclength_detail;
  using Map = NFoldMap<Make, Period>;
  constexpr int N = Map::dim;
  ArcBranch<N> branch;
  branch.period = n;
  const Map map(make, period, n, solver, settings.parameter_delta, settings.section_fraction, branch.stats);
  Augmented<N> u;
  u << x0, p0;
  Augmented<N> fixed_p = Augmented<N>::Zero();
  fixed_p[N] = 1.0;
  Corrected<N> first = correct(map, u, fixed_p, settings);
  if (!first.converged) {
    branch.stop = ArcStop::step_too_small;
    return branch;
  }
  Augmented<N> orient = Augmented<N>::Zero();
  orient[N] = upward ? 1.0 : -1.0;
  follow(map, std::move(first), orient, p_min, p_max, settings, branch);
  return branch;
}

// At a period doubling of an n-branch: follow the 2n-fold map's branch that leaves the orbit along
// `side`·v₋₁ (side = ±1), from the corrected point one switch_step away.
template <class Make, class Period, int N>
ArcBranch<N> switch_to_doubled(const Make& make, const Period& period, const ArcEvent<N>& doubling, int n, double side,
                               double p_min, double p_max, const SolverSettings& solver,
                               const ArclengthSettings& settings = {}) {
  using namespace arclength_detail;
  using Map = NFoldMap<Make, Period>;
  ArcBranch<N> branch;
  branch.period = 2 * n;
  const Map map(make, period, 2 * n, solver, settings.parameter_delta, settings.section_fraction, branch.stats);
  Augmented<N> start, along = Augmented<N>::Zero();
  start << doubling.x, doubling.p;
  along.template head<N>() = side * doubling.direction / doubling.direction.norm();
  Corrected<N> first = correct(map, Augmented<N>(start + settings.switch_step * along), along, settings);
  // It must have left the n-orbit: on the doubled orbit the n-fold image is the orbit's other point.
  const Map single(make, period, n, solver, settings.parameter_delta, settings.section_fraction, branch.stats);
  const auto image = first.converged ? single.image(first.u.template head<N>(), first.u[N], nullptr) : std::nullopt;
  if (!image || (*image - first.u.template head<N>()).cwiseAbs().maxCoeff() < 0.1 * settings.switch_step) {
    branch.stop = ArcStop::step_too_small;
    return branch;
  }
  follow(map, std::move(first), along, p_min, p_max, settings, branch);
  return branch;
}

// A crossing of |μ|max = 1 between two consecutive points of a branch, bisected along the chord between
// them: `before` and `after` are the bracket's ends in walking order, on opposite sides of the unit circle.
template <int N>
struct ArcCrossing {
  ArcPoint<N> before, after;
  int steps = 0;            // bisection corrections that converged
  std::size_t segment = 0;  // between points[segment − 1] and points[segment]
};

// Every crossing of |μ|max = 1 along a branch (whatever multiplier crosses: a real one through ±1 or a
// complex pair), each bracket halved along the chord — corrected on the hyperplane normal to it, the
// bordered Newton of the arc — until shorter than `tol` (which bounds its length in p too). `stats` gets
// the cost. A correction that does not converge ends that bisection early.
template <class Make, class Period, int N>
std::vector<ArcCrossing<N>> stability_crossings(const Make& make, const Period& period, const ArcBranch<N>& branch,
                                                double tol, const SolverSettings& solver,
                                                const ArclengthSettings& settings, IntegrationStats& stats) {
  using namespace arclength_detail;
  using Map = NFoldMap<Make, Period>;
  static_assert(Map::dim == N);
  const Map map(make, period, branch.period, solver, settings.parameter_delta, settings.section_fraction, stats);
  std::vector<ArcCrossing<N>> found;
  for (std::size_t i = 1; i < branch.points.size(); ++i) {
    const ArcPoint<N>&a = branch.points[i - 1], &b = branch.points[i];
    if (a.stable == b.stable) continue;
    Augmented<N> ua, ub;
    ua << a.x, a.p;
    ub << b.x, b.p;
    const double length = (ub - ua).norm();
    const Augmented<N> chord = (ub - ua) / length;
    ArcCrossing<N> crossing{a, b, 0, i};
    double lo = 0.0, hi = length;
    for (int halving = 0; keep_halving(lo, hi, tol, halving); ++halving) {
      const double mid = 0.5 * (lo + hi);
      const Corrected<N> c = correct(map, Augmented<N>(ua + mid * chord), chord, settings);
      if (!c.converged) break;
      ++crossing.steps;
      ArcPoint<N> point = make_point(c, chord);
      point.tangent_p = 0.5 * (a.tangent_p + b.tangent_p);  // the chord's is not the tangent; keep the sign
      if (point.stable == a.stable) {
        lo = mid;
        crossing.before = std::move(point);
      } else {
        hi = mid;
        crossing.after = std::move(point);
      }
    }
    found.push_back(std::move(crossing));
  }
  return found;
}

using RotorArcBranch = ArcBranch<4>;

// The rotor's period-n orbits in Ω by arclength, from a guess at Ω0 on the section t ≡ section_fraction·T.
RotorArcBranch continue_rotor_branch(const RotorParams& rotor, const ControllerGains& gains, double Omega0,
                                     const State& guess, int n, bool upward, double Omega_min, double Omega_max,
                                     const SolverSettings& solver, const ArclengthSettings& settings = {});

}  // namespace whirl
