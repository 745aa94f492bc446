// simd-functions: the per-function choice of src/simd_math.hpp measured. For each function
// the kernels call on lanes, xsimd 8.1 against glibc's libmvec on 8 AVX-512 lanes: time per
// vector (median of 15 passes over 4096 vectors) and the worst error in ulps against
// long double libm (64-bit significand: its own error is below 1/1000 ulp of a double)
// over 2^20 inputs spread over the range the kernels use. docs/performance.md has a run.
//   build/simd-functions
#include <xsimd/xsimd.hpp>

#include <immintrin.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

extern "C" {
__m512d _ZGVeN8v_log1p(__m512d);
__m512d _ZGVeN8v_atan(__m512d);
__m512d _ZGVeN8v_atanh(__m512d);
__m512d _ZGVeN8v_asinh(__m512d);
__m512d _ZGVeN8vv_atan2(__m512d, __m512d);
}

namespace {

using B = xsimd::batch<double, xsimd::avx512f>;

double ulps(double got, long double want) {
    const double w = static_cast<double>(want);
    const double ulp = std::nextafter(std::fabs(w), INFINITY) - std::fabs(w);
    return static_cast<double>(std::fabs(static_cast<long double>(got) - want) / ulp);
}

template <class F, class R>
void measure(const char* name, const char* source, const std::vector<double>& x, const std::vector<double>& y, F f, R ref) {
    const std::size_t n = x.size();
    std::vector<double> out(n);
    std::vector<double> times;
    for (int pass = 0; pass < 15; ++pass) {
        const auto t0 = std::chrono::steady_clock::now();
        for (std::size_t i = 0; i < 4096 * 8; i += 8) f(B::load_unaligned(&x[i]), B::load_unaligned(&y[i])).store_unaligned(&out[i]);
        times.push_back(std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() / 4096);
    }
    std::nth_element(times.begin(), times.begin() + 7, times.end());
    for (std::size_t i = 0; i < n; i += 8) f(B::load_unaligned(&x[i]), B::load_unaligned(&y[i])).store_unaligned(&out[i]);
    double worst = 0;
    for (std::size_t i = 0; i < n; ++i) worst = std::max(worst, ulps(out[i], ref(x[i], y[i])));
    std::printf("| %s | %s | %.1f | %.2f |\n", name, source, times[7], worst);
}

}  // namespace

int main() {
    if (!xsimd::available_architectures().avx512f) {
        std::puts("simd-functions: this CPU has no AVX-512F; nothing measured");
        return 0;
    }
    const std::size_t n = 1 << 20;
    std::mt19937_64 rng(1);
    auto logu = [&](double lo, double hi) {  // log-uniform in [lo, hi]
        std::uniform_real_distribution<double> u(std::log(lo), std::log(hi));
        return std::exp(u(rng));
    };
    std::vector<double> a(n), b(n), t(n), h(n), y1(n), y2(n);
    for (std::size_t i = 0; i < n; ++i) {
        a[i] = logu(1e-4, 1e8);        // log1p: p (s0 + A), a2, E1d + E2d, ... (positive)
        b[i] = logu(1e-3, 1e4);        // atan: sqrt(m), m >= 1/16 up to large p
        t[i] = logu(0.25, 0.999999);   // atanh: sqrt(-m), 1/16 <= -m < 1/2
        h[i] = logu(1e-3, 1e3);        // asinh: the exact integrand's (v - u) sigma
        y1[i] = logu(1e-6, 1e6), y2[i] = logu(1e-6, 1e6);  // atan2: H L and c0 (L - x_a)^2
    }
    std::puts("| function | source | ns per vector of 8 | worst ulp |\n|---|---|---:|---:|");
    measure("log1p", "xsimd", a, a, [](B x, B) { return xsimd::log1p(x); }, [](double x, double) { return log1pl(x); });
    measure("log1p", "libmvec", a, a, [](B x, B) { return B(_ZGVeN8v_log1p(x)); }, [](double x, double) { return log1pl(x); });
    measure("atan", "xsimd", b, b, [](B x, B) { return xsimd::atan(x); }, [](double x, double) { return atanl(x); });
    measure("atan", "libmvec", b, b, [](B x, B) { return B(_ZGVeN8v_atan(x)); }, [](double x, double) { return atanl(x); });
    measure("atanh", "xsimd", t, t, [](B x, B) { return xsimd::atanh(x); }, [](double x, double) { return atanhl(x); });
    measure("atanh", "libmvec", t, t, [](B x, B) { return B(_ZGVeN8v_atanh(x)); }, [](double x, double) { return atanhl(x); });
    measure("asinh", "xsimd", h, h, [](B x, B) { return xsimd::asinh(x); }, [](double x, double) { return asinhl(x); });
    measure("asinh", "libmvec", h, h, [](B x, B) { return B(_ZGVeN8v_asinh(x)); }, [](double x, double) { return asinhl(x); });
    measure("asinh as log1p(z + z^2/(1 + sqrt(1 + z^2)))", "xsimd log1p", h, h,
            [](B z, B) { return xsimd::log1p(z + z * z / (1 + xsimd::sqrt(1 + z * z))); }, [](double x, double) { return asinhl(x); });
    measure("asinh as log1p(z + z^2/(1 + sqrt(1 + z^2)))", "libmvec log1p", h, h,
            [](B z, B) { return B(_ZGVeN8v_log1p(z + z * z / (1 + xsimd::sqrt(1 + z * z)))); }, [](double x, double) { return asinhl(x); });
    measure("atan2", "xsimd", y1, y2, [](B u, B v) { return xsimd::atan2(u, v); }, [](double u, double v) { return atan2l(u, v); });
    measure("atan2", "libmvec", y1, y2, [](B u, B v) { return B(_ZGVeN8vv_atan2(u, v)); }, [](double u, double v) { return atan2l(u, v); });
    return 0;
}
