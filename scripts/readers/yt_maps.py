#!/usr/bin/env python3
"""yt's maps of a dustsph disk snapshot, for tests/suite/readers.rs.

Usage: yt_maps.py SNAPSHOT OUT.json [--raw-h]

- Surface density of the gas and of the dust: yt's SPH projection along z
  (800 x 800 pixels over 600 AU about the star), the mean of the pixels in
  each of 12 logarithmic annuli over 20-250 AU.
- The gas density in the midplane: yt's SPH slice at z = z_star, 120 x 120
  pixels over 400 AU.

Smoothing lengths: a dustsph snapshot stores h, with the cubic spline's
support at 2h; yt takes the stored value as the support radius, so the
gas's ("PartType0", "smoothing_length") is redefined as 2h (`--raw-h`
keeps yt's reading, to see the difference). yt's GADGET frontend smooths
PartType0 only: the dust is loaded as a stream dataset of its own, with
its own density and 2h. The fields are named by particle type: with dust
in the file, yt's ("gas", "density") alias can resolve to PartType3's.
"""
import json
import sys

import h5py
import numpy as np
import yt

yt.set_log_level(40)
# code units of dustsph (Units group): 100 AU, 1 Msun, G = 1
EDGES_AU = np.geomspace(20.0, 250.0, 13)


def annulus_means(img, width_au, edges_au):
    n = img.shape[0]
    x = (np.arange(n) + 0.5) / n * width_au - width_au / 2
    xx, yy = np.meshgrid(x, x, indexing="xy")
    r = np.hypot(xx, yy)
    return [float(img[(r >= a) & (r < b)].mean()) for a, b in zip(edges_au[:-1], edges_au[1:])]


def main(path, out, raw_h):
    with h5py.File(path, "r") as f:
        u = f["Units"].attrs
        length_cm, mass_g = float(u["UnitLength_in_cm"]), float(u["UnitMass_in_g"])
        velocity_cm_s = float(u["UnitVelocity_in_cm_per_s"])
        star = f["Star"].attrs["Position"]
        # a cube about the origin that holds every particle with its support
        half = max(float(np.abs(f[g + "/Coordinates"][:]).max() + 2.0 * f[g + "/SmoothingLength"][:].max())
                   for g in ("PartType0", "PartType3") if g in f)
        dust = {k: f["PartType3/" + k][:] for k in ("Coordinates", "Masses", "SmoothingLength", "Density")} \
            if "PartType3" in f else None
    bbox = [[-half, half]] * 3
    ds = yt.load(path, bounding_box=bbox,
                 unit_base={"length": (length_cm, "cm"), "mass": (mass_g, "g"), "velocity": (velocity_cm_s, "cm/s")})
    # a slice is the plain SPH sum, sum_j m_j W(|x - x_j|, h_j), as dustsph's;
    # yt's default divides it by the kernel's sum (Shepard normalisation)
    ds.use_sph_normalization = False
    if not raw_h:
        def support(field, data):
            return 2.0 * data["PartType0", "SmoothingLength"].in_units("code_length")
        ds.add_field(("PartType0", "smoothing_length"), function=support, sampling_type="particle",
                     units="code_length", force_override=True)
    centre = ds.arr(star, "code_length")
    width = 600.0
    prj = yt.ProjectionPlot(ds, "z", ("PartType0", "density"), center=centre, width=(width, "au"), buff_size=(800, 800))
    sigma_gas = annulus_means(np.array(prj.frb["PartType0", "density"].in_units("g/cm**2")), width, EDGES_AU)
    sw = 400.0
    sl = yt.SlicePlot(ds, "z", ("PartType0", "density"), center=centre, width=(sw, "au"), buff_size=(120, 120))
    rho = np.array(sl.frb["PartType0", "density"].in_units("g/cm**3"))
    n = rho.shape[0]
    x = (np.arange(n) + 0.5) / n * sw - sw / 2
    xx, yy = np.meshgrid(x, x, indexing="xy")
    result = {"edges_au": EDGES_AU.tolist(), "projection_width_au": width, "projection_pixels": 800,
              "sigma_gas": sigma_gas,
              "slice_x_au": xx.ravel().tolist(), "slice_y_au": yy.ravel().tolist(),
              "slice_rho": rho.ravel().tolist()}
    if dust is not None:
        d = yt.load_particles(
            {("io", "particle_position_x"): dust["Coordinates"][:, 0],
             ("io", "particle_position_y"): dust["Coordinates"][:, 1],
             ("io", "particle_position_z"): dust["Coordinates"][:, 2],
             ("io", "particle_mass"): dust["Masses"],
             ("io", "density"): dust["Density"],
             ("io", "smoothing_length"): dust["SmoothingLength"] * (1.0 if raw_h else 2.0)},
            length_unit=length_cm, mass_unit=mass_g, bbox=np.array(bbox),
            periodicity=(False, False, False))
        dp = yt.ProjectionPlot(d, "z", ("io", "density"), center=d.arr(star, "code_length"),
                               width=(width, "au"), buff_size=(800, 800))
        result["sigma_dust"] = annulus_means(np.array(dp.frb["io", "density"].in_units("g/cm**2")), width, EDGES_AU)
    with open(out, "w") as f:
        json.dump(result, f)
    print(f"yt: {len(sigma_gas)} annuli, {rho.size} slice pixels, dust {'yes' if dust is not None else 'no'}")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], "--raw-h" in sys.argv[3:])
