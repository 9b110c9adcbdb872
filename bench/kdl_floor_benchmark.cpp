// The floor under a six-axis run (issue 17 point 6): what one call of each
// of KDL's terms costs on the PUMA 560's chain (presets/robots/urdf/
// puma560.urdf), each at a new pose so that no kept answer serves it
// (kdl_chain_arm.hpp keeps the last four). A continuous right-hand side
// needs at least the plant's mass matrix and c(q, dq) and, per iteration of
// a law's torque/speed loop, its model's c; docs/benchmarks.md multiplies
// these by a run's counts.
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>
#include <string>

#include "flextune/kdl_chain_arm.hpp"

namespace {

const flextune::KdlChainArm& puma() {
  static const flextune::KdlChainArm arm = [] {
    std::ifstream in(std::string(FLEXTUNE_PRESETS_DIR) + "/robots/urdf/puma560.urdf");
    std::stringstream text;
    text << in.rdbuf();
    return flextune::KdlChainArm(text.str(), "base", "tool");
  }();
  return arm;
}

/// A pose that differs at every call (a slow walk through the joint space).
flextune::JointVector next_pose(long i) {
  flextune::JointVector q(6);
  for (int j = 0; j < 6; ++j) q(j) = 0.3 * j + 1e-4 * static_cast<double>(i);
  return q;
}

void BM_PumaMassMatrix(benchmark::State& state) {
  long i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(puma().mass_matrix(next_pose(++i)));
}

void BM_PumaBiasTorque(benchmark::State& state) {
  const flextune::JointVector dq = flextune::JointVector::Constant(6, 0.5);
  long i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(puma().bias_torque(next_pose(++i), dq));
}

void BM_PumaExactSpeedJacobian(benchmark::State& state) {
  const flextune::JointVector dq = flextune::JointVector::Constant(6, 0.5);
  long i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(puma().bias_torque_velocity_jacobian(next_pose(++i), dq));
}

BENCHMARK(BM_PumaMassMatrix);
BENCHMARK(BM_PumaBiasTorque);
BENCHMARK(BM_PumaExactSpeedJacobian);

}  // namespace
