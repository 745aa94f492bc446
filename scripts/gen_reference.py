#!/usr/bin/python3
"""High-precision reference data for midair's tests (mpmath, Debian python3-mpmath).

Regenerate with:
    /usr/bin/python3 scripts/gen_reference.py analytic > tests/data/analytic_reference.csv
    /usr/bin/python3 scripts/gen_reference.py exact    > tests/data/exact_reference.csv
    /usr/bin/python3 scripts/gen_reference.py optimal  > tests/data/optimal_reference.csv
    /usr/bin/python3 scripts/gen_reference.py chudinov2014 > tests/data/chudinov2014_reference.csv

Two independent references, neither shares code with the C++ library:

* analytic: the paper's formulas (4)-(8) evaluated *exactly as printed* in complex
  arithmetic (mpmath mpc) at 80 significant digits, so that the imaginary square roots b3,
  b4, d2 are taken literally and the cancellations of the printed form (k -> 0) are
  harmless. arccot(w/b)/b is read as arctan(b/w)/b (notes, section 1).
* optimal: the angle maximizing L for the paper's three balls (Table 2) and the nomogram
  example, for both the printed formulas (80 digits) and the exact solution (30 digits),
  as the root of dL/dtheta0 (mpmath's numerical derivative, secant iteration).
* chudinov2014: the formulas of Chudinov (2014) as printed (midair/chudinov2014.hpp), with
  lambda = ln tan(theta0/2 + pi/4), at 80 digits, on the analytic model's launches.
* exact: the exact solution of system (1) from V(theta) (2) and the quadratures (3),
  mpmath tanh-sinh quadrature at 30 digits, the impact angle by a bracketed root solve.

Every input is a double (printed with 17 significant digits), so the C++ code sees
exactly the input that was used here. Angles are in degrees, converted at full precision.
Categories (column `category`): table1, random, small_angle, large_angle, tiny_p, huge_p,
branch_b4 (4 b1 b2 = 1, where b4 switches between real and imaginary), branch_d2
(4 d0 d1 = 1), near88 (theta1 = 89 deg, where beta2 of (7) is 0/0 and has a limit),
k_zero (parabola), vertical, ascent_switch (analytic only: the ascent's root a1 in (0.2,
0.7), around the kernel's series switch), near88_switch (analytic only: theta0 within
0.003-0.3 deg of 88 deg, around the switch of beta2's Taylor series). `height` (exact model from a launch height, its own table):
height, steep, terminal.
"""
import random
import sys

from mpmath import mp, mpf, mpc, pi, sin, cos, tan, cot, log, sqrt, atan, acos, quad, findroot

G = 9.81
COLS = ["range", "apex_x", "max_height", "flight_time", "ascent_time", "impact_angle", "asymptote_x"]


def d(x):
    """Round to the nearest double (as the C++ side will see the input)."""
    return float(x)


# ---------------------------------------------------------------- analytic, as printed
def f_of(th):
    return sin(th) / cos(th) ** 2 + log(tan(th / 2 + pi / 4))


def printed_constants(V0, deg, k):
    """The notation of (4) and (7) exactly as printed: alpha1, alpha2, b1, b2, theta1,
    beta0, beta1, beta2, d0, d1 (real; the roots b3, b4, d2 are taken by the callers)."""
    V0, k = mpf(V0), mpf(k)
    th0 = mpf(deg) * pi / 180
    a1 = 2 * cot(th0) * log(tan(th0 / 2 + pi / 4))
    a2 = 1 / sin(th0) - a1 * cot(th0) / 2
    b1 = (1 + k * V0**2 * sin(th0)) / (a1 * k * V0**2 * cos(th0) ** 2) + tan(th0) / 2
    b2 = a2 / a1
    th1 = th0 / 2 + pi / 4
    t89 = mpf(89) * pi / 180
    be2 = (f_of(t89) - f_of(th1)) / (tan(t89) - tan(th1)) ** 2 - 2 / (cos(th1) * (tan(t89) - tan(th1)))
    be1 = 2 * (1 - be2 * sin(th1)) / cos(th1)
    be0 = be1 * tan(th1) + be2 * tan(th1) ** 2 - f_of(th1)
    d0 = (b1 * a1 - be0) / be1
    d1 = be2 / be1
    return dict(th0=th0, a1=a1, a2=a2, b1=b1, b2=b2, th1=th1, be0=be0, be1=be1, be2=be2, d0=d0, d1=d1)


