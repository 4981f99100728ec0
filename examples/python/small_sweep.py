#!/usr/bin/env python3
"""A sweep from Python: describe the wagon and the track, run two speeds, read the results.

Run from the repository (after scripts/build.sh):

    PYTHONPATH=build/python /usr/bin/python3 examples/python/small_sweep.py [OUT]

It uses the small test track (tests/data/small-track.toml, 12 m, coarse mesh: its reduced model
builds in about 15 s, once, into OUT/cache) and one 30 t wagon, so it ends in well under a
minute; for the study's track drop the `track` parameter (the model then takes minutes to build).
Shows: 1. describe_vehicle / describe_track, 2. run_scenario with parameters as a dict and
results in HDF5, 3. the sweep as a table, 4. one case's histories, 5. the same case read back.
"""
import os
import sys

import trackbed

here = os.path.dirname(os.path.abspath(__file__))
track = os.path.join(here, "..", "..", "tests", "data", "small-track.toml")
out = sys.argv[1] if len(sys.argv) > 1 else "python-sweep-out"

# 1. What the train and the track are.
wagon = trackbed.describe_vehicle("wagon-30t")
print("%s: %d DOF per car, car body bounce %.2f Hz" % (wagon["vehicle"], wagon["dof"],
                                                      wagon["natural_frequencies_Hz"]["car_body_bounce"]))
t = trackbed.describe_track(track)
print("track: %.1f m, %d free DOF, layers %s" % (t["model_length_m"], t["dof"], [l["name"] for l in t["layers"]]))

# 2. The run: the keys are those of `trackbed describe scenario heavy-haul-study`.
summary = trackbed.run_scenario("heavy-haul-study",
                                {"cars": 1, "axle_loads": [30], "speeds": [60, 100], "irregularity": False,
                                 "track": track, "output_format": "hdf5"},
                                out=out, quiet=False)
print("cases:", [(c["id"], c["status"]) for c in summary["cases"]])

# 3. Every probe of every case, one row each.
table = trackbed.sweep_table(out)
centre = table[(table["lateral_m"] == 0) & (table["depth_m"] == 0)]
print(centre[["id", "speed_kmh", "max_sigma_zz_kPa", "max_settlement_mm"]].to_string(index=False))

# 4. One case's time histories: stress at the bedding surface under the centreline.
case = os.path.join(out, "30t_100kmh_seed1")
h = trackbed.histories(case)
column = "d0_y0_sigma_zz_kPa"
peak = h[column].idxmax()
print("%s: peak %.1f kPa at t = %.3f s (read from %s)" % (column, h[column][peak], h["time_s"][peak],
                                                         h.attrs["source"]))

# 5. The wheel loads of the leading wheelset.
w = trackbed.wheel_loads(case)
print("ws1 left: %.1f to %.1f kN" % (w["ws1_left_kN"].min(), w["ws1_left_kN"].max()))
