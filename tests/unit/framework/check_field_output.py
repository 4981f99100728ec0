#!/usr/bin/python3
"""The field output (docs/fields.md) read back with VTK's own reader.

Usage: check_field_output.py MODE TRACKBED SOURCE_DIR WORK_DIR
  MODE run     heavy-haul-study with --set field_output=100 on the small test track cut to
               7.8 m (13 sleeper bays: a sleeper centre, a mesh plane, at mid-length, where
               the study's probes lie); one 30 t wagon at 100 km/h, seed 1, output 1000 Hz.
               Checks that fields.pvd lists one snapshot per 10 output rows at their times,
               and that a snapshot's values at the field nodes that coincide with probes equal
               the probes' histories at that time (sigma_zz, uz, az); the quasi-static
               reference case writes no fields.
  MODE static  `trackbed static --field` on the small test track: the static field at the
               nodes that coincide with the command's probes equals its printed values.
  MODE errors  bad field_output values and a bad --field path: exit 2, one message naming
               the key and the value, nothing written.

Run with the system Python (/usr/bin/python3), which has python3-vtk9 (and python3-jsonschema).
"""
import json
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

import jsonschema
import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

# Field values are written as Float32: rounding to 2^-24 ≈ 6e-8 of each value, and the
# histories' CSV rounds to 9 significant digits (5e-9). The two reconstructions (field rows,
# probe rows) are the same recovery of the same point through products summed in another
# order: round-off of order 1e-13 of the terms. 1e-6 of the largest value a quantity reaches
# is ten times the Float32 rounding of that value and far below any error of the method.
RELATIVE_TOLERANCE = 1e-6
# Coordinates are Float32 too: at x ≤ 7.8 m their rounding is below 1e-6 m.
COINCIDENT_M = 1e-4


def fail(message):
    sys.stderr.write("FAIL: " + message + "\n")
    sys.exit(1)


def read_vtu(path):
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    if grid is None or grid.GetNumberOfPoints() == 0:
        fail("VTK read no points from " + path)
    points = vtk_to_numpy(grid.GetPoints().GetData()).astype(float)
    data = grid.GetPointData()
    arrays = {data.GetArrayName(i): vtk_to_numpy(data.GetArray(i)).astype(float)
              for i in range(data.GetNumberOfArrays())}
    if grid.GetNumberOfCells() == 0 or grid.GetCellType(0) != vtk.VTK_QUAD:
        fail("%s: expected quadrilateral cells" % path)
    return points, arrays, grid


def point_at(points, xyz):
    d = np.linalg.norm(points - np.asarray(xyz), axis=1)
    i = int(np.argmin(d))
    return i if d[i] < COINCIDENT_M else None


def close(name, field_value, reference, scale):
    if not abs(field_value - reference) <= RELATIVE_TOLERANCE * scale:
        fail("%s: field %.9g, reference %.9g (tolerance %.3g)" % (
            name, field_value, reference, RELATIVE_TOLERANCE * scale))


def track_7_8(source_dir, work):
    text = open(os.path.join(source_dir, "tests", "data", "small-track.toml")).read()
    if text.count("length = 12.0\n") != 1:
        fail("small-track.toml no longer has one 'length = 12.0' line")
    path = os.path.join(work, "small-track-7.8m.toml")
    with open(path, "w") as f:
        f.write(text.replace("length = 12.0\n", "length = 7.8\n"))
    return path


