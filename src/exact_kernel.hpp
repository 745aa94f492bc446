// Internal: the exact model's quadrature pieces on SIMD lanes (exact_simd.hpp), one entry
// point per instruction set (batch_<isa>.cpp), chosen by exact.cpp at run time; the
// integrands themselves are in exact_integrand.hpp.
#pragma once

namespace midair::detail {

/// Nodes of the Gauss-Legendre rules (even: they come in pairs +-x): gl_nodes for a piece
/// as long as its distance to the nearest singular point, gl_nodes_short for one at most a
/// quarter of it (exact.cpp). 16 fill two AVX-512 vectors, four AVX2 or eight SSE2 ones
/// exactly; 8 one, two or four.
inline constexpr int gl_nodes = 16, gl_nodes_short = 8;

/// Which integrand, and the flight's constants (exact.cpp, struct Flight; Su0 = sqrt(1 +
/// u0^2), W2 = V0^2 c0^2).
struct ExactPiece {
    enum Which { up, down_phi, down_psi, tail } which = up;
    double V0 = 0, s0 = 0, c0 = 0, u0 = 0, Su0 = 0, p = 0, P1 = 0, W2 = 0;
};

using ExactPieceFn = void (*)(const ExactPiece&, double a, double b, const double* xn, const double* wn, int n, double* out);

void exact_piece_sse2(const ExactPiece&, double a, double b, const double* xn, const double* wn, int n, double* out);
void exact_piece_avx2(const ExactPiece&, double a, double b, const double* xn, const double* wn, int n, double* out);
void exact_piece_avx512(const ExactPiece&, double a, double b, const double* xn, const double* wn, int n, double* out);

}  // namespace midair::detail
