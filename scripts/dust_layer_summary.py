#!/usr/bin/env python3
"""One dust run of the paper disk: per radial band, the dust's and the gas's
rms height over the model's H = c_s / Omega (c_s = 0.1 (r / 100 AU)^-3/8
code units, the paper's disk), the fraction of the band's initial dust
mass still in it, and unbound / accreted grains, at the output nearest
400 yr after the dust was added and at the end.

    python3 scripts/dust_layer_summary.py RUN_DIR
"""
import glob
import os
import sys

import h5py
import numpy as np

YR = 2 * np.pi / 1000.0
BANDS = [(40, 60), (60, 100), (100, 150), (150, 300)]


def load(p):
    f = h5py.File(p, "r")
    st = f["Star"].attrs
    sx, sv, m = np.array(st["Position"]), np.array(st["Velocity"]), float(st["Mass"])
    out = {"t": float(f["Header"].attrs["Time"]), "m": m}
    for name, key in (("gas", "PartType0"), ("dust", "PartType3")):
        g = f[key]
        out[name] = (np.array(g["Coordinates"]) - sx, np.array(g["Velocities"]) - sv, np.array(g["Masses"]))
    return out


def summary(s, s0):
    rows = []
    for lo, hi in BANDS:
        row = [f"{lo}-{hi} AU"]
        for ph in ("dust", "gas"):
            x = s[ph][0]
            r = np.hypot(x[:, 0], x[:, 1])
            sel = (r * 100 >= lo) & (r * 100 < hi)
            h = 0.1 * r[sel] ** -0.375 / np.sqrt(s["m"] / r[sel] ** 3)
            row.append(np.sqrt(np.mean((x[sel, 2] / h) ** 2)) if sel.sum() > 5 else np.nan)
        x0, x1 = s0["dust"][0], s["dust"][0]
        r0, r1 = np.hypot(x0[:, 0], x0[:, 1]) * 100, np.hypot(x1[:, 0], x1[:, 1]) * 100
        kept = s["dust"][2][(r1 >= lo) & (r1 < hi)].sum() / s0["dust"][2][(r0 >= lo) & (r0 < hi)].sum()
        row.append(kept)
        rows.append(row)
    return rows


rd = sys.argv[1]
s0 = load(os.path.join(rd, "initial.h5"))
outs = sorted(glob.glob(os.path.join(rd, "out*.h5")))
p400 = min(outs, key=lambda p: abs((load(p)["t"] - s0["t"]) / YR - 400))
for label, p in (("400 yr", p400), ("end", os.path.join(rd, "final.h5"))):
    s = load(p)
    x, v, _ = s["dust"]
    e = 0.5 * (v ** 2).sum(1) - s["m"] / np.sqrt((x ** 2).sum(1))
    n0 = len(s0["dust"][0])
    print(f"{label} ({(s['t'] - s0['t']) / YR:.0f} yr after the dust): {len(x)} of {n0} grains left "
          f"({(n0 - len(x)) / n0:.1%} accreted), {int((e > 0).sum())} unbound")
    for row in summary(s, s0):
        print(f"  {row[0]:>11}: z_rms/H dust {row[1]:.3f}, gas {row[2]:.3f}; dust mass kept in the band {row[3]:.3f}")
