#!/usr/bin/env python3
"""Why the inner disk drains during the relaxation: the SPH artificial
viscosity's time scale against the relaxation's 8000 yr, per radial band,
from a relaxation's initial.h5 and final.h5 (h5py only).

nu_SPH = alpha_SPH c_s h / 10 (beta 0; Lodato & Price 2010, 3D: alpha_SS =
alpha_SPH h / (10 H)), with each particle's own h and c_s; t_visc = R^2 / nu
(the median over the band's particles), and t_drain = the band's viscous
inflow time R / v_R with v_R = 3 nu / (2 R) (a steady Sigma ~ R^-1/2 disk's
inflow, Pringle 1981), i.e. (2/3) t_visc.

  python3 scripts/viscous_drain.py RUN_DIR [alpha]
"""
import sys
import numpy as np
import h5py

AU_CODE = 0.01  # 1 AU in code lengths (100 AU)
YR_PER_CODE = 1000.0 / (2.0 * np.pi)


def load(path):
    with h5py.File(path, "r") as f:
        g = f["PartType0"]
        x = g["Coordinates"][:]
        h = g["SmoothingLength"][:]
        cs = g["SoundSpeed"][:]
        rho = g["Density"][:] * g["Density"].attrs["CGSConversionFactor"]
        star = f["Star"].attrs["Position"]
        t = f["Header"].attrs["Time"]
    R = np.hypot(x[:, 0] - star[0], x[:, 1] - star[1])
    return t, R, h, cs, rho


def main():
    run = sys.argv[1]
    alpha = float(sys.argv[2]) if len(sys.argv) > 2 else 0.1
    bands = [(0.5, 2), (2, 6), (6, 20), (20, 60), (60, 150), (150, 300)]
    snaps = {k: load(f"{run}/{k}.h5") for k in ("initial", "final")}
    t_end_yr = (snaps["final"][0] - snaps["initial"][0]) * YR_PER_CODE
    print(f"# {run}: alpha_SPH {alpha}, relaxation {t_end_yr:.0f} yr")
    for k in ("initial", "final"):
        _, R, _, _, rho = snaps[k]
        print(f"# {k}: densest gas {rho.max():.3g} g/cm^3 at R {R[rho.argmax()] / AU_CODE:.2f} AU")
    print("# band_AU  n_initial n_final  kept  median_h/H_initial  t_visc_initial_yr  t_drain_initial_yr  t_visc_final_yr  rho_max_initial_g_cm3")
    for lo, hi in bands:
        row = []
        for k in ("initial", "final"):
            _, R, h, cs, rho = snaps[k]
            s = (R >= lo * AU_CODE) & (R < hi * AU_CODE)
            r = R[s]
            H = cs[s] / r**-1.5  # c_s / Omega_K (GM = 1)
            nu = alpha * cs[s] * h[s] / 10.0
            tv = np.median(r**2 / nu) * YR_PER_CODE if s.sum() else np.nan
            rmax = rho[s].max() if s.sum() else np.nan
            row.append((s.sum(), np.median(h[s] / H) if s.sum() else np.nan, tv, rmax))
        (n0, q0, tv0, rm0), (n1, _, tv1, _) = row
        print(f"{lo:g}-{hi:g}  {n0} {n1}  {n1 / n0:.3f}  {q0:.2f}  {tv0:.3g}  {2 * tv0 / 3:.3g}  {tv1:.3g}  {rm0:.3g}")


if __name__ == "__main__":
    main()
