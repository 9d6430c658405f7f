#!/usr/bin/env python3
"""Load a dustsph snapshot with yt and print its particle counts.

Usage: yt_load.py SNAPSHOT.h5   (needs `pip install yt`)
yt recognises the GADGET HDF5 layout ("gadget_hdf5"); units come from its
defaults unless unit_base is given, so we pass the code units.
"""
import sys

import yt

UNIT_BASE = {
    "length": (100.0, "au"),
    "mass": (1.0, "Msun"),
    "velocity": (2.978e5, "cm/s"),
}


def main(path):
    ds = yt.load(path, unit_base=UNIT_BASE, bounding_box=[[-4, 4], [-4, 4], [-4, 4]])
    ad = ds.all_data()
    for ptype in ("PartType0", "PartType3"):
        if ptype in ds.particle_types_raw:
            n = ad[ptype, "particle_mass"].size
            print(f"yt: {ptype} {n} particles")


if __name__ == "__main__":
    main(sys.argv[1])
