// Dormand–Prince 8(5,3) explicit Runge–Kutta stepper with its 7th-order continuous extension (Hairer,
// Nørsett & Wanner, "Solving ODEs I", 2nd ed., §II.10, dop853): 12 stages per step (first-same-as-last),
// an error estimate that blends the 5th- and 3rd-order embedded solutions, and 3 more stages for the
// dense output, evaluated only when something asks for a point inside the step.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <utility>

#include <Eigen/Core>

#include "integrate/hybrid_system.hpp"

namespace whirl {

// The published coefficients (nodes c, weights b, stage matrix a; the 5th-order error weights e5 and the
// 3rd-order weights b3; the dense-output stages 14–16 and the interpolant's coefficients d4…d7). Only
// nonzero entries are named; stages 2 and 3 feed nothing after stage 4.
struct Dop853Tableau {
  static constexpr double c2 = 0.526001519587677318785587544488e-01, c3 = 0.789002279381515978178381316732e-01,
                          c4 = 0.118350341907227396726757197510e+00, c5 = 0.281649658092772603273242802490e+00,
                          c6 = 0.333333333333333333333333333333e+00, c7 = 0.25,
                          c8 = 0.307692307692307692307692307692e+00, c9 = 0.651282051282051282051282051282e+00,
                          c10 = 0.6, c11 = 0.857142857142857142857142857142e+00, c14 = 0.1, c15 = 0.2,
                          c16 = 0.777777777777777777777777777778e+00;

  static constexpr double a21 = 5.26001519587677318785587544488e-2;
  static constexpr double a31 = 1.97250569845378994544595329183e-2, a32 = 5.91751709536136983633785987549e-2;
  static constexpr double a41 = 2.95875854768068491816892993775e-2, a43 = 8.87627564304205475450678981324e-2;
  static constexpr double a51 = 2.41365134159266685502369798665e-1, a53 = -8.84549479328286085344864962717e-1,
                          a54 = 9.24834003261792003115737966543e-1;
  static constexpr double a61 = 3.7037037037037037037037037037e-2, a64 = 1.70828608729473871279604482173e-1,
                          a65 = 1.25467687566822425016691814123e-1;
  static constexpr double a71 = 3.7109375e-2, a74 = 1.70252211019544039314978060272e-1,
                          a75 = 6.02165389804559606850219397283e-2, a76 = -1.7578125e-2;
  static constexpr double a81 = 3.70920001185047927108779319836e-2, a84 = 1.70383925712239993810214054705e-1,
                          a85 = 1.07262030446373284651809199168e-1, a86 = -1.53194377486244017527936158236e-2,
                          a87 = 8.27378916381402288758473766002e-3;
  static constexpr double a91 = 6.24110958716075717114429577812e-1, a94 = -3.36089262944694129406857109825e0,
                          a95 = -8.68219346841726006818189891453e-1, a96 = 2.75920996994467083049415600797e1,
                          a97 = 2.01540675504778934086186788979e1, a98 = -4.34898841810699588477366255144e1;
  static constexpr double a101 = 4.77662536438264365890433908527e-1, a104 = -2.48811461997166764192642586468e0,
                          a105 = -5.90290826836842996371446475743e-1, a106 = 2.12300514481811942347288949897e1,
                          a107 = 1.52792336328824235832596922938e1, a108 = -3.32882109689848629194453265587e1,
                          a109 = -2.03312017085086261358222928593e-2;
  static constexpr double a111 = -9.3714243008598732571704021658e-1, a114 = 5.18637242884406370830023853209e0,
                          a115 = 1.09143734899672957818500254654e0, a116 = -8.14978701074692612513997267357e0,
                          a117 = -1.85200656599969598641566180701e1, a118 = 2.27394870993505042818970056734e1,
                          a119 = 2.49360555267965238987089396762e0, a1110 = -3.0467644718982195003823669022e0;
  static constexpr double a121 = 2.27331014751653820792359768449e0, a124 = -1.05344954667372501984066689879e1,
                          a125 = -2.00087205822486249909675718444e0, a126 = -1.79589318631187989172765950534e1,
                          a127 = 2.79488845294199600508499808837e1, a128 = -2.85899827713502369474065508674e0,
                          a129 = -8.87285693353062954433549289258e0, a1210 = 1.23605671757943030647266201528e1,
                          a1211 = 6.43392746015763530355970484046e-1;

  static constexpr double b1 = 5.42937341165687622380535766363e-2, b6 = 4.45031289275240888144113950566e0,
                          b7 = 1.89151789931450038304281599044e0, b8 = -5.8012039600105847814672114227e0,
                          b9 = 3.1116436695781989440891606237e-1, b10 = -1.52160949662516078556178806805e-1,
                          b11 = 2.01365400804030348374776537501e-1, b12 = 4.47106157277725905176885569043e-2;

