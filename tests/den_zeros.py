#!/usr/bin/python3
"""The exact model's ascending quadrature (src/exact.cpp) sizes its pieces on the claim that
the integrands' singular points are all on the real axis. They are the zeros of

    Den(theta) = cos^2(theta) P1 - c (sin(theta) + cos^2(theta) atanh(sin(theta)))

(c = k V0^2 cos^2 theta0, P1 = 1 + c f(theta0); V^2 = V0^2 cos^2 theta0 / Den) and the points
theta = +-90 deg. atanh(sin(theta)) is analytic in the open strip |Re theta| < 90 deg (sin is
real there only on the real axis, where |sin| < 1), so the argument principle counts Den's
zeros inside a rectangle of that strip: the winding number of Den along its boundary. This
checks that the count is the number of real zeros (theta*, the one beyond theta0, when it
lies inside), i.e. that Den has no complex zero with |Im theta| < 8, over a grid of launch
angles and p = k V0^2 spanning the library's domain. Prints one line and exits 1 on a
mismatch.
"""
import sys

import numpy as np


def den(th, P1, c):
    s, co = np.sin(th), np.cos(th)
    return co * co * P1 - c * (s + co * co * np.arctanh(s))


def count(th0, p, Y=8.0, n=50_000):
    """(winding number along the rectangle, real zeros inside it, largest phase step)"""
    c0, s0 = np.cos(th0), np.sin(th0)
    c = p * c0 * c0
    P1 = 1 + c * (s0 / (c0 * c0) + np.arctanh(s0))
    # the real zero theta* in (theta0, 90 deg) by bisection, to place the right edge beyond it
    lo, hi = th0, np.pi / 2 * (1 - 1e-15)
    inside = den(hi, P1, c) < 0
    if inside:
        for _ in range(200):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if den(mid, P1, c) > 0 else (lo, mid)
        gap = np.pi / 2 - hi
    a, b = -np.pi / 2 + 1e-2, np.pi / 2 - (min(1e-2, gap / 4) if inside else 1e-2)
    t = np.linspace(0, 1, n, endpoint=False)
    y = Y * np.sinh(8 * (2 * t - 1)) / np.sinh(8)  # the vertical edges: dense near the real axis, where Den turns fast
    edges = [a + (b - a) * t - 1j * Y, b + 1j * y, b - (b - a) * t + 1j * Y, a - 1j * y]
    z = np.concatenate(edges + [edges[0][:1]])
    phase = np.unwrap(np.angle(den(z, P1, c)))
    # a step below 1 rad between samples leaves no doubt about the unwrapped phase
    return (phase[-1] - phase[0]) / (2 * np.pi), int(inside and hi < b), np.max(np.abs(np.diff(phase)))


def main():
    cases = bad = 0
    worst_step = 0.0
    with np.errstate(divide="ignore", invalid="ignore"):
        for deg in [0.1, 1, 5, 15, 30, 45, 60, 75, 85, 89, 89.9, 89.99]:
            for p in [1e-6, 1e-3, 0.05, 0.5, 2, 10, 100, 1e3, 1e4, 1e6]:
                w, real, step = count(np.radians(deg), p)
                cases += 1
                worst_step = max(worst_step, step)
                if round(w) != real or abs(w - round(w)) > 1e-6 or step > 1.0:
                    bad += 1
                    print(f"theta0 {deg} deg, p {p}: winding {w:.6f}, real zeros {real}, phase step {step:.2f}")
    print(f"den_zeros: {cases} launches, {bad} with a complex zero of Den (largest phase step {worst_step:.2f} rad)")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
