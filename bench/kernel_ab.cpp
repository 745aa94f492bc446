// kernel-ab: two versions of the SIMD kernels side by side in one process (Google
// Benchmark, repetitions randomly interleaved), so that a change of a few per cent can be
// told from this VM's drift, which moves a run's absolute times by up to 30 % and even two
// identical binaries' by 10 % (docs/performance.md). Built and run by scripts/kernel-ab.sh,
// which puts one revision's src/analytic_kernel.hpp, src/exact_integrand.hpp and
// src/simd_math.hpp in A/ and the working tree's in B/ (the #pragma once lines removed, so
// that identical copies are still read twice), each compiled into a namespace of its own.
// The scalar instantiations are timed by kernel_ab_scalar.cpp, compiled without this file's
// vector flags, as the library's analytic.cpp is.
//
// Inputs: the benchmarks' launches (bench/bench_launches.hpp, 27: three balls, 5-85 deg), as
//  * mixed:   4096 lanes cycling through the 27, so neighbouring lanes differ (as
//             BM_analytic_batch);
//  * uniform: each vector of lanes one launch (the same work without divergent branches);
//  * sweep:   one ball (50 m/s, k = 0.005) at 4096 angles 1-89 deg in order (coherent).
// The exact model's integrands are timed on 64 nodes across each launch's ascent [0, theta0]
// and descent [0, 60 deg].
#include <benchmark/benchmark.h>

#include <xsimd/xsimd.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include "analytic_constants.hpp"
#include "bench_launches.hpp"
#include "exact_kernel.hpp"

#define MIDAIR_SIMD_NS ab_a
#include "A/simd_math.hpp"
#include "A/analytic_kernel.hpp"
#include "A/exact_integrand.hpp"
#undef MIDAIR_SIMD_NS
#define MIDAIR_SIMD_NS ab_b
#include "B/simd_math.hpp"
#include "B/analytic_kernel.hpp"
#include "B/exact_integrand.hpp"
#undef MIDAIR_SIMD_NS

namespace {

using namespace midair::detail;
using B = xsimd::batch<double>;  // the widest instruction set this file is compiled for
constexpr std::size_t lanes = 4096;

struct Lanes {
    std::vector<double> v0, deg, k;
};

Lanes lanes_of(int kind) {
    Lanes base, r;
    for (const midair::Launch& l : midair::bench::launches()) base.v0.push_back(l.v0), base.deg.push_back(l.angle_deg), base.k.push_back(l.k);
    for (std::size_t i = 0; i < lanes; ++i) {
        if (kind == 2) {
            r.v0.push_back(50), r.deg.push_back(1 + 88.0 * double(i) / lanes), r.k.push_back(0.005);
            continue;
        }
        const std::size_t j = (kind == 0 ? i : i / B::size) % base.v0.size();
        r.v0.push_back(base.v0[j]), r.deg.push_back(base.deg[j]), r.k.push_back(base.k[j]);
    }
    return r;
}

template <class Kernel>
void analytic(benchmark::State& state) {
    const Lanes L = lanes_of(int(state.range(0)));
    const Tan89& t89 = tan89_constants();
    constexpr double rad = std::numbers::pi / 180;
    for (auto _ : state) {
        B acc(0.0);
        for (std::size_t i = 0; i < lanes; i += B::size) {
            const B D = B::load_unaligned(&L.deg[i]);
            const auto low = D <= B(45.0);  // sin, cos as analytic_simd.hpp
            const auto sc = xsimd::sincos(xsimd::select(low, D, 90 - D) * rad);
            B out[7];
            Kernel::solve(B::load_unaligned(&L.v0[i]), xsimd::select(low, sc.first, sc.second), xsimd::select(low, sc.second, sc.first),
                          B::load_unaligned(&L.k[i]), 9.81, t89, out);
            for (const B& o : out) acc += o;
        }
        benchmark::DoNotOptimize(acc);
    }
    state.SetItemsProcessed(state.iterations() * lanes);
}

template <class Integrand>
void exact(benchmark::State& state) {
    const bool up = state.range(0) == 0;
    std::vector<ExactPiece> P;
    std::vector<double> span;
    for (const midair::Launch& l : midair::bench::launches()) {
        const double V0 = l.v0, th = l.angle_deg * std::numbers::pi / 180, s0 = std::sin(th), c0 = std::cos(th);
        const double p = l.k * V0 * V0, u0 = s0 / c0, A = c0 * c0 * std::atanh(s0);
        P.push_back({up ? ExactPiece::up : ExactPiece::down_phi, V0, s0, c0, u0, std::sqrt(1 + u0 * u0), p, 1 + p * (s0 + A), V0 * V0 * c0 * c0});
        span.push_back(up ? th : std::numbers::pi / 3);
    }
    constexpr int nodes = 64;
    for (auto _ : state) {
        B acc(0.0);
        for (std::size_t j = 0; j < P.size(); ++j)
            for (int n = 0; n < nodes; n += int(B::size)) {
                alignas(64) double t[B::size];
                for (std::size_t l = 0; l < B::size; ++l) t[l] = span[j] * (double(n + l) + 0.5) / nodes;
                B fx, fy, ft;
                Integrand::eval(P[j], B::load_aligned(t), fx, fy, ft);
                acc += fx + fy + ft;
            }
        benchmark::DoNotOptimize(acc);
    }
    state.SetItemsProcessed(state.iterations() * P.size() * nodes);
}

using KA = ab_a::AnalyticKernel<B, ab_a::SimdMath<B>>;
using KB = ab_b::AnalyticKernel<B, ab_b::SimdMath<B>>;
using FA = ab_a::ExactIntegrand<B, ab_a::SimdMath<B>>;
using FB = ab_b::ExactIntegrand<B, ab_b::SimdMath<B>>;

}  // namespace

BENCHMARK(analytic<KA>)->Name("analytic/A")->ArgName("lanes")->Arg(0)->Arg(1)->Arg(2);
BENCHMARK(analytic<KB>)->Name("analytic/B")->ArgName("lanes")->Arg(0)->Arg(1)->Arg(2);
BENCHMARK(exact<FA>)->Name("exact_integrand/A")->ArgName("down")->Arg(0)->Arg(1);
BENCHMARK(exact<FB>)->Name("exact_integrand/B")->ArgName("down")->Arg(0)->Arg(1);
BENCHMARK_MAIN();