  // y8 − y3 = h (b − b3)·k, with b3 nonzero at stages 1, 9, 12.
  static constexpr double b3_1 = 0.244094488188976377952755905512e+00, b3_9 = 0.733846688281611857341361741547e+00,
                          b3_12 = 0.220588235294117647058823529412e-01;
  // y8 − y5 = h e5·k.
  static constexpr double e5_1 = 0.1312004499419488073250102996e-01, e5_6 = -0.1225156446376204440720569753e+01,
                          e5_7 = -0.4957589496572501915214079952e+00, e5_8 = 0.1664377182454986536961530415e+01,
                          e5_9 = -0.3503288487499736816886487290e+00, e5_10 = 0.3341791187130174790297318841e+00,
                          e5_11 = 0.8192320648511571246570742613e-01, e5_12 = -0.2235530786388629525884427845e-01;

  // Dense-output stages; stage 13 is f at the step's end.
  static constexpr double a141 = 5.61675022830479523392909219681e-2, a147 = 2.53500210216624811088794765333e-1,
                          a148 = -2.46239037470802489917441475441e-1, a149 = -1.24191423263816360469010140626e-1,
                          a1410 = 1.5329179827876569731206322685e-1, a1411 = 8.20105229563468988491666602057e-3,
                          a1412 = 7.56789766054569976138603589584e-3, a1413 = -8.298e-3;
  static constexpr double a151 = 3.18346481635021405060768473261e-2, a156 = 2.83009096723667755288322961402e-2,
                          a157 = 5.35419883074385676223797384372e-2, a158 = -5.49237485713909884646569340306e-2,
                          a1511 = -1.08347328697249322858509316994e-4, a1512 = 3.82571090835658412954920192323e-4,
                          a1513 = -3.40465008687404560802977114492e-4, a1514 = 1.41312443674632500278074618366e-1;
  static constexpr double a161 = -4.28896301583791923408573538692e-1, a166 = -4.69762141536116384314449447206e0,
                          a167 = 7.68342119606259904184240953878e0, a168 = 4.06898981839711007970213554331e0,
                          a169 = 3.56727187455281109270669543021e-1, a1613 = -1.39902416515901462129418009734e-3,
                          a1614 = 2.9475147891527723389556272149e0, a1615 = -9.15095847217987001081870187138e0;

  // Interpolant coefficients: row r (4…7) has entries at stages 1, 6–16.
  static constexpr double d[4][12] = {
      {-0.84289382761090128651353491142e+01, 0.56671495351937776962531783590e+00, -0.30689499459498916912797304727e+01,
       0.23846676565120698287728149680e+01, 0.21170345824450282767155149946e+01, -0.87139158377797299206789907490e+00,
       0.22404374302607882758541771650e+01, 0.63157877876946881815570249290e+00, -0.88990336451333310820698117400e-01,
       0.18148505520854727256656404962e+02, -0.91946323924783554000451984436e+01, -0.44360363875948939664310572000e+01},
      {0.10427508642579134603413151009e+02, 0.24228349177525818288430175319e+03, 0.16520045171727028198505394887e+03,
       -0.37454675472269020279518312152e+03, -0.22113666853125306036270938578e+02, 0.77334326684722638389603898808e+01,
       -0.30674084731089398182061213626e+02, -0.93321305264302278729567221706e+01, 0.15697238121770843886131091075e+02,
       -0.31139403219565177677282850411e+02, -0.93529243588444783865713862664e+01, 0.35816841486394083752465898540e+02},
      {0.19985053242002433820987653617e+02, -0.38703730874935176555105901742e+03, -0.18917813819516756882830838328e+03,
       0.52780815920542364900561016686e+03, -0.11573902539959630126141871134e+02, 0.68812326946963000169666922661e+01,
       -0.10006050966910838403183860980e+01, 0.77771377980534432092869265740e+00, -0.27782057523535084065932004339e+01,
       -0.60196695231264120758267380846e+02, 0.84320405506677161018159903784e+02, 0.11992291136182789328035130030e+02},
      {-0.25693933462703749003312586129e+02, -0.15418974869023643374053993627e+03, -0.23152937917604549567536039109e+03,
       0.35763911791061412378285349910e+03, 0.93405324183624310003907691704e+02, -0.37458323136451633156875139351e+02,
       0.10409964950896230045147246184e+03, 0.29840293426660503123344363579e+02, -0.43533456590011143754432175058e+02,
       0.96324553959188282948394950600e+02, -0.39177261675615439165231486172e+02,
       -0.14972683625798562581422125276e+03}};
};

template <OdeSystem System>
class Dop853 {
 public:
  using Vector = typename System::Vector;
  using Mode = typename System::Mode;
  static constexpr int order = 8;
  static constexpr bool adaptive = true;
  static constexpr int stages_per_step = 12;           // stages 2–12 and f at the end (the next step's stage 1)
  static constexpr int dense_stages = 3;               // stages 14–16, once per step whose inside is asked for
  static constexpr double error_exponent = 1.0 / 8.0;  // the blended estimate behaves like h^8