def analytic_printed(V0, deg, k, g):
    V0, k, g = mpf(V0), mpf(k), mpf(g)
    if k == 0:  # the formulas divide by k; their k -> 0 limit is the parabola (10)
        return parabolic(V0, deg, g)
    c = printed_constants(V0, deg, k)
    th0, a1, a2, b1, b2, th1 = c["th0"], c["a1"], c["a2"], c["b1"], c["b2"], c["th1"]
    be1, d0, d1 = c["be1"], c["d0"], c["d1"]
    b3 = sqrt(mpc(-1 - 4 * b1 * b2))
    b4 = sqrt(mpc(-1 + 4 * b1 * b2))
    lam1 = sqrt(1 - tan(th0) / b1 * (1 + b2 * tan(th0)))
    xa = 2 / (g * k * a1 * b3) * mp.atan(b3 / (2 * b1 * cot(th0) - 1))
    H = -log(lam1) / (g * k * a2) - xa / (2 * b2)
    ta = 1 / (g * sqrt(k * a2)) * acos((1 + 2 * b2 * tan(th0) + 4 * b1 * b2 * lam1) / (1 + 4 * b1 * b2))
    x1 = xa + 2 / (g * k * a1 * b4) * mp.atan(b4 / (1 + 2 * b1 * cot(th1)))
    y1 = H + (x1 - xa) / (2 * b2) - 1 / (2 * g * k * a2) * log(abs((b1 + tan(th1) + b2 * tan(th1) ** 2) / b1))
    lam2 = xa / x1
    lam3 = H / y1
    L = x1 * (1 + (lam2 - 1) ** 2 / (lam3 - 1))
    d2 = sqrt(mpc(4 * d0 * d1 - 1))
    xas = x1 + 2 / (g * k * be1 * d2) * mp.atan(d2 / (1 + 2 * d1 * tan(th1)))
    T = 2 * sqrt(2 * H / g)
    thd = -mp.atan(H * L / (L - xa) ** 2)
    out = [L, xa, H, T, ta, thd * 180 / pi, xas]
    if deg == 90:  # cos(pi/2) is ~1e-80 here, not 0: the lengths' limit is exactly 0
        out = [mpf(0), mpf(0), H, T, ta, thd * 180 / pi, mpf(0)]
    res = []
    for v in out:
        v = mpc(v)
        assert abs(v.imag) <= mpf(10) ** (-mp.dps + 15) * (1 + abs(v.real)), (V0, deg, k, v)
        res.append(v.real)
    return res


def chudinov2014(V0, deg, k, g):
    """Chudinov (2014), as printed: H, T, V_a, L, t_a, x_a, theta_d; no asymptote."""
    V0, k, g = mpf(V0), mpf(k), mpf(g)
    th = mpf(deg) * pi / 180
    p = k * V0**2
    H = V0**2 * sin(th) ** 2 / (g * (2 + p * sin(th)))
    T = 2 * sqrt(2 * H / g)
    Va = V0 * cos(th) / sqrt(1 + p * (sin(th) + cos(th) ** 2 * log(tan(th / 2 + pi / 4))))
    L = Va * T
    ta = (T - k * H * Va) / 2
    xa = sqrt(L * H * cot(th))
    thd = -atan(L * H / (L - xa) ** 2) * 180 / pi
    return [L, xa, H, T, ta, thd, None]


def parabolic(V0, deg, g):
    th0 = mpf(deg) * pi / 180
    H = V0**2 * sin(th0) ** 2 / (2 * g)
    L = V0**2 * sin(2 * th0) / g
    T = 2 * V0 * sin(th0) / g
    if deg == 90:
        L = mpf(0)
    return [L, L / 2, H, T, T / 2, -mpf(deg), None]


