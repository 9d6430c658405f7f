#!/usr/bin/env python3
"""Sigma_d(end) / Sigma_d(0) of the dust in log bins of cylindrical radius,
from a dust run's initial.h5 and its last output (issue 33, claims 11-13).

    python3 scripts/sigma_ratio_profile.py ~/.cache/dustsph/<run id> [...]

Prints per run: its point, the dust count at the start and the end, and
for 14 log bins from 5 to 300 AU the ratio of the counts (dust particles
have equal masses) with the end count in brackets.
"""
import json
import sys
from pathlib import Path

import h5py
import numpy as np

CODE_LENGTH_AU = 100.0


def radii(path):
    with h5py.File(path, "r") as f:
        x = f["PartType3"]["Coordinates"][()]
    return np.hypot(x[:, 0], x[:, 1]) * CODE_LENGTH_AU


def main():
    edges = np.geomspace(5.0, 300.0, 15)
    for d in map(Path, sys.argv[1:]):
        m = json.loads((d / "manifest.json").read_text())
        r0 = radii(d / "initial.h5")
        r1 = radii(d / m["outputs"][-1]["file"])
        n0, _ = np.histogram(r0, edges)
        n1, _ = np.histogram(r1, edges)
        print(f"{d.name} {m['point']}: {len(r0)} grains at the start, {len(r1)} at the end")
        for a, b, x, y in zip(edges[:-1], edges[1:], n0, n1):
            print(f"  {a:6.1f}-{b:6.1f} AU  {y / max(x, 1):.3f}  ({y} of {x})")


if __name__ == "__main__":
    main()