  void begin(const System& system, double t, const Vector& y, Mode mode) {
    t0_ = t;
    start_ = time_at(system, t);
    y0_ = y;
    k_[0] = system.derivative(start_, y, mode);
  }

  // Try a step of size h on branch `mode`: fills y1() and returns the scaled error norm (≤ 1: within
  // tolerance), Hairer's blend err5² / sqrt(err5² + 0.01 err3²) of the two embedded estimates.
  [[gnu::flatten]] double attempt(const System& system, double h, Mode mode, double rtol, double atol) {
    using T = Dop853Tableau;
    system_ = &system;
    mode_ = mode;
    h_ = h;
    dense_ready_ = false;
    static constexpr std::array<double, 11> nodes{T::c2, T::c3, T::c4,  T::c5,  T::c6, T::c7,
                                                  T::c8, T::c9, T::c10, T::c11, 1.0};
    const auto t = stage_times(system, start_, h, nodes);  // stage i + 2 at t[i]; stages 12 and 13 at t[10]
    const Vector* k = k_;
    auto f = [&](int i, const Vector& y) { k_[i] = system.derivative(t[i - 1], y, mode); };
    // Each stage's input as (the part known before the last stage) + (h a) × the last stage: the step is a
    // chain of dependent stages, and this leaves one multiply and one add between a stage and the next.
    const Vector& y0 = y0_;
    f(1, y0 + (h * T::a21) * k[0]);
    f(2, (y0 + h * (T::a31 * k[0])) + (h * T::a32) * k[1]);
    f(3, (y0 + h * (T::a41 * k[0])) + (h * T::a43) * k[2]);
    f(4, (y0 + h * (T::a51 * k[0] + T::a53 * k[2])) + (h * T::a54) * k[3]);
    f(5, (y0 + h * (T::a61 * k[0] + T::a64 * k[3])) + (h * T::a65) * k[4]);
    f(6, (y0 + h * (T::a71 * k[0] + T::a74 * k[3] + T::a75 * k[4])) + (h * T::a76) * k[5]);
    f(7, (y0 + h * (T::a81 * k[0] + T::a84 * k[3] + T::a85 * k[4] + T::a86 * k[5])) + (h * T::a87) * k[6]);
    f(8,
      (y0 + h * (T::a91 * k[0] + T::a94 * k[3] + T::a95 * k[4] + T::a96 * k[5] + T::a97 * k[6])) + (h * T::a98) * k[7]);
    f(9,
      (y0 + h * (T::a101 * k[0] + T::a104 * k[3] + T::a105 * k[4] + T::a106 * k[5] + T::a107 * k[6] + T::a108 * k[7])) +
          (h * T::a109) * k[8]);
    f(10, (y0 + h * (T::a111 * k[0] + T::a114 * k[3] + T::a115 * k[4] + T::a116 * k[5] + T::a117 * k[6] +
                     T::a118 * k[7] + T::a119 * k[8])) +
              (h * T::a1110) * k[9]);
    f(11, (y0 + h * (T::a121 * k[0] + T::a124 * k[3] + T::a125 * k[4] + T::a126 * k[5] + T::a127 * k[6] +
                     T::a128 * k[7] + T::a129 * k[8] + T::a1210 * k[9])) +
              (h * T::a1211) * k[10]);
    const Vector slope_before_last =
        T::b1 * k[0] + T::b6 * k[5] + T::b7 * k[6] + T::b8 * k[7] + T::b9 * k[8] + T::b10 * k[9] + T::b11 * k[10];
    y1_ = (y0 + h * slope_before_last) + (h * T::b12) * k[11];
    k_[12] = system.derivative(t[10], y1_, mode);
    if (rtol <= 0.0) return 0.0;  // fixed-step use
    const Vector error5 = T::e5_1 * k[0] + T::e5_6 * k[5] + T::e5_7 * k[6] + T::e5_8 * k[7] + T::e5_9 * k[8] +
                          T::e5_10 * k[9] + T::e5_11 * k[10] + T::e5_12 * k[11];
    const Vector slope = slope_before_last + T::b12 * k[11];
    const Vector error3 = slope - T::b3_1 * k[0] - T::b3_9 * k[8] - T::b3_12 * k[11];
    const auto scale = atol + rtol * y0_.cwiseAbs().cwiseMax(y1_.cwiseAbs()).array();
    const double err5 = (error5.array() / scale).square().sum();
    const double err3 = (error3.array() / scale).square().sum();
    double denominator = err5 + 0.01 * err3;
    if (denominator <= 0.0) denominator = 1.0;
    return std::abs(h) * err5 / std::sqrt(static_cast<double>(y0_.size()) * denominator);
  }

