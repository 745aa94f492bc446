// The analytic model's SIMD lanes (and the exact model's quadrature pieces) for avx2 (see batch_isa.inc).
#define MIDAIR_SIMD_NS avx2_lanes
#define MIDAIR_SIMD_ARCH avx2
#define MIDAIR_SIMD_FN analytic_lanes_avx2
#define MIDAIR_SIMD_EXACT_FN exact_piece_avx2
#include "batch_isa.inc"
