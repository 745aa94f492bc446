// The analytic model's SIMD lanes (and the exact model's quadrature pieces) for avx512 (see batch_isa.inc).
#define MIDAIR_SIMD_NS avx512_lanes
#define MIDAIR_SIMD_ARCH avx512f
#define MIDAIR_SIMD_FN analytic_lanes_avx512
#define MIDAIR_SIMD_EXACT_FN exact_piece_avx512
#include "batch_isa.inc"
