#!/usr/bin/env python3
"""pynbody's view of a dustsph disk snapshot, for tests/suite/readers.rs.

Usage (from scripts/readers, whose config.ini makes PartType3 the "dust"
family): pynbody_profile.py SNAPSHOT OUT.json

Writes the families with their particle counts, the star, and the gas's and
the dust's surface density from pynbody.analysis.profile.Profile (2D, 12
logarithmic annuli over 20-250 AU about the star), in g/cm^2.
"""
import json
import sys
import warnings

import pynbody

warnings.simplefilter("error", UserWarning)  # a unit pynbody had to guess fails the test


def main(path, out):
    s = pynbody.load(path)
    s.physical_units()
    star = s.star
    s["pos"] -= star["pos"][0]  # about the star, as dustsph's own profiles
    result = {"families": {f.name: len(s[f]) for f in s.families()},
              "star_mass_g": float(star["mass"].in_units("g")[0])}
    for fam in s.families():
        if fam.name in ("gas", "dust"):
            p = pynbody.analysis.profile.Profile(s[fam], ndim=2, type="log", nbins=12,
                                                 rmin="20 au", rmax="250 au")
            result["edges_au"] = [float(x) for x in p["bin_edges"].in_units("au")]
            result["sigma_" + fam.name] = [float(x) for x in p["density"].in_units("g cm**-2")]
    with open(out, "w") as f:
        json.dump(result, f)
    print("pynbody:", ", ".join(f"{k} {v}" for k, v in result["families"].items()))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
