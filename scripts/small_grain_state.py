#!/usr/bin/env python3
"""Per dust run of a study's run cache: unbound grains (positive energy about
the star) at the end, accreted grains, and the dust's rms height over the
gas's per radial band at the output nearest 1000 yr after the dust was added
(claim 16: 1-10 um stay flared like the gas). Reads the snapshots with h5py.

    python3 scripts/small_grain_state.py RUNS_DIR [RUNS_DIR ...]
"""
import glob
import json
import os
import sys

import h5py
import numpy as np

YR_CODE = 2 * np.pi / 1000.0  # 1 yr in code time (1 code time = 1000/(2 pi) yr)
BANDS_AU = [(40, 60), (60, 100), (100, 150), (150, 250)]


def load(path):
    f = h5py.File(path, "r")
    star = f["Star"]
    sx = np.array(star.attrs["Position"]) if "Position" in star.attrs else np.array(star["Position"])
    sv = np.array(star.attrs["Velocity"]) if "Velocity" in star.attrs else np.array(star["Velocity"])
    sm = float(star.attrs["Mass"]) if "Mass" in star.attrs else float(np.array(star["Mass"]))
    out = {"t": float(f["Header"].attrs["Time"]), "star": (sx, sv, sm)}
    for name, key in (("gas", "PartType0"), ("dust", "PartType3")):
        g = f.get(key)
        if g is None:
            out[name] = None
            continue
        out[name] = (np.array(g["Coordinates"]) - sx, np.array(g["Velocities"]) - sv)
    return out


def unbound(s):
    x, v = s["dust"]
    e = 0.5 * (v ** 2).sum(1) - s["star"][2] / np.sqrt((x ** 2).sum(1))
    return int((e > 0).sum())


def height_ratio(s):
    out = []
    for lo, hi in BANDS_AU:
        zr = []
        for ph in ("dust", "gas"):
            x, _ = s[ph]
            r = np.hypot(x[:, 0], x[:, 1]) * 100.0
            m = (r >= lo) & (r < hi)
            zr.append(np.sqrt((x[m, 2] ** 2).mean()) if m.sum() > 5 else np.nan)
        out.append(zr[0] / zr[1])
    return out


for runs in sys.argv[1:]:
    for d in sorted(glob.glob(os.path.join(runs, "*", "manifest.json"))):
        m = json.load(open(d))
        if m.get("stage") != "dust" or m.get("state") != "done":
            continue
        rd = os.path.dirname(d)
        s0 = load(os.path.join(rd, "initial.h5"))
        outs = sorted(glob.glob(os.path.join(rd, "out*.h5")))
        best = min(outs, key=lambda p: abs((load(p)["t"] - s0["t"]) / YR_CODE - 1000.0))
        sb = load(best)
        sf = load(os.path.join(rd, "final.h5"))
        n0 = len(s0["dust"][0])
        print(
            f"{m['point']:>20}: {n0} added; end ({(sf['t'] - s0['t']) / YR_CODE:.0f} yr): "
            f"unbound {unbound(sf)} ({unbound(sf) / n0:.2%}), accreted {n0 - len(sf['dust'][0])} "
            f"({(n0 - len(sf['dust'][0])) / n0:.1%}); z_rms dust/gas at {(sb['t'] - s0['t']) / YR_CODE:.0f} yr in "
            + ", ".join(f"{lo}-{hi} AU {q:.2f}" for (lo, hi), q in zip(BANDS_AU, height_ratio(sb)))
        )
