#!/usr/bin/env python3
"""The settling of grains with t_s << dt in a disk run: what their velocity
slip says against what their positions do.

Usage: small_grain_slip.py RUN_DIR   (a dust run of the cache, e.g.
/tmp/runs_paper/f72c2c1e8f589d38, the paper profile's 1 um run)

For each output:
- the dust's and the gas's z_rms over 50-200 AU about the star, and their
  ratio (the positions' settling);
- for the grains with Omega t_s < 0.3 there, where the gas's h < H: the
  weighted-median slope of the vertical slip (grain v_z minus the gas
  velocity the engine couples to, sum m W v / sum m W, and the audit's
  sum V W v / sum V W) on Garaud's -z Omega^2 t_s (t_s the snapshot's
  StoppingTime), the median extra slip (slip - v_G) / (-z Omega), and the
  median Omega x DragStep.
Needs h5py, numpy, scipy.
"""
import json
import sys

import h5py
import numpy as np
from scipy.spatial import cKDTree


def w(q):
    return np.where(q < 1, 1 - 1.5 * q * q + 0.75 * q ** 3, np.where(q < 2, 0.25 * (2 - q) ** 3, 0.0))


def wmedian(x, wt):
    o = np.argsort(x)
    c = np.cumsum(wt[o])
    return x[o][np.searchsorted(c, 0.5 * c[-1])]


def output(path):
    f = h5py.File(path, "r")
    st, mstar = f["Star"].attrs["Position"], f["Star"].attrs["Mass"]
    g, d = f["PartType0"], f["PartType3"]
    xg = g["Coordinates"][:] - st
    vg, hg, mg, rg = g["Velocities"][:], g["SmoothingLength"][:], g["Masses"][:], g["Density"][:]
    xd = d["Coordinates"][:] - st
    vd, ts, cs, dt = d["Velocities"][:], d["StoppingTime"][:], d["SoundSpeed"][:], d["DragStep"][:]
    zrms = []
    for x in (xg, xd):
        r = np.hypot(x[:, 0], x[:, 1])
        s = (r > 0.5) & (r < 2.0)  # code units: 100 AU
        zrms.append(np.sqrt(np.mean(x[s, 2] ** 2)))
    r = np.hypot(xd[:, 0], xd[:, 1])
    om = np.sqrt(mstar / r ** 3)
    idx = np.where((r > 0.5) & (r < 2.0) & (om * ts < 0.3))[0]
    tree, hmax = cKDTree(xg), hg.max()
    engine, audit, hloc = [], [], []
    for i in idx:
        js = np.array(tree.query_ball_point(xd[i], 2 * hmax))
        wt = w(np.linalg.norm(xg[js] - xd[i], axis=1) / hg[js]) / hg[js] ** 3
        k = wt > 0
        js, wt = js[k], wt[k]
        vol = mg[js] / rg[js]
        engine.append((mg[js] * wt) @ vg[js, 2] / (mg[js] * wt).sum())
        audit.append((vol * wt) @ vg[js, 2] / (vol * wt).sum())
        hloc.append((vol * wt) @ hg[js] / (vol * wt).sum())
    engine, audit, hloc = map(np.array, (engine, audit, hloc))
    z, o = xd[idx, 2], om[idx]
    v_garaud = -z * o ** 2 * ts[idx]
    res = hloc < cs[idx] / o
    slope = {k: float(wmedian(((vd[idx, 2] - v) / v_garaud)[res], np.abs(v_garaud[res])))
             for k, v in (("engine", engine), ("audit", audit))}
    extra = ((vd[idx, 2] - engine - v_garaud) / (-z * o))[res]
    return {"time_yr": float(f["Header"].attrs["Time"] * 1000 / (2 * np.pi)),
            "z_rms_gas": float(zrms[0]), "z_rms_dust": float(zrms[1]), "grains": int(res.sum()),
            "slope_engine_gas": slope["engine"], "slope_audit_gas": slope["audit"],
            "extra_slip_over_omega_z": float(np.median(extra)),
            "omega_ts": float(np.median((o * ts[idx])[res])), "omega_dt": float(np.median((o * dt[idx])[res]))}


def main(run):
    man = json.load(open(run + "/manifest.json"))
    for o in man["outputs"][1:]:
        print(json.dumps(output(run + "/" + o["file"])))


if __name__ == "__main__":
    main(sys.argv[1])
