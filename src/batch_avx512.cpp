// The analytic model's SIMD lanes for avx512 (see batch_isa.inc).
#define MIDAIR_SIMD_NS avx512_lanes
#define MIDAIR_SIMD_ARCH avx512f
#define MIDAIR_SIMD_FN analytic_lanes_avx512
#include "batch_isa.inc"
