#!/usr/bin/env python3
"""Read a dustsph snapshot with h5py and check its GADGET/SWIFT layout.

Usage: read_snapshot_h5py.py SNAPSHOT.h5
Prints the particle counts and exits non-zero if a required piece is missing.
"""
import sys

import h5py

REQUIRED = ["Coordinates", "Velocities", "Masses", "SmoothingLength", "Density", "ParticleIDs"]


def main(path):
    with h5py.File(path, "r") as f:
        h = f["Header"].attrs
        for key in ["Time", "NumPart_ThisFile", "NumPart_Total", "MassTable", "BoxSize"]:
            assert key in h, f"Header attribute {key} missing"
        counts = list(h["NumPart_ThisFile"])
        for t in (0, 3):
            if counts[t] == 0:
                continue
            g = f[f"PartType{t}"]
            for name in REQUIRED:
                d = g[name]
                assert d.shape[0] == counts[t], f"PartType{t}/{name}: {d.shape} vs {counts[t]}"
                for a in ["Unit", "CGSConversionFactor", "Description"]:
                    assert a in d.attrs, f"PartType{t}/{name} has no {a} attribute"
            assert g["Coordinates"].shape == (counts[t], 3)
        prov = f["Provenance"].attrs
        for key in ["Config", "GitCommit", "GitDirty", "CrateVersion", "Seed", "CommandLine", "Threads"]:
            assert key in prov, f"Provenance attribute {key} missing"
        print(f"h5py: gas {counts[0]}, dust {counts[3]}, time {h['Time']:.6e}")


if __name__ == "__main__":
    main(sys.argv[1])
