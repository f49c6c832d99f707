#!/usr/bin/python3
"""Mean velocity of the bristle-bot against the forcing amplitude eta and
against the motor frequency (Debian's python3 with python3-matplotlib).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/mean_velocity.py [OUTDIR]

writes OUTDIR/mean_velocity_eta.png (the series truncated at eta^2 .. eta^8,
normalized units) and OUTDIR/mean_velocity_frequency.png (the toothbrush
robot in SI units: series through r0^2 .. r0^6, and the directly integrated
dimensional model, which changes sign at the reversal frequency).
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

# 1. Against eta, at the paper's kind of point (omega = sqrt(xi/lambda) = 2).
d = bristlebot.derive(order=8, at={"xi": 2, "lambda": "1/2", "tan_alpha": "3/4", "c": "1/3"})
print("mean velocity through eta^8:", " + ".join(f"({c}) eta^{j}" for j, c in enumerate(d.mean_velocity) if c))
eta = np.linspace(0, 0.7, 141)
fig, ax = plt.subplots(figsize=(6.4, 4.2))
for K in (2, 4, 6, 8):
    ax.plot(eta, d.mean_velocity_at(eta, order=K), label=f"through $\\eta^{K}$")
ax.set_xlabel(r"forcing amplitude $\eta$")
ax.set_ylabel(r"mean velocity $\bar w$ (normalized)")
ax.set_title(r"bristle-bot at $\xi=2,\ \lambda=1/2,\ \tan\alpha=3/4,\ c=1/3$")
ax.grid(True, alpha=0.3)
ax.legend()
fig.tight_layout()
fig.savefig(os.path.join(out, "mean_velocity_eta.png"), dpi=120)

# 2. Against frequency: series on a fine grid, integration at fewer points.
series = bristlebot.sweep("toothbrush", 20, 120, points=101, order=6)
sim = bristlebot.sweep("toothbrush", 20, 120, points=11, order=6, simulate=True)
f = series.table["f_Hz"]
fig, ax = plt.subplots(figsize=(6.4, 4.2))
for K in (2, 4, 6):
    ax.plot(f, 1e3 * series.table[f"vbar_order{K}_m_per_s"], label=f"series through $r_0^{K}$")
ax.plot(sim.table["f_Hz"], 1e3 * sim.table["vbar_sim_m_per_s"], "ko", label="direct integration")
f_inv = series.reversal["Omega_4"] / (2 * np.pi)
ax.axvline(f_inv, color="gray", ls="--", label=f"reversal {f_inv:.2f} Hz (series)")
ax.axhline(0, color="black", lw=0.5)
ax.set_xlabel("motor frequency [Hz]")
ax.set_ylabel(r"mean speed $\bar v$ [mm/s]")
ax.set_title(f"{series.robot}")
ax.grid(True, alpha=0.3)
ax.legend()
fig.tight_layout()
fig.savefig(os.path.join(out, "mean_velocity_frequency.png"), dpi=120)
print(f"reversal: series {f_inv:.6f} Hz, integration {sim.simulated_reversal_hz[0]:.6f} Hz")