def b4sq_and_d2sq(V0, deg, k, g):
    """4 b1 b2 - 1 and 4 d0 d1 - 1 as printed (for locating the branch switches)."""
    c = printed_constants(V0, deg, k)
    return 4 * c["b1"] * c["b2"] - 1, 4 * c["d0"] * c["d1"] - 1


# ---------------------------------------------------------------- exact, by quadrature
def exact(V0, deg, k, g, h0=0):
    """The exact model's seven characteristics by quadrature of (3); h0 > 0 a launch height
    (then the impact solves y = -h0, and max_height is the apex above the landing level)."""
    V0, k, g, h0 = mpf(V0), mpf(k), mpf(g), mpf(h0)
    if k == 0:
        return parabolic(V0, deg, g)
    if deg == 90:  # vertical throw, closed forms (notes, section 3)
        p = k * V0**2
        ta = atan(sqrt(p)) / (g * sqrt(k))
        H = log(1 + p) / (2 * g * k)
        td = mp.asinh(sqrt(p)) / (g * sqrt(k))
        return [mpf(0), mpf(0), H, ta + td, ta, mpf(-90), mpf(0)]
    th0 = mpf(deg) * pi / 180
    c0 = cos(th0)
    c = k * V0**2 * c0**2
    f0 = f_of(th0)

    def V2(th):
        return V0**2 * c0**2 / (cos(th) ** 2 * (1 + c * (f0 - f_of(th))))

    def V(th):
        return sqrt(V2(th))

    # points that resolve the boundary layer near theta0 when p = k V0^2 is large
    ups = [mpf(0)] + [th0 * (1 - mpf(10) ** (-j)) for j in range(1, 12)] + [th0]

    def Q(fn, pts):
        return quad(fn, pts)

    xa = Q(lambda th: V2(th), ups) / g
    H = Q(lambda th: V2(th) * tan(th), ups) / g
    ta = Q(lambda th: V(th) / cos(th), ups) / g

    def desc_pts(th):  # th and, from a height, points toward it for the layer near -90 deg
        if h0 == 0:
            return [th, 0]
        near = [th + mpf(10) ** (-j) for j in range(12, 0, -1) if th + mpf(10) ** (-j) < th / 2]
        return [th] + near + [th / 2, 0]

    def ydesc(th):  # y at angle th < 0
        return H + h0 - quad(lambda s: -V2(s) * tan(s), desc_pts(th)) / g

    lo, hi = -pi / 2 + mpf(10) ** -12, mpf(0)
    # bisection to a small bracket, then a secant polish
    for _ in range(60):
        mid = (lo + hi) / 2
        if ydesc(mid) > 0:
            hi = mid
        else:
            lo = mid
    # the bisection has fixed 18 digits; the secant-type polish takes it to the working
    # precision (verify=False: its own stopping test is stricter than needed here)
    thd = findroot(ydesc, (lo, hi), solver="anderson", tol=mpf(10) ** (-2 * mp.dps + 10), verify=False)
    L = xa + quad(lambda s: V2(s), desc_pts(thd)) / g
    T = ta + quad(lambda s: V(s) / cos(s), desc_pts(thd)) / g
    xas = xa + quad(lambda s: V2(s), [-pi / 2] + desc_pts(thd)) / g
    return [L, xa, H + h0, T, ta, thd * 180 / pi, xas]


def bisect(fn, lo, hi, n=200):
    flo = fn(lo)
    assert flo * fn(hi) < 0
    for _ in range(n):
        mid = (lo + hi) / 2
        fm = fn(mid)
        if (fm < 0) == (flo < 0):
            lo, flo = mid, fm
        else:
            hi = mid
    return (lo + hi) / 2


