// kernel-ab's scalar part: the analytic kernel's scalar instantiation (analytic.cpp's:
// double with src/scalar_math.hpp's policy) of revision A and of the working tree (B),
// launch by launch over the benchmarks' 27 launches cycled through 4096 (as
// BM_analytic_scalar). Compiled without the vector flags of kernel_ab.cpp, as the library's
// scalar code is; scripts/kernel-ab.sh puts each side's scalar_math.hpp in namespaces of
// its own (scalar_kernel_A/B, scalar_policy_A/B).
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "analytic_constants.hpp"
#include "bench_launches.hpp"

#include "A/scalar_math.hpp"
#undef MIDAIR_SIMD_NS
#include "B/scalar_math.hpp"
#undef MIDAIR_SIMD_NS

namespace {

using namespace midair::detail;

template <class Kernel>
void analytic_scalar(benchmark::State& state) {
    constexpr std::size_t n = 4096;
    constexpr double rad = std::numbers::pi / 180;
    const auto& base = midair::bench::launches();
    std::vector<double> v0(n), s0(n), c0(n), k(n);
    for (std::size_t i = 0; i < n; ++i) {
        const midair::Launch& l = base[i % base.size()];
        v0[i] = l.v0, k[i] = l.k, s0[i] = std::sin(l.angle_deg * rad), c0[i] = std::cos(l.angle_deg * rad);
    }
    const Tan89& t89 = tan89_constants();
    for (auto _ : state) {
        double acc = 0;
        for (std::size_t i = 0; i < n; ++i) {
            double out[7];
            Kernel::solve(v0[i], s0[i], c0[i], k[i], 9.81, t89, out);
            for (double o : out) acc += o;
        }
        benchmark::DoNotOptimize(acc);
    }
    state.SetItemsProcessed(state.iterations() * n);
}

using SA = scalar_kernel_A::AnalyticKernel<double, scalar_policy_A::ScalarMathOf<double>>;
using SB = scalar_kernel_B::AnalyticKernel<double, scalar_policy_B::ScalarMathOf<double>>;

}  // namespace

BENCHMARK(analytic_scalar<SA>)->Name("analytic_scalar/A");
BENCHMARK(analytic_scalar<SB>)->Name("analytic_scalar/B");
