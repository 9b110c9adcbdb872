// The floor under any sampled simulation with CVODE: CVODE stopping at every 10 kHz tick
// for 2 s on a trivial linear 6-state ODE (dy/dt = -100 y, analytic
// Jacobian), so that each tick costs exactly one BDF step and no model.
// No sampled run with CVODE can be cheaper than this (the fixed-step RK4 of
// fixed_step_integrator.hpp is not bound by it).
#include <benchmark/benchmark.h>

#include <vector>

#include "flextune/cvode_integrator.hpp"

namespace {

void BM_CvodeStopAtEveryTick10kHz(benchmark::State& state) {
  flextune::OdeSystem system;
  system.size = 6;
  system.rhs = [](double, std::span<const double> y, std::span<double> dydt) {
    for (size_t i = 0; i < 6; ++i) dydt[i] = -100.0 * y[i];
    return 0;
  };
  system.jacobian = [](double, std::span<const double>, std::span<double> jac) {
    for (size_t i = 0; i < 36; ++i) jac[i] = 0;
    for (size_t i = 0; i < 6; ++i) jac[i * 6 + i] = -100.0;
    return 0;
  };
  const std::vector<double> y0(6, 1.0);
  constexpr int kTicks = 20000;  // 2 s at 10 kHz
  long steps = 0;
  for (auto _ : state) {
    flextune::CvodeIntegrator ode(system, y0, 0.0, flextune::CvodeSettings{});
    for (int k = 1; k <= kTicks; ++k) ode.advance(k * 1e-4, k * 1e-4);
    steps = ode.stats().steps;
  }
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["realtime_factor"] =
      benchmark::Counter(2.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CvodeStopAtEveryTick10kHz)->Unit(benchmark::kMillisecond);

}  // namespace
