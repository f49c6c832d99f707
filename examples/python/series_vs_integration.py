#!/usr/bin/python3
"""The perturbation series against direct integration of the bristle-bot
(bristlebot.verify): the error of the truncated series against eta on log
axes, with the predicted slopes (Debian's python3 with python3-matplotlib).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/series_vs_integration.py [OUTDIR]

writes OUTDIR/series_vs_integration.png (max over the orbit of |theta -
theta_K| for K = 2 and 4, and the mean-velocity error of the forced system)
and OUTDIR/orbit.png (theta(tau) and w(tau) of the series at eta = 0.2).
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import bristlebot

out = sys.argv[1] if len(sys.argv) > 1 else "."
os.makedirs(out, exist_ok=True)

fig, ax = plt.subplots(figsize=(6.4, 4.2))
for K, color in ((2, "C0"), (4, "C1")):
    r = bristlebot.verify(order=K, reversal=False)
    print(f"K = {K}: {'passed' if r.ok else 'FAILED'}; observed orders of theta",
          np.array2string(r.tables["ngiven"]["order_theta"][1:], precision=3), "predicted", r.predicted["ngiven"])
    for name, column, marker in (("ngiven", "err_theta", "o"), ("forced", "err", "s")):
        t = r.tables[name]
        label = r"$\max|\theta-\theta_K|$" if name == "ngiven" else r"$|\bar w - \bar w_K|$ (forced)"
        p = r.predicted[name]
        ax.loglog(t["eta"], t[column], marker + "-", color=color, label=f"K = {K}: {label}, predicted slope {p}")
        ax.loglog(t["eta"], t[column][-1] * (t["eta"] / t["eta"][-1]) ** p, ":", color="gray", lw=1.5)
ax.set_xlabel(r"$\eta$")
ax.set_ylabel("error against the integrated orbit")
ax.set_title("series vs integration (dotted: predicted slopes)")
ax.grid(True, which="both", alpha=0.3)
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(os.path.join(out, "series_vs_integration.png"), dpi=120)

d = bristlebot.derive(order=6, at={"xi": 2, "lambda": "1/2", "tan_alpha": "3/4", "c": "1/3"})
tau = np.linspace(0, 2 * np.pi, 400)
fig, ax = plt.subplots(figsize=(6.4, 4.2))
for K in (2, 6):
    v = d.evaluate(0.2, tau, names=["theta", "w"], order=K)
    ax.plot(tau, v["theta"], label=rf"$\theta$ through $\eta^{K}$")
    ax.plot(tau, v["w"], "--", label=rf"$w$ through $\eta^{K}$")
ax.set_xlabel(r"$\tau$")
ax.set_title(r"the periodic orbit at $\eta = 0.2$ from the series")
ax.grid(True, alpha=0.3)
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(os.path.join(out, "orbit.png"), dpi=120)
