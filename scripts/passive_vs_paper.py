#!/usr/bin/env python3
"""Passive dust against the paper's reading, measured against the scatter
between two seeds (issue 20).

    python3 scripts/passive_vs_paper.py PAPER.h5 PASSIVE.h5 PAPER_OTHER_SEED.h5
    python3 scripts/passive_vs_paper.py PAPER.h5 PASSIVE.h5      (no seed scatter)

Each argument is a dust-phase snapshot at the same time (e.g. the 400 yr
output or the final one). Per radial bin about the star beyond 40 AU it
prints, for the dust: the number of grains (Sigma_d up to the bin's area:
equal masses), z_rms,d / R and the mean v_R,d / v_K with its standard
error; then |passive - paper| and |other seed - paper|, and their ratio.
"""
import sys

import h5py
import numpy as np

BINS_AU = [40, 60, 90, 130, 190, 250]


def load(path):
    with h5py.File(path, "r") as f:
        st = f["Star"].attrs
        xs, vs = np.array(st["Position"]), np.array(st["Velocity"])
        gm = float(st["Mass"])
        d = f["PartType3"]
        x = d["Coordinates"][:] - xs
        v = d["Velocities"][:] - vs
    r = np.hypot(x[:, 0], x[:, 1])
    vr = (x[:, 0] * v[:, 0] + x[:, 1] * v[:, 1]) / r
    vk = np.sqrt(gm / r)
    rows = []
    for lo, hi in zip(BINS_AU[:-1], BINS_AU[1:]):
        m = (r * 100 >= lo) & (r * 100 < hi)
        k = m.sum()
        frac = float(k)
        zr = np.sqrt(np.mean((x[m, 2] / r[m]) ** 2)) if k else np.nan
        u = vr[m] / vk[m]
        rows.append((frac, zr, u.mean() if k else np.nan, u.std() / np.sqrt(max(k, 1))))
    return np.array(rows)


def main():
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    paper, passive = load(sys.argv[1]), load(sys.argv[2])
    # without a second seed the "other seed" columns repeat the paper run
    other = load(sys.argv[3]) if len(sys.argv) == 4 else paper
    names = ["grains", "z_rms,d / R", "<v_R,d> / v_K"]
    print("R [AU]    quantity          paper        passive      other seed   |pas-pap|    |seed|       ratio")
    worst = 0.0
    for b, (lo, hi) in enumerate(zip(BINS_AU[:-1], BINS_AU[1:])):
        for q, name in enumerate(names):
            a, p, o = paper[b, q], passive[b, q], other[b, q]
            dp, ds = abs(p - a), abs(o - a)
            ratio = dp / ds if ds > 0 else np.inf
            worst = max(worst, ratio)
            print(f"{lo:>3}-{hi:<5} {name:<16} {a:>12.4e} {p:>12.4e} {o:>12.4e} {dp:>12.3e} {ds:>12.3e} {ratio:>8.2f}")
        print(f"{'':9} {'(s.e. of v_R)':<16} {paper[b, 3]:>12.1e} {passive[b, 3]:>12.1e} {other[b, 3]:>12.1e}")
    print(f"largest ratio |passive - paper| / |seed - seed|: {worst:.2f}")


if __name__ == "__main__":
    main()