# ---------------------------------------------------------------- cases
def ascent_a1(V0, deg, k):
    """The larger root a1 of the ascent's quadratic: b1 - u - b2 u^2 with u = tan(theta0) t is
    b1 (1 - a1 t)(1 + a2 t) (the notation of src/analytic_kernel.hpp), from the printed
    constants; it selects launches, the reference values do not use it."""
    c = printed_constants(V0, deg, k)
    u0 = tan(c["th0"])
    E1, E2 = u0 / c["b1"], u0**2 * c["b2"] / c["b1"]
    return (E1 + sqrt(E1**2 + 4 * E2)) / 2


def cases(kind):
    rnd = random.Random(20261214)
    out = []
    # baseball, shuttlecock, tennis with the paper's printed k (its Table 1 uses these)
    paper = [(55.0, 0.000625), (80.0, 0.022), (70.0, 0.002)]
    for V0, k in paper:
        for a in (20.0, 45.0, 70.0):
            out.append(("table1", V0, a, k))
    out.append(("tiny_p", 80.0, 45.0, 1e-13))  # the paper's own k -> 0 check
    n_random = 120 if kind == "analytic" else 40
    for _ in range(n_random):
        a = rnd.uniform(0.5, 89.5)
        p = 10 ** rnd.uniform(-4, 3)
        V0 = 10 ** rnd.uniform(0, 2.5)
        out.append(("random", V0, a, p / V0**2))
    for a in (1e-4, 0.01, 0.1, 1.0, 3.0):
        for p in (1e-6, 1e-2, 1.0, 30.0, 1e3):
            out.append(("small_angle", 50.0, a, p / 2500))
    for a in (85.0, 87.0, 89.0, 89.9, 89.999, 89.99999):
        for p in (1e-6, 1e-2, 1.0, 30.0, 1e3):
            out.append(("large_angle", 50.0, a, p / 2500))
    for a in (5.0, 30.0, 60.0, 89.0):
        for p in (1e-16, 1e-13, 1e-10, 1e-8, 1e-6):
            out.append(("tiny_p", 30.0, a, p / 900))
    for a in (5.0, 30.0, 60.0, 85.0):
        for p in (1e4, 1e5, 1e6) if kind == "analytic" else (1e4, 1e5):
            out.append(("huge_p", 100.0, a, p / 1e4))
    if kind == "analytic":
        for a in (88.0 - 1e-3, 88.0 - 1e-6, 88.0 + 1e-6, 88.0 + 1e-3, 87.9, 88.1):
            for p in (1e-3, 1.0, 30.0):
                out.append(("near88", 40.0, a, p / 1600))
        # where 4 b1 b2 = 1 (b4 = 0): solve for the angle at given p, then step off it
        for p in (0.3, 1.0, 3.0, 10.0, 100.0):
            k = p / 2500
            a0 = bisect(lambda a: b4sq_and_d2sq(50, a, k, G)[0], mpf(1), mpf(85))
            for da in (-1e-3, -1e-7, 0.0, 1e-7, 1e-3):
                out.append(("branch_b4", 50.0, d(a0 + da), k))
        for a in (1.0, 5.0, 20.0, 45.0, 70.0, 85.0):
            # 4 d0 d1 - 1 as a function of p: find its zero if there is one on the sweep
            ps = [10 ** (e / 4) for e in range(-24, 25)]
            vals = [b4sq_and_d2sq(50, a, p / 2500, G)[1] for p in ps]
            for i in range(len(ps) - 1):
                if vals[i] * vals[i + 1] < 0:
                    p0 = bisect(lambda p: b4sq_and_d2sq(50, a, p / 2500, G)[1], mpf(ps[i]), mpf(ps[i + 1]))
                    for r in (1 - 1e-3, 1 - 1e-7, 1.0, 1 + 1e-7, 1 + 1e-3):
                        out.append(("branch_d2", 50.0, a, d(p0 * r / 2500)))
    # wide: the whole domain at random (V0 1e-2..1e6 m/s, p = k V0^2 1e-12..1e8, angles
    # uniform or log-close to 0 and 90 deg, g 0.1..30), with g drawn too
    n_wide = 600 if kind == "analytic" else 40
    for i in range(n_wide):
        V0 = 10 ** rnd.uniform(-2, 6)
        p = 10 ** rnd.uniform(-12, 8) if kind == "analytic" else 10 ** rnd.uniform(-8, 5)
        r = rnd.random()
        a = rnd.uniform(0.001, 90) if r < 0.6 else (10 ** rnd.uniform(-6, 0.5) if r < 0.8 else 90 - 10 ** rnd.uniform(-6, 0.5))
        out.append(("wide", V0, a, p / V0**2, rnd.uniform(0.1, 30)))
    for a in (10.0, 45.0, 90.0):
        out.append(("k_zero", 30.0, a, 0.0))
    for p in (1e-6, 1e-2, 1.0, 30.0, 1e3):
        out.append(("vertical", 50.0, 90.0, p / 2500))
    if kind == "analytic":
        # ascent_switch: launches whose ascent root a1 lies in (0.2, 0.7), around the kernel's
        # switch between the series for G[a1, -a2] and its closed form, which cancels by about
        # 2/(a1 + a2) (the switch at 0.25 gave up to 25 eps in H; at 0.5 it gives <= 8.3).
        # A generator of their own, so that the cases above are unchanged.
        rs = random.Random(20261216)
        n = 0
        while n < 120:
            V0, p = 10 ** rs.uniform(-2, 4), 10 ** rs.uniform(-3, 4)
            a = 10 ** rs.uniform(-6, 1.95) if rs.random() < 0.5 else rs.uniform(0.01, 89.9)
            V0, a, k = d(V0), d(a), d(p / V0**2)
            if 0.2 < ascent_a1(V0, a, k) < 0.7:
                out.append(("ascent_switch", V0, a, k))
                n += 1
        # near88_switch: theta0 within 0.003-0.3 deg of 88 deg, where Delta = tan 89 deg -
        # tan theta1 is ~0.09-9 on either side: around the kernel's switch (|Delta| = 4) between
        # the Taylor series of beta2's divided difference and its direct form, which cancels
        # twice (the former switch at 1/2 gave x_as 11 eps just beyond it). Their own generator.
        rn = random.Random(20261217)
        for _ in range(60):
            V0, p = 10 ** rn.uniform(-1, 3), 10 ** rn.uniform(-12, 3)
            a = 88 + (1 if rn.random() < 0.5 else -1) * 10 ** rn.uniform(-2.5, -0.5)
            V0, a = d(V0), d(a)
            out.append(("near88_switch", V0, a, d(p / V0**2)))
    return [(c[0], d(c[1]), d(c[2]), d(c[3]), d(c[4]) if len(c) > 4 else G) for c in out]


