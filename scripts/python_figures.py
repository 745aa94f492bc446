#!/usr/bin/python3
"""The figures of docs/python.md, from the Python package (PYTHONPATH=build/python):
trajectories against the parabola, a sweep as an image, a fit with error bars.
    PYTHONPATH=build/python /usr/bin/python3 scripts/python_figures.py docs/figures"""
import sys
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import midair  # noqa: E402

out = Path(sys.argv[1] if len(sys.argv) > 1 else "docs/figures")
out.mkdir(parents=True, exist_ok=True)

# 1. a tennis ball at 70 m/s, 45 deg: formula (5), the exact solution, no drag
fig, ax = plt.subplots(figsize=(7, 3.5))
a = midair.trajectory(70, 45, ball="tennis")
e = midair.trajectory(70, 45, ball="tennis", model="exact")
p = midair.trajectory(70, 45, k=0, model="parabolic")
ax.plot(p.x, p.y, ":", color="gray", label="no drag (parabola)")
ax.plot(e.x, e.y, "-", lw=3, alpha=0.4, label="exact")
ax.plot(a.x, a.y, "-", label="analytic, formula (5)")
ax.set(xlabel="x, m", ylabel="y, m", ylim=(0, None), title="tennis ball, V0 = 70 m/s, 45 deg")
ax.legend()
fig.tight_layout()
fig.savefig(out / "python_trajectory.png", dpi=110)

# 2. range over angle and drag (Figure 5's surface) as an image
ds = midair.sweep(40, (1, 89, 177), (0, 0.01, 201))
fig, ax = plt.subplots(figsize=(7, 3.5))
im = ax.pcolormesh(ds.k, ds.angle, ds.range[0], shading="auto")
fig.colorbar(im, label="range L, m")
ax.set(xlabel="k, s^2/m^2", ylabel="launch angle, deg", title="L(theta0, k) at V0 = 40 m/s (analytic)")
fig.tight_layout()
fig.savefig(out / "python_sweep.png", dpi=110)

# 3. a filmed throw: the exact flight with 2 cm of noise, fitted
tr = midair.trajectory(25, 38, k=0.004, model="exact", points=30)
rng = np.random.default_rng(11)
t, x, y = tr.t[1:-1], tr.x[1:-1] + rng.normal(0, 0.02, 28), tr.y[1:-1] + rng.normal(0, 0.02, 28)
f = midair.fit(t, x, y)
best = midair.trajectory(f["v0"][0], f["angle"][0], k=f["k"][0], model="exact")
fig, ax = plt.subplots(figsize=(7, 3.5))
ax.errorbar(x, y, yerr=0.02, fmt="o", ms=3, label="measured (2 cm)")
ax.plot(best.x, best.y, label=f"fit: v0 = {f['v0'][0]:.2f} ± {f['v0'][1]:.2f} m/s, angle = {f['angle'][0]:.2f} ± {f['angle'][1]:.2f} deg,\n"
                              f"k = {f['k'][0]:.5f} ± {f['k'][1]:.1e} s²/m²")
ax.set(xlabel="x, m", ylabel="y, m", ylim=(0, None))
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(out / "python_fit.png", dpi=110)
print("wrote", ", ".join(str(out / n) for n in ("python_trajectory.png", "python_sweep.png", "python_fit.png")))
