#include "analysis/shooting.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "integrate/flow.hpp"

namespace whirl {

std::vector<std::complex<double>> sorted_eigenvalues(const Eigen::Matrix4d& M) {
  Eigen::EigenSolver<Eigen::Matrix4d> solver(M, false);
  std::vector<std::complex<double>> values(solver.eigenvalues().data(), solver.eigenvalues().data() + 4);
  std::sort(values.begin(), values.end(), [](const auto& a, const auto& b) {
    const double ma = std::abs(a), mb = std::abs(b);
    if (ma != mb) return ma > mb;
    if (a.real() != b.real()) return a.real() > b.real();
    return a.imag() > b.imag();
  });
  return values;
}

namespace {

// The n-fold map period by period: its end point, the n orbit points and the chained monodromy.
struct MapEvaluation {
  State end;
  std::vector<State> points;
  Eigen::Matrix4d monodromy;
  Outcome outcome = Outcome::running;
};

MapEvaluation evaluate_map(const RotorSystem& system, double tau0, const State& start, int n,
                           const SolverSettings& solver, IntegrationStats& stats) {
  const double period = forcing_period(system.Omega());
  MapEvaluation result;
  result.monodromy = Eigen::Matrix4d::Identity();
  State s = start;
  for (int k = 0; k < n; ++k) {
    result.points.push_back(s);
    const FlowResult step = flow(system, tau0 + k * period, s, period, solver, true);
    stats += step.stats;
    if (step.outcome != Outcome::running) {
      result.outcome = step.outcome;
      return result;
    }
    result.monodromy = step.jacobian * result.monodromy;
    s = step.end;
  }
  result.end = s;
  return result;
}

}  // namespace

PeriodicOrbit shoot_periodic_orbit(const RotorSystem& system, double tau0, const State& guess, int n,
                                   const SolverSettings& solver, const ShootingSettings& settings) {
  PeriodicOrbit orbit;
  orbit.period = n;
  State P = guess;
  MapEvaluation map;
  for (int iteration = 0; iteration <= settings.max_iterations; ++iteration) {
    map = evaluate_map(system, tau0, P, n, solver, orbit.stats);
    if (map.outcome != Outcome::running) {
      orbit.outcome = map.outcome;
      return orbit;
    }
    const State residual = map.end - P;
    orbit.residual = residual.cwiseAbs().maxCoeff();
    orbit.iterations = iteration;
    if (orbit.residual < settings.residual_tol) {
      orbit.converged = true;
      break;
    }
    if (iteration == settings.max_iterations) break;
    State update = (map.monodromy - Eigen::Matrix4d::Identity()).fullPivLu().solve(-residual);
    const double size = update.cwiseAbs().maxCoeff();
    if (!std::isfinite(size)) break;
    if (size > settings.max_step) update *= settings.max_step / size;
    P += update;
  }
  orbit.points = map.points;
  orbit.monodromy = map.monodromy;
  orbit.multipliers = sorted_eigenvalues(map.monodromy);
  orbit.max_multiplier = std::abs(orbit.multipliers.front());
  orbit.minimal_period = n;
  if (orbit.converged) {
    const double scale = 1.0 + P.cwiseAbs().maxCoeff();
    for (int d = 1; d < n; ++d) {
      if (n % d != 0) continue;
      if ((orbit.points[d] - orbit.points[0]).cwiseAbs().maxCoeff() < 1e-8 * scale) {
        orbit.minimal_period = d;
        break;
      }
    }
  }
  return orbit;
}

}  // namespace whirl
