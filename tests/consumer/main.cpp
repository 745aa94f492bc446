#include <midair/midair.hpp>

#include <cmath>
#include <cstdio>

int main() {
    // Table 1, baseball at 45 deg: the paper prints L = 137.04 m for formula (6)
    midair::Launch l{55, 45, 0.000625, 9.81};
    double L = midair::solve(l, midair::Model::analytic).range;
    std::printf("midair %s: L = %.4f m\n", midair::version, L);
    return std::fabs(L - 137.04) < 0.01 ? 0 : 1;
}
