"""Dust surface density and rms height of two dustsph snapshots, about each
snapshot's star, in log annuli beyond 40 AU (issue 11: the h-floor
sensitivity of the dust phase). Usage:
    python3 scripts/dust_profile_compare.py A.h5 B.h5 [r_min_au r_max_au bins]
Prints per annulus: Sigma_d(A), Sigma_d(B) [Msun/AU^2], their ratio B/A, and
the dust rms height z_rms [AU] of each."""
import sys
import h5py
import numpy as np

def dust(fn):
    f = h5py.File(fn, "r")
    xs = f["Star"].attrs["Position"]
    g = f["PartType3"]
    x = g["Coordinates"][:] - xs
    m = g["Masses"][:]
    return np.hypot(x[:, 0], x[:, 1]) * 100.0, x[:, 2] * 100.0, m

lo, hi, nb = (float(sys.argv[3]), float(sys.argv[4]), int(sys.argv[5])) if len(sys.argv) > 5 else (40.0, 250.0, 8)
edges = np.geomspace(lo, hi, nb + 1)
a, b = dust(sys.argv[1]), dust(sys.argv[2])
print("R [AU]   Sigma_d A    Sigma_d B    B/A     z_rms A  z_rms B [AU]")
worst_s = worst_z = 0.0
for k in range(nb):
    row = []
    for r, z, m in (a, b):
        sel = (r >= edges[k]) & (r < edges[k + 1])
        area = np.pi * (edges[k + 1] ** 2 - edges[k] ** 2)
        row.append((m[sel].sum() / area, np.sqrt(np.mean(z[sel] ** 2)) if sel.any() else np.nan))
    ratio = row[1][0] / row[0][0]
    worst_s = max(worst_s, abs(ratio - 1))
    worst_z = max(worst_z, abs(row[1][1] / row[0][1] - 1))
    print("%6.1f  %.4e  %.4e  %.4f  %7.3f  %7.3f" % (np.sqrt(edges[k] * edges[k + 1]), row[0][0], row[1][0], ratio, row[0][1], row[1][1]))
print("max |Sigma_d B/A - 1| = %.4f; max |z_rms B/A - 1| = %.4f" % (worst_s, worst_z))
