// Internal: the exact model's quadrature pieces on SIMD lanes (exact_simd.hpp), one entry
// point per instruction set (batch_<isa>.cpp), chosen by exact.cpp at run time.
#pragma once

namespace midair::detail {

/// Nodes of the Gauss-Legendre rule of every piece (even: they come in pairs +-x). 16 fill
/// two AVX-512 vectors, four AVX2 or eight SSE2 ones exactly.
inline constexpr int gl_nodes = 16;

/// Which integrand, and the flight's constants (exact.cpp, struct Flight; Su0 = sqrt(1 +
/// u0^2), W2 = V0^2 c0^2).
struct ExactPiece {
    enum Which { up, down_phi, down_psi, tail } which = up;
    double V0 = 0, s0 = 0, c0 = 0, u0 = 0, Su0 = 0, p = 0, P1 = 0, W2 = 0;
};

using ExactPieceFn = void (*)(const ExactPiece&, double a, double b, const double* xn, const double* wn, double* out);

void exact_piece_sse2(const ExactPiece&, double a, double b, const double* xn, const double* wn, double* out);
void exact_piece_avx2(const ExactPiece&, double a, double b, const double* xn, const double* wn, double* out);
void exact_piece_avx512(const ExactPiece&, double a, double b, const double* xn, const double* wn, double* out);

}  // namespace midair::detail
