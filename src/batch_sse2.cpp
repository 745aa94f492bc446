// The analytic model's SIMD lanes (and the exact model's quadrature pieces) for sse2 (see batch_isa.inc).
#define MIDAIR_SIMD_NS sse2_lanes
#define MIDAIR_SIMD_ARCH sse2
#define MIDAIR_SIMD_FN analytic_lanes_sse2
#define MIDAIR_SIMD_EXACT_FN exact_piece_sse2
#include "batch_isa.inc"
