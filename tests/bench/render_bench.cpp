// Time to render a dense bifurcation diagram (1,000 speeds × 256 section points) to PNG and to SVG.
#include <benchmark/benchmark.h>

#include <cmath>

#include "figure/builders.hpp"
#include "render/cairo_renderer.hpp"

namespace {

whirl::Figure dense_bifurcation() {
  whirl::BifurcationInput in;
  in.controller = whirl::controller_look(0, "PD");
  in.omega.reserve(256'000), in.value.reserve(256'000), in.response_class.reserve(256'000);
  for (int i = 0; i < 1000; ++i) {
    double w = 0.2 + 1.6 * i / 999.0;
    for (int k = 0; k < 256; ++k) {
      bool synchronous = w < 0.42 || w > 1.3;
      in.omega.push_back(w);
      in.value.push_back(synchronous ? 0.2 * w : 0.5 * std::sin(0.618 * k * 6.283 + w));
      in.response_class.push_back(synchronous ? whirl::ResponseClass{whirl::ResponseKind::periodic, 1}
                                              : whirl::ResponseClass{w < 0.9 ? whirl::ResponseKind::quasi_periodic
                                                                             : whirl::ResponseKind::chaotic});
    }
  }
  in.onset = 0.42;
  return whirl::bifurcation_figure(in);
}

void BM_Bifurcation256kToPng(benchmark::State& state) {
  whirl::Figure fig = dense_bifurcation();
  for (auto _ : state) benchmark::DoNotOptimize(whirl::render_png(fig, 200));
}
BENCHMARK(BM_Bifurcation256kToPng)->Unit(benchmark::kMillisecond);

void BM_Bifurcation256kToSvg(benchmark::State& state) {
  whirl::Figure fig = dense_bifurcation();
  for (auto _ : state) benchmark::DoNotOptimize(whirl::render_svg(fig));
}
BENCHMARK(BM_Bifurcation256kToSvg)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
