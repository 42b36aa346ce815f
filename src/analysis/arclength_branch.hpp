// A pseudo-arclength branch as plain data — its settings, points, folds and period doublings, and why it
// stopped — without the corrector and the steppers of analysis/arclength.hpp.
#pragma once

#include <complex>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "analysis/bifurcation.hpp"
#include "integrate/solver.hpp"

namespace whirl {

struct ArclengthSettings {
  double initial_step = 0.01;  // arclength in (x, p)
  double min_step = 1e-6;      // give up (step-too-small) below this
  double max_step = 0.05;
  int max_points = 2000;
  int max_iterations = 8;         // corrector updates per point
  int easy_iterations = 3;        // converged in at most this many: grow the step by 1.5
  double residual_tol = 1e-10;    // |F|∞ at convergence
  double parameter_delta = 1e-5;  // central difference for ∂F/∂p
  double locate_tol = 1e-4;       // folds and period doublings bisected along the arc to this
  double switch_step = 0.01;      // first arclength step onto a doubled branch
  double section_fraction = 0.0;  // the section at t ≡ fraction·T(p) (mod T): the rotor's φ/2π
  double max_multiplier = 0.0;    // > 0: stop (multiplier-limit) after the first point with |μ|max above this —
                                  // single shooting of so unstable an orbit is ill-conditioned, and slow
};

template <int N>
struct ArcPoint {  // filled by continue_arclength (analysis/arclength.hpp)
  using Vector = Eigen::Matrix<double, N, 1>;
  double p = 0.0;                                 // the parameter (Ω for the rotor)
  Vector x = Vector::Zero();                      // the orbit's section point at t = 0
  std::vector<std::complex<double>> multipliers;  // of the n-fold map, largest modulus first
  double max_multiplier = 0.0;
  bool stable = false;
  double tangent_p = 0.0;  // p-component of the unit tangent (0 at a fold)
  int iterations = 0;      // corrector updates
};

template <int N>
struct ArcEvent {  // a fold or period doubling found between two points
  using Vector = Eigen::Matrix<double, N, 1>;
  BifurcationType type = BifurcationType::fold;  // fold or period_doubling
  double p = 0.0;
  Vector x = Vector::Zero();
  std::complex<double> multiplier;    // the one nearest +1 (fold) or −1 (period doubling)
  Vector direction = Vector::Zero();  // period doubling: the eigenvector v₋₁ (unit ∞-norm)
  double bracket = 0.0;               // length of the final arc bracket
  std::size_t segment = 0;            // found between points[segment − 1] and points[segment]
};

enum class ArcStop { reached_end, step_too_small, max_points, multiplier_limit };
const char* to_string(ArcStop stop);

template <int N>
struct ArcBranch {                  // filled by continue_arclength
  int period = 1;                   // n of the n-fold map
  std::vector<ArcPoint<N>> points;  // in the order walked
  std::vector<ArcEvent<N>> events;  // in the order found
  ArcStop stop = ArcStop::reached_end;
  IntegrationStats stats;
};

}  // namespace whirl