def check_run(trackbed, source_dir, work):
    track = track_7_8(source_dir, work)
    out = os.path.join(work, "out")
    args = [trackbed, "run", "heavy-haul-study", "--quiet", "--jobs", "1",
            "--set", "cars=1", "--set", "axle_loads=30", "--set", "speeds=100",
            "--set", "track=" + track, "--set", "output_rate_hz=1000",
            "--set", "field_output=100",
            "--cache", os.path.join(work, "cache"), "--out", out]
    done = subprocess.run(args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if done.returncode != 0:
        fail("exit %d: %s\n%s" % (done.returncode, " ".join(args), done.stderr))
    if os.path.exists(os.path.join(out, "30t_5kmh", "fields.pvd")):
        fail("the quasi-static reference case wrote fields")
    case = os.path.join(out, "30t_100kmh_seed1")
    summary = json.load(open(os.path.join(case, "summary.json")))
    if summary["inputs"].get("field_output_hz") != 100:
        fail("inputs.field_output_hz is %r" % summary["inputs"].get("field_output_hz"))
    if not summary["timing"].get("fields_s", 0) > 0:
        fail("timing.fields_s is %r" % summary["timing"].get("fields_s"))
    # The keys a case with fields adds are those the schema describes.
    schema = json.load(open(os.path.join(source_dir, "docs", "schema", "case-summary.schema.json")))
    errors = list(jsonschema.Draft202012Validator(schema).iter_errors(summary))
    if errors:
        fail("summary.json with fields does not validate: %s" % errors[0].message)
    with open(os.path.join(case, "histories.csv")) as f:
        columns = f.readline().strip().split(",")
    values = np.loadtxt(os.path.join(case, "histories.csv"), delimiter=",", skiprows=1)
    history = {name: values[:, k] for k, name in enumerate(columns)}
    times = history["time_s"]

    # The series: one snapshot per 10 output rows (1000 / 100 Hz), at those rows' times.
    collection = ET.parse(os.path.join(case, "fields.pvd")).getroot().find("Collection")
    sets = collection.findall("DataSet")
    if len(sets) != len(times) // 10 or len(sets) < 10:
        fail("fields.pvd lists %d snapshots for %d output rows" % (len(sets), len(times)))
    for j, entry in enumerate(sets):
        t = float(entry.get("timestep"))
        if abs(t - times[10 * (j + 1) - 1]) > 1e-9 or abs(t - (j + 1) / 100.0) > 1e-9:
            fail("snapshot %d at t = %r; expected %r" % (j + 1, t, (j + 1) / 100.0))
        if not os.path.isfile(os.path.join(case, entry.get("file"))):
            fail("snapshot file %s missing" % entry.get("file"))

    # The snapshot nearest the largest bedding-surface stress: the bulb under the probes.
    first = summary["probes"][0]
    j = int(np.argmin([abs(float(e.get("timestep")) - first["time_of_max_sigma_s"]) for e in sets]))
    t = float(sets[j].get("timestep"))
    row = int(np.argmin(np.abs(times - t)))
    points, arrays, grid = read_vtu(os.path.join(case, sets[j].get("file")))
    for name, comps in (("displacement_m", 3), ("velocity_m_s", 3), ("acceleration_m_s2", 3),
                        ("stress_Pa", 6), ("sigma_zz_Pa", 1)):
        a = arrays.get(name)
        if a is None or a.size != comps * len(points):
            fail("array %s missing or of the wrong size" % name)
    time_value = vtk_to_numpy(grid.GetFieldData().GetArray("TimeValue"))[0]
    if abs(time_value - t) > 1e-12:
        fail("TimeValue %r in a snapshot listed at %r" % (time_value, t))

    matched = 0
    for p in summary["probes"]:
        i = point_at(points, (p["x_m"], p["lateral_m"], -p["depth_m"]))
        if i is None:
            continue
        matched += 1
        stem = "d%g_y%g_" % (p["depth_m"], p["lateral_m"])
        sigma = history[stem + "sigma_zz_kPa"]
        uz = history[stem + "uz_mm"]
        az = history[stem + "az_m_s2"]
        close(stem + "sigma_zz at t = %g s" % t, arrays["sigma_zz_Pa"][i] / 1e3, sigma[row],
              np.abs(sigma).max())
        close(stem + "uz at t = %g s" % t, arrays["displacement_m"][i, 2] * 1e3, uz[row],
              np.abs(uz).max())
        close(stem + "az at t = %g s" % t, arrays["acceleration_m_s2"][i, 2], az[row],
              np.abs(az).max())
    # Centreline probes on the section at 0, 0.7, 3 and 9 m lie on layer interfaces, i.e. on nodes.
    if matched < 4:
        fail("only %d probes coincide with field nodes; expected at least 4" % matched)
    if not abs(arrays["sigma_zz_Pa"]).max() > 1e3:
        fail("the snapshot at the stress maximum shows no stress")
    print("run: %d snapshots, snapshot %d at t = %g s checked at %d probes" % (
        len(sets), j + 1, t, matched))


def check_static(trackbed, source_dir, work):
    track = os.path.join(source_dir, "tests", "data", "small-track.toml")
    field = os.path.join(work, "static.vtu")
    args = [trackbed, "static", track, "--wheel-load", "6.3:147.15", "--probes", "0,0.7,3,9",
            "--probe-x", "6.3", "--json", "--field", field]
    done = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if done.returncode != 0:
        fail("exit %d: %s\n%s" % (done.returncode, " ".join(args), done.stderr))
    printed = json.loads(done.stdout)
    points, arrays, _ = read_vtu(field)
    if "velocity_m_s" in arrays:
        fail("a static field with a velocity")
    sigma_scale = max(abs(p["sigma_zz_kPa"]) for p in printed["probes"])
    uz_scale = max(abs(p["uz_mm"]) for p in printed["probes"])
    matched = 0
    for p in printed["probes"]:
        i = point_at(points, (printed["probe_x_m"], p["lateral_m"], -p["depth_m"]))
        if i is None:
            continue
        matched += 1
        name = "%s %g m" % (p["label"], p["depth_m"])
        close(name + " sigma_zz", arrays["sigma_zz_Pa"][i] / 1e3, p["sigma_zz_kPa"], sigma_scale)
        close(name + " uz", arrays["displacement_m"][i, 2] * 1e3, p["uz_mm"], uz_scale)
    # The section at x = 6.3 m holds every probe: the centreline and both rail columns at the
    # four layer interfaces.
    if matched != 12:
        fail("%d probes coincide with field nodes; expected 12" % matched)
    print("static: %d points, %d probes checked" % (len(points), matched))


def check_errors(trackbed, source_dir, work):
    track = os.path.join(source_dir, "tests", "data", "small-track.toml")
    base = [trackbed, "run", "heavy-haul-study", "--quiet", "--jobs", "1", "--set", "cars=1",
            "--set", "axle_loads=30", "--set", "speeds=100", "--set", "track=" + track,
            "--cache", os.path.join(work, "cache")]
    cases = [
        (["--set", "field_output=-5"], ["field_output", "-5"]),
        (["--set", "field_output=fast"], ["field_output", "fast"]),
        (["--set", "field_output=3000"], ["field_output", "3000", "at most output_rate_hz = 2000 Hz"]),
        (["--set", "field_output=300"], ["field_output", "300", "divides output_rate_hz = 2000 Hz"]),
        (["--set", "field_output=100", "--set", "coupling=winkler_beam"],
         ["field_output", "100", "winkler_beam reconstructs no fields"]),
    ]
    for k, (extra, words) in enumerate(cases):
        out = os.path.join(work, "refused-%d" % k)
        done = subprocess.run(base + extra + ["--out", out], stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True)
        message = done.stderr.strip()
        if done.returncode != 2:
            fail("%s: exit %d, expected 2\n%s" % (" ".join(extra), done.returncode, message))
        if len(message.splitlines()) != 1 or any(w not in message for w in words):
            fail("%s: message %r should be one line naming %s" % (" ".join(extra), message, words))
        if os.path.exists(out):
            fail("%s: %s was written" % (" ".join(extra), out))
    field = os.path.join(work, "static.txt")
    done = subprocess.run([trackbed, "static", track, "--wheel-load", "6:100", "--field", field],
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if done.returncode != 2 or "--field" not in done.stderr or os.path.exists(field):
        fail("static --field static.txt: exit %d, %r" % (done.returncode, done.stderr))
    print("errors: %d refusals checked" % (len(cases) + 1))


def main(argv):
    if len(argv) != 5 or argv[1] not in ("run", "static", "errors"):
        sys.stderr.write(__doc__)
        return 2
    mode, trackbed, source_dir, work = argv[1:]
    work = os.path.join(work, mode)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    {"run": check_run, "static": check_static, "errors": check_errors}[mode](trackbed, source_dir, work)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
