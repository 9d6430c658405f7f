#!/usr/bin/env python3
"""The settling of the same grains followed from their heights at injection,
against each grain's slow mode of z'' + z'/t_s + Omega^2 z = 0 (Garaud's law
as Omega t_s -> 0; reference/paper_reading.md sect. 5.2).

    python3 scripts/settling_followed.py RUN_DIR [RUN_DIR ...]

For each dust run of the cache (initial.h5 = the disk as the dust was
added, then its outputs) and each radial band: the grains in the band at
injection, below two model scale heights, their rms height at every
output over its start (matched by ParticleIDs; grains accreted or gone
are dropped at every time), and the same for the slow mode z0 exp(s t),
s = (-1/t_s + sqrt(1/t_s^2 - 4 Omega^2)) / 2, with each grain's t_s at
injection (the snapshot's StoppingTime; grains with Omega t_s >= 0.5,
which oscillate, are left out). Also the gas particles' vertical velocity
dispersion over c_s in the band at each output, and the change since
injection of the band's dust-to-gas rms height ratio (every dust and gas
particle in the band at each time, not followed: z_rms,d / z_rms,g over
its value at injection, less 1). For tracer grains (Omega t_s ~ 1e-6,
whose slow mode is 1) that change is the injection transient of the
method. Prints one JSON line per run and output. Needs h5py and numpy.
"""
import glob
import json
import os
import sys

import h5py
import numpy as np

BANDS_AU = [(40, 60), (60, 90), (90, 150)]
YR = 2 * np.pi / 1000.0  # one year in code time
C0, Q = 0.1, 0.375  # the paper disk's c_s = C0 (r / 100 AU)^-Q, code units


def load(path):
    f = h5py.File(path, "r")
    st = f["Star"].attrs
    sx, sv, m = np.array(st["Position"]), np.array(st["Velocity"]), float(st["Mass"])
    d, g = f["PartType3"], f["PartType0"]
    ids = d["ParticleIDs"][:]
    o = np.argsort(ids)
    return {
        "t": float(f["Header"].attrs["Time"]),
        "m": m,
        "ids": ids[o],
        "x": (d["Coordinates"][:] - sx)[o],
        "ts": d["StoppingTime"][:][o],
        "gx": g["Coordinates"][:] - sx,
        "gv": g["Velocities"][:] - sv,
        "gcs": g["SoundSpeed"][:],
    }


def main(run):
    man = json.load(open(run + "/manifest.json"))
    a = load(run + "/initial.h5")
    r0 = np.hypot(a["x"][:, 0], a["x"][:, 1])
    om = np.sqrt(a["m"] / r0 ** 3)
    h_model = C0 * r0 ** (-Q) / om
    # the manifest lists the outputs when the run ends; a running run's
    # are those written so far
    listed = [o["file"] for o in man["outputs"][1:]]
    outs = (listed or sorted(os.path.basename(f) for f in glob.glob(run + "/out*.h5"))) + ["final.h5"]
    seen = set()
    for name in outs:
        try:
            b = load(run + "/" + name)
        except OSError:
            continue
        if b["t"] in seen:
            continue
        seen.add(b["t"])
        t = b["t"] - a["t"]
        common, ia, ib = np.intersect1d(a["ids"], b["ids"], return_indices=True)
        row = {"run": man["id"], "point": man["point"], "years": round(t / YR, 1)}
        for lo, hi in BANDS_AU:
            sel = (r0[ia] >= lo / 100) & (r0[ia] < hi / 100) & (np.abs(a["x"][ia, 2]) < 2 * h_model[ia])
            st = om[ia] * a["ts"][ia]
            sel &= np.isfinite(st) & (st < 0.5)
            if sel.sum() < 30:
                continue
            z0 = a["x"][ia[sel], 2]
            z1 = b["x"][ib[sel], 2]
            ts, o = a["ts"][ia[sel]], om[ia[sel]]
            s = (-1 / ts + np.sqrt(1 / ts ** 2 - 4 * o ** 2)) / 2
            rms0 = np.sqrt(np.mean(z0 ** 2))
            gr = np.hypot(b["gx"][:, 0], b["gx"][:, 1])
            gs = (gr >= lo / 100) & (gr < hi / 100)
            # the band's dust and gas rms heights, now and at injection
            def zr(x, lo=lo, hi=hi):
                rr = np.hypot(x[:, 0], x[:, 1])
                sl = (rr >= lo / 100) & (rr < hi / 100)
                return np.sqrt(np.mean(x[sl, 2] ** 2))

            change = (zr(b["x"]) / zr(b["gx"])) / (zr(a["x"]) / zr(a["gx"])) - 1
            row[f"{lo}-{hi} AU"] = {
                "grains": int(sel.sum()),
                "St": round(float(np.median(o * ts)), 3),
                "z_rms_over_start": round(float(np.sqrt(np.mean(z1 ** 2)) / rms0), 4),
                "slow_mode": round(float(np.sqrt(np.mean((z0 * np.exp(s * t)) ** 2)) / rms0), 4),
                "gas_sigma_vz_over_cs": round(float(np.sqrt(np.mean((b["gv"][gs, 2] / b["gcs"][gs]) ** 2))), 3),
                "dust_over_gas_z_rms_change": round(float(change), 4),
            }
        print(json.dumps(row))


if __name__ == "__main__":
    for r in sys.argv[1:]:
        main(r)
