#!/bin/bash
# A/B of the analytic and exact kernels in one process: a git revision's (A) against the
# working tree's (B).
#
#   bash scripts/kernel-ab.sh [REV] [REPETITIONS] [FILTER]
#       REV default HEAD, REPETITIONS default 30, FILTER a Google Benchmark regex (default all)
#
# Copies REV's and the working tree's src/analytic_kernel.hpp, src/exact_integrand.hpp,
# src/simd_math.hpp and src/scalar_math.hpp into a temporary directory, compiles
# bench/kernel_ab.cpp with both (the flags of the library's widest kernel this CPU runs,
# -ffp-contract=off as CMakeLists.txt) and bench/kernel_ab_scalar.cpp (the scalar
# instantiations, without vector flags as analytic.cpp), links the library of build/ for
# the shared constants, runs Google Benchmark with the repetitions randomly interleaved and
# prints, per benchmark, the median ns a launch (or a node) of A and of B, the ratio of the
# medians, and the median and quartiles of the pairs' ratios (a pair: the i-th repetition
# of A and of B, run in the same round, so steadier when the VM drifts within the run).
# Needs a configured build (bash scripts/setup.sh). The other headers
# (analytic_constants.hpp, exact_kernel.hpp) are the working tree's for both: a revision
# whose kernels need other ones than these cannot be compared by this script.
set -euo pipefail
cd "$(dirname "$0")/.."
rev=${1:-HEAD}
reps=${2:-30}
filter=${3:-.}
case "$reps" in '' | *[!0-9]* | 0) echo "kernel-ab.sh: REPETITIONS = $reps: must be a whole number >= 1" >&2; exit 2 ;; esac
git rev-parse --verify --quiet "$rev^{commit}" >/dev/null || { echo "kernel-ab.sh: REV = $rev: not a commit of this repository" >&2; exit 2; }
[ -f build/libmidair.a ] || { echo "kernel-ab.sh: build/libmidair.a missing: run bash scripts/setup.sh first" >&2; exit 2; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/A" "$work/B"
for f in analytic_kernel.hpp exact_integrand.hpp simd_math.hpp scalar_math.hpp; do
    git show "$rev:src/$f" >"$work/A/$f"
    cp "src/$f" "$work/B/$f"
done
sed -i 's/^#pragma once$//' "$work"/A/*.hpp "$work"/B/*.hpp
# the scalar instantiation of each side in namespaces of its own
for s in A B; do
    sed -i "s/scalar_kernel/scalar_kernel_$s/g; s/^namespace midair::detail {/namespace midair::detail::scalar_policy_$s {/" "$work/$s/scalar_math.hpp"
    # before 4b9b63f the scalar policy was the class ScalarMath, not the template ScalarMathOf
    grep -q ScalarMathOf "$work/$s/scalar_math.hpp" ||
        printf 'namespace midair::detail::scalar_policy_%s { template <class> using ScalarMathOf = ScalarMath; }\n' "$s" >>"$work/$s/scalar_math.hpp"
done
# the library's names of older revisions (log1p_integrand became log1p_fast)
sed -i 's/log1p_integrand/log1p_fast/g' "$work"/A/*.hpp

if grep -qw avx512f /proc/cpuinfo; then arch=(-mavx512f)
elif grep -qw avx2 /proc/cpuinfo; then arch=(-mavx2)
else arch=(); fi
mvec=()
if printf '#include <immintrin.h>\nextern "C" __m128d _ZGVbN2v_log1p(__m128d);\nint main(){return (int)_ZGVbN2v_log1p(_mm_set1_pd(0.5))[0];}\n' |
    g++ -x c++ - -o "$work/check" -lmvec 2>/dev/null; then mvec=(-DMIDAIR_HAVE_LIBMVEC -lmvec); fi
echo "kernel-ab: A = $rev, B = the working tree; ${arch[*]:-sse2} ${mvec[0]:-(no libmvec)}; $reps interleaved repetitions"

flags=(-std=c++20 -O3 -DNDEBUG -ffp-contract=off -Wall -Wextra -Wno-uninitialized -Wno-maybe-uninitialized -I"$work" -Isrc -Iinclude -Ibuild/include)
g++ "${flags[@]}" -c bench/kernel_ab_scalar.cpp -o "$work/scalar.o"  # without vector flags, as analytic.cpp
g++ "${flags[@]}" "${arch[@]}" bench/kernel_ab.cpp "$work/scalar.o" -o "$work/kernel-ab" build/libmidair.a -lbenchmark -lpthread "${mvec[@]}"

[ -n "$("$work/kernel-ab" --benchmark_list_tests --benchmark_filter="$filter" 2>/dev/null)" ] || {
    echo "kernel-ab.sh: FILTER = $filter: matches none of the benchmarks ($(tr '\n' ' ' < <("$work/kernel-ab" --benchmark_list_tests)| sed 's/ $//'))" >&2
    exit 2
}
"$work/kernel-ab" --benchmark_repetitions="$reps" --benchmark_enable_random_interleaving=true --benchmark_min_time=0.05 --benchmark_filter="$filter" \
    --benchmark_format=json >"$work/out.json" 2>/dev/null
python3 - "$work/out.json" <<'EOF'
import json, statistics, sys
runs = [r for r in json.load(open(sys.argv[1]))["benchmarks"] if r.get("run_type") == "iteration"]
ns = {}
for r in runs:
    ns.setdefault(r["run_name"], []).append(1e9 / r["items_per_second"])
names = {"analytic_scalar/%s": "analytic, scalar kernel", "analytic/%s/lanes:0": "analytic, mixed lanes", "analytic/%s/lanes:1": "analytic, uniform vectors",
         "analytic/%s/lanes:2": "analytic, sorted sweep", "exact_integrand/%s/down:0": "exact integrand, ascent",
         "exact_integrand/%s/down:1": "exact integrand, descent"}
print(f"{'':28s} {'A ns':>8s} {'B ns':>8s}  B/A (medians)  pairs: median (quartiles)")
for key, label in names.items():
    if key % "A" not in ns: continue  # left out by FILTER
    a, b = ns[key % "A"], ns[key % "B"]
    pairs = sorted(y / x for x, y in zip(a, b))
    q = lambda f: pairs[round(f * (len(pairs) - 1))]
    print(f"{label:28s} {statistics.median(a):8.2f} {statistics.median(b):8.2f}  {statistics.median(b) / statistics.median(a):.3f}          {q(0.5):.3f} ({q(0.25):.3f}-{q(0.75):.3f})")
EOF