  // error^(−1/8) for step control, by three square roots: a shorter chain than pow, and it lies between one
  // step and the next.
  static double step_factor(double error) { return 1.0 / std::sqrt(std::sqrt(std::sqrt(error))); }

  const Vector& y0() const { return y0_; }  // the start of the last attempted step
  const Vector& y1() const { return y1_; }
  double h() const { return h_; }
  double t0() const { return t0_; }

  // y(t0 + θh), θ ∈ [0, 1], on the last attempted step.
  Vector dense(double theta) const {
    if (!dense_ready_) build_dense();
    const double eta = 1.0 - theta;
    const Vector high = r_[4] + theta * (r_[5] + eta * (r_[6] + theta * r_[7]));
    return r_[0] + theta * (r_[1] + eta * (r_[2] + theta * (r_[3] + eta * high)));
  }

  // Right-hand-side evaluations spent on dense output so far (the driver adds them to its statistics).
  std::int64_t dense_evaluations() const { return dense_evaluations_; }

  void accept() {
    t0_ += h_;
    // The next start's time, taken once for all its attempts and its dense output. (Carrying the last
    // stage's rotated phase forward instead would save this sincos; it measured 3–4% per step.)
    start_ = time_at(*system_, t0_);
    y0_ = y1_;
    k_[0] = k_[12];
  }

 private:
  // Evaluate stages 14–16 on the last attempt and form the interpolant's coefficients.
  [[gnu::flatten]] void build_dense() const {
    using T = Dop853Tableau;
    static constexpr std::array<double, 3> nodes{T::c14, T::c15, T::c16};
    const Vector* k = k_;
    const double h = h_;
    const auto t = stage_times(*system_, start_, h, nodes);
    const Vector k14 =
        system_->derivative(t[0],
                            y0_ + h * (T::a141 * k[0] + T::a147 * k[6] + T::a148 * k[7] + T::a149 * k[8] +
                                       T::a1410 * k[9] + T::a1411 * k[10] + T::a1412 * k[11] + T::a1413 * k[12]),
                            mode_);
    const Vector k15 =
        system_->derivative(t[1],
                            y0_ + h * (T::a151 * k[0] + T::a156 * k[5] + T::a157 * k[6] + T::a158 * k[7] +
                                       T::a1511 * k[10] + T::a1512 * k[11] + T::a1513 * k[12] + T::a1514 * k14),
                            mode_);
    const Vector k16 =
        system_->derivative(t[2],
                            y0_ + h * (T::a161 * k[0] + T::a166 * k[5] + T::a167 * k[6] + T::a168 * k[7] +
                                       T::a169 * k[8] + T::a1613 * k[12] + T::a1614 * k14 + T::a1615 * k15),
                            mode_);
    dense_evaluations_ += dense_stages;
    const Vector difference = y1_ - y0_;
    const Vector spline = h * k[0] - difference;
    r_[0] = y0_;
    r_[1] = difference;
    r_[2] = spline;
    r_[3] = difference - h * k[12] - spline;
    for (int row = 0; row < 4; ++row) {
      const double* dr = T::d[row];
      r_[4 + row] = h * (dr[0] * k[0] + dr[1] * k[5] + dr[2] * k[6] + dr[3] * k[7] + dr[4] * k[8] + dr[5] * k[9] +
                         dr[6] * k[10] + dr[7] * k[11] + dr[8] * k[12] + dr[9] * k14 + dr[10] * k15 + dr[11] * k16);
    }
    dense_ready_ = true;
  }

  using Time = decltype(time_at(std::declval<const System&>(), 0.0));
  const System* system_ = nullptr;
  Mode mode_{};
  double t0_ = 0.0, h_ = 0.0;
  Time start_{};  // the time t0 in the system's form
  Vector y0_, y1_;
  Vector k_[13];  // stages 1–13 of the last attempt (k_[12] = f at its end, the next k_[0])
  // The interpolant is built lazily by a const query, so its cache is mutable; a stepper is never shared.
  mutable Vector r_[8];
  mutable bool dense_ready_ = false;
  mutable std::int64_t dense_evaluations_ = 0;
};

}  // namespace whirl
