"""The paper's Fig. 13 locomotion maps: (a) steady speed against the coupled force, (b) the
tangential speed and (c) the log10 turning diameter over F_L x F_R in [-10, 10] N (41 x 41,
the circle model of Eq. 4), with matplotlib (Agg).

    python3 python/examples/fig13_maps.py    # writes fig13.png (or into $LUMBRICUS_OUT)
"""

import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import lumbricus as lb  # noqa: E402

out = os.environ.get("LUMBRICUS_OUT", ".")
os.makedirs(out, exist_ok=True)
F = np.linspace(0.0, 10.0, 51)
a = lb.coupled_force_speeds("surge", "heave", F)
grid = lb.linspace(-10.0, 10.0, 41)
m = lb.turning_map("surge-yaw", grid, grid)  # (41, 41) arrays indexed [iR, iL]
ld = np.where(np.isfinite(m.log10_diameter), m.log10_diameter, np.nan)  # inf: straight / spin

fig, axes = plt.subplots(1, 3, figsize=(15, 4.5))
axes[0].plot(F, a["horizontal_speed"], label="horizontal (F_L = F_R = F/2)")
axes[0].plot(F, a["vertical_speed"], label="vertical (F_F = F_B = F/2)")
axes[0].set(xlabel="coupled force F [N]", ylabel="steady speed [m/s]", title="(a)")
axes[0].legend()
for ax, data, title, unit in ((axes[1], m.speed, "(b) tangential speed", "m/s"),
                              (axes[2], ld, "(c) log10 turning diameter", "log10(D / 1 m)")):
    pc = ax.pcolormesh(m.F_L, m.F_R, data, shading="nearest")
    ax.set(xlabel="F_L [N]", ylabel="F_R [N]", title=title, aspect="equal")
    fig.colorbar(pc, ax=ax, label=unit)
fig.tight_layout()
fig.savefig(os.path.join(out, "fig13.png"), dpi=100)
print(f"max speed {m.speed.max():.3f} m/s; straight cells {(m.category == 'straight').sum()}, "
      f"spinning cells {(m.category == 'spinning').sum()}")
print("wrote", os.path.join(out, "fig13.png"))