def optimal_cases():
    # Table 2's balls at the paper's speeds and the nomogram example V0 = 55, k = 0.0015
    return [("baseball", 55.0, 0.000625), ("tennis", 70.0, 0.002), ("shuttlecock", 80.0, 0.022), ("nomogram_A", 55.0, 0.0015)]


def optimal_main():
    print("# midair optimal-angle reference: generated by `/usr/bin/python3 scripts/gen_reference.py optimal`")
    print("# root of dL/dtheta0 (mpmath diff + secant); analytic at 50 digits, exact at 25; g = 9.81")
    print("case,v0,k,model,angle,range")
    for name, V0, k in optimal_cases():
        for model in ("analytic", "exact"):
            mp.dps = 50 if model == "analytic" else 25
            fn = (lambda a: analytic_printed(V0, a, k, G)[0]) if model == "analytic" else (lambda a: exact(V0, a, k, G)[0])
            # a coarse golden-section search brackets the maximum, the secant polishes it
            lo, hi = mpf(5), mpf(60)
            gr = (sqrt(5) - 1) / 2
            for _ in range(25):
                m1, m2 = hi - gr * (hi - lo), lo + gr * (hi - lo)
                if fn(m1) > fn(m2):
                    hi = m2
                else:
                    lo = m1
            dfn = lambda a: mp.diff(fn, a)
            a_opt = findroot(dfn, ((lo + hi) / 2 - mpf("0.01"), (lo + hi) / 2 + mpf("0.01")), solver="secant", tol=mpf(10) ** (-2 * mp.dps + 20))
            print(f"{name},{V0!r},{k!r},{model},{mp.nstr(a_opt, 20)},{mp.nstr(fn(a_opt), 20)}", flush=True)


