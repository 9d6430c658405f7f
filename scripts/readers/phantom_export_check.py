#!/usr/bin/env python3
"""Read a Phantom dump written by `dustsph export phantom` with sarracen and
compare it with the dustsph snapshot it came from (read with h5py).

Usage: phantom_export_check.py DUMP SNAPSHOT.h5 [R_MIN_AU R_MAX_AU N_ANNULI]

Prints one JSON object: the header values sarracen read, the particle counts
per itype, the largest differences between the dump and the snapshot
(matched by particle id: iorig = ParticleIDs), the sink, and, when annuli
are given, sarracen's maps of the gas averaged over logarithmic annuli about
the sink: the surface density (column projection of rho) and the midplane
density (cross section at the sink's z), both in cgs. The caller
(tests/suite/export_phantom.rs) judges them.
"""
import json
import sys

import h5py
import numpy as np
import sarracen
from sarracen.interpolate import interpolate_3d_cross, interpolate_3d_proj


def snapshot(path):
    """Every particle of the snapshot by id, with its own-phase density."""
    out = {}
    with h5py.File(path, "r") as f:
        for t in (0, 3):
            g = f.get(f"PartType{t}")
            if g is None:
                continue
            out[t] = {k: g[k][()] for k in ("ParticleIDs", "Coordinates", "Velocities", "Masses",
                                             "Density", "GrainSize", "SmoothingLength")}
        star = dict(f["Star"].attrs) if "Star" in f else None
    return out, star


def annuli(grid, xlim, ylim, centre, r_lo, r_hi, n):
    ny, nx = grid.shape
    xs = xlim[0] + (np.arange(nx) + 0.5) * (xlim[1] - xlim[0]) / nx
    ys = ylim[0] + (np.arange(ny) + 0.5) * (ylim[1] - ylim[0]) / ny
    xx, yy = np.meshgrid(xs - centre[0], ys - centre[1])
    r = np.hypot(xx, yy)
    edges = np.exp(np.linspace(np.log(r_lo), np.log(r_hi), n + 1))
    return [float(grid[(r >= a) & (r < b)].mean()) for a, b in zip(edges[:-1], edges[1:])]


def main(dump, snap, ann):
    frames = sarracen.read_phantom(dump, separate_types="all")
    sinks = [d for d in frames if "m" in d.columns and "itype" not in d.columns]
    parts = [d for d in frames if "itype" in d.columns]
    p = parts[0].params
    keys = ["udist", "umass", "utime", "hfact", "time", "ndustlarge", "ndustsmall", "idust",
            "nptmass", "ntypes", "nparttot"]
    res = {"params": {k: float(p[k]) for k in keys if k in p}}
    nd = int(p.get("ndustlarge", 0))
    for k in ("grainsize", "graindens"):
        res["params"][k] = [float(p[k if i == 0 else f"{k}_{i + 1}"]) for i in range(nd)]
    res["file_identifier"] = p["file_identifier"]

    snap_parts, star = snapshot(snap)
    by_id = {}
    for t, g in snap_parts.items():
        for j, i in enumerate(g["ParticleIDs"]):
            by_id[int(i)] = (t, j)

    sizes = res["params"]["grainsize"]
    worst = {"pos": 0.0, "vel": 0.0, "mass": 0.0, "h": 0.0, "rho": 0.0}
    types = {}
    wrong_type = 0
    hfact = float(p["hfact"])
    for d in parts:
        itype = int(d["itype"].iloc[0])
        assert (d["itype"] == itype).all()
        types[str(itype)] = int(len(d))
        mass = float(d.params["mass"])
        d.calc_density()
        for row in d.itertuples():
            t, j = by_id[int(row.iorig)]
            g = snap_parts[t]
            x = g["Coordinates"][j]
            v = g["Velocities"][j]
            m = g["Masses"][j]
            rho = g["Density"][j]
            worst["pos"] = max(worst["pos"], float(np.max(np.abs(np.array([row.x, row.y, row.z]) - x))))
            worst["vel"] = max(worst["vel"], float(np.max(np.abs(np.array([row.vx, row.vy, row.vz]) - v))))
            worst["mass"] = max(worst["mass"], abs(mass - m) / m)
            h_want = np.float32(hfact * np.cbrt(m / rho))
            worst["h"] = max(worst["h"], abs(float(row.h) - float(h_want)) / float(h_want))
            worst["rho"] = max(worst["rho"], abs(float(row.rho) - rho) / rho)
            want = 1 if t == 0 else 7 + sizes.index(min(sizes, key=lambda s: abs(s - g["GrainSize"][j])))
            wrong_type += int(want != itype)
    res["types"] = types
    res["wrong_type"] = wrong_type
    res["max_error"] = worst
    res["matched"] = sum(types.values())
    res["snapshot_particles"] = len(by_id)
    if sinks:
        s = sinks[0].iloc[0]
        res["sink"] = {k: float(s[k]) for k in ("x", "y", "z", "m", "h", "vx", "vy", "vz")}
    if star is not None:
        res["star"] = {"pos": [float(a) for a in star["Position"]], "mass": float(star["Mass"]),
                       "accretion_radius": float(star["AccretionRadius"])}

    if ann is not None:
        r_lo, r_hi, n = ann
        udist, umass = float(p["udist"]), float(p["umass"])
        au = 1.495978707e13 / udist
        gas = [d for d in parts if int(d["itype"].iloc[0]) == 1][0]
        c = (res["sink"]["x"], res["sink"]["y"]) if sinks else (0.0, 0.0)
        zc = res["sink"]["z"] if sinks else 0.0
        half = 1.05 * r_hi * au
        xlim = (c[0] - half, c[0] + half)
        ylim = (c[1] - half, c[1] + half)
        px = 600
        col = interpolate_3d_proj(gas, "rho", x_pixels=px, y_pixels=px, xlim=xlim, ylim=ylim, normalize=False)
        mid = interpolate_3d_cross(gas, "rho", z_slice=zc, x_pixels=px, y_pixels=px, xlim=xlim,
                                   ylim=ylim, normalize=False)
        res["sigma_cgs"] = [s * umass / udist**2
                            for s in annuli(col, xlim, ylim, c, r_lo * au, r_hi * au, n)]
        res["rho_mid_cgs"] = [s * umass / udist**3
                              for s in annuli(mid, xlim, ylim, c, r_lo * au, r_hi * au, n)]
    print(json.dumps(res))


if __name__ == "__main__":
    a = sys.argv[1:]
    main(a[0], a[1], (float(a[2]), float(a[3]), int(a[4])) if len(a) >= 5 else None)