def height_cases():
    # the paper's balls from a height; steep impacts under heavy drag from a height (the
    # analytic guess, which knows no height, puts them below 45 deg); slow balls whose
    # descent ends falling at terminal speed, with the impact 1e-5, 1e-7, 1e-9 rad from the
    # vertical (the exact model finishes below 1e-8 rad by the vertical fall's closed forms;
    # the heights were chosen so with the library, the values here are mpmath's own)
    out = [("height", V0, a, k, h) for V0, k in ((55.0, 0.000625), (80.0, 0.022)) for a in (20.0, 45.0, 70.0) for h in (1.0, 10.0, 100.0)]
    out += [("steep", 91.082652812684728, 0.50074466550030161, 0.11238656991318309, 7.7738974720165732),
            ("steep", 101.64430803037175, 0.063935981579672382, 0.020338020928383053, 40.054311540487717),
            ("steep", 170.30132115936883, 1.6828660422908379, 0.089722204788492688, 9.9700753039009058),
            ("steep", 14.489358476420554, 0.010278434976195894, 0.49756381542264261, 1.7606668863177706)]
    out += [("terminal", 5.0, 30.0, 0.5, h) for h in TERMINAL_HEIGHTS_5]
    out += [("terminal", 20.0, 60.0, 0.05, h) for h in TERMINAL_HEIGHTS_20]
    return out


# heights at which midair's exact model puts the impact 1e-5, 1e-7, 1e-9 rad from the vertical
TERMINAL_HEIGHTS_5 = [2.1389, 3.0778, 4.0167]
TERMINAL_HEIGHTS_20 = [18.9668, 28.3555, 37.7442]


def height_main():
    mp.dps = 30
    print("# midair exact reference from a launch height: generated by `/usr/bin/python3 scripts/gen_reference.py height`")
    print("# mpmath 30 digits; angles in degrees; height in m above the landing level; max_height from the landing level")
    print("category,v0,angle,k,g,height," + ",".join(COLS))
    for cat, V0, a, k, h in height_cases():
        vals = exact(V0, a, k, G, h)
        print(f"{cat},{V0!r},{a!r},{k!r},{G!r},{h!r}," + ",".join(mp.nstr(v, 25) for v in vals), flush=True)


def main():
    kind = sys.argv[1] if len(sys.argv) > 1 else "analytic"
    if kind == "optimal":
        return optimal_main()
    if kind == "height":
        return height_main()
    mp.dps = 30 if kind == "exact" else 80
    fn = {"analytic": analytic_printed, "chudinov2014": chudinov2014, "exact": exact}[kind]
    print(f"# midair {kind} reference: generated by `/usr/bin/python3 scripts/gen_reference.py {kind}`")
    print(f"# mpmath {mp.dps} digits; angles in degrees; empty asymptote_x = none (k = 0)")
    print("category,v0,angle,k,g," + ",".join(COLS))
    for cat, V0, a, k, g in cases("analytic" if kind == "chudinov2014" else kind):
        if kind == "chudinov2014" and a == 90.0:
            continue  # the vertical throw: L = x_a = 0, theta_d = -90 by its limit (tested in C++)
        if kind == "chudinov2014" and cat in ("ascent_switch", "near88_switch"):
            continue  # they probe switches of midair's analytic kernel, not the 2014 formulas
        vals = fn(V0, a, k, g)
        cells = [mp.nstr(v, 25) if v is not None else "" for v in vals]
        print(f"{cat},{V0!r},{a!r},{k!r},{g!r}," + ",".join(cells), flush=True)


if __name__ == "__main__":
    main()
