#!/usr/bin/env python3
"""Checks real trackbed output against the results format (docs/results-format.md).

Usage: check_results_schema.py SCHEMA_DIR SAMPLE_DIR

SAMPLE_DIR is what make_results_sample.py wrote: SAMPLE_DIR/sweep (two finished cases),
SAMPLE_DIR/sweep-failed (one finished, one failed case), SAMPLE_DIR/sweep-seeds (the reference
and three seeds: a seed group) and SAMPLE_DIR/sweep-seeds-stopping (the same cases, the
stopping rule's record).
  1. Both schemas are valid JSON Schema 2020-12 (checked against the draft's meta-schema).
  2. Every sweep summary.json validates against sweep-summary.schema.json, and every case
     folder's summary.json against case-summary.schema.json.
  3. Copies of a real summary with one change each are rejected: every required key removed
     in turn (top level, a probe, the irregularity, timing, inputs, a sweep entry, a seed
     group, its statistics, the stopping record), a value of the wrong type, a key the format
     does not have, a misspelt low-pass key.
  4. The history and wheel-load column names follow the documented rule, built the way the
     page tells a Python user to build them: d<depth>_y<lateral>_<quantity>_<unit> with the
     summary's probe depth and lateral offset written with format(v, "g"), three per probe in
     the order of the probes; ws<n>_<left|right>_kN for n = 1 … 4 × cars.
  5. A dynamic track_subgrade case carries every probe's stress_state and rainflow.csv, whose
     largest range per probe is the summary's, and whose deviator and octahedral shear obey
     the bounds that hold between them at every instant.
Exit 0 when every check holds; otherwise one line per failed check and exit 1.

The validator is the jsonschema package (Debian python3-jsonschema, scripts/setup.sh): a
complete implementation of the standard written by others, so the test shows the schema
files mean to any user's validator what docs/results-format.md says, which a validator
written here for the same subset of keywords could not show. Debian bookworm ships 4.10
(cross-file $ref through RefResolver); newer releases resolve it through a referencing
Registry. Both are supported below.
"""
import copy
import csv
import json
import os
import pathlib
import re
import sys

try:
    import jsonschema
except ImportError:
    sys.stderr.write("python3 module jsonschema missing: install python3-jsonschema (scripts/setup.sh)\n")
    sys.exit(1)

CASE_SCHEMA = "case-summary.schema.json"
SWEEP_SCHEMA = "sweep-summary.schema.json"
failures = []
checks = [0]


def check(condition, what):
    checks[0] += 1
    if not condition:
        failures.append(what)


def load(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def make_validator(schema, schema_path, others):
    """A 2020-12 validator for the schema file at `schema_path` whose relative $refs find the
    schema files `others` ({file name: schema}) beside it."""
    cls = jsonschema.Draft202012Validator
    cls.check_schema(schema)
    try:
        import referencing
        import referencing.jsonschema
        registry = referencing.Registry().with_resources(
            (name, referencing.Resource.from_contents(
                s, default_specification=referencing.jsonschema.DRAFT202012))
            for name, s in others.items())
        return cls(schema, registry=registry)
    except (ImportError, TypeError):
        # RefResolver joins relative references to the referring file's own address.
        folder = pathlib.Path(schema_path).resolve().parent
        store = {(folder / name).as_uri(): s for name, s in others.items()}
        return cls(schema, resolver=jsonschema.RefResolver(
            pathlib.Path(schema_path).resolve().as_uri(), schema, store=store))


def first_error(validator, document):
    errors = sorted(validator.iter_errors(document), key=lambda e: list(e.absolute_path))
    if not errors:
        return None
    e = errors[0]
    return "/".join(str(p) for p in e.absolute_path) + ": " + e.message


def expect_valid(validator, document, what):
    error = first_error(validator, document)
    check(error is None, "%s does not validate: %s" % (what, error))


def expect_rejected(validator, document, what):
    check(first_error(validator, document) is not None, "schema accepts %s" % what)


def without(document, path, key):
    """A copy of `document` with `key` removed from the object at `path` (list of keys)."""
    d = copy.deepcopy(document)
    target = d
    for p in path:
        target = target[p]
    del target[key]
    return d


def with_value(document, path, key, value):
    d = copy.deepcopy(document)
    target = d
    for p in path:
        target = target[p]
    target[key] = value
    return d


def every_required_key_is_required(validator, document, path, what):
    target = document
    for p in path:
        target = target[p]
    check(len(target) > 0, "%s is empty" % what)
    for key in target:
        optional = key in OPTIONAL.get(tuple(str(p) for p in path if isinstance(p, str)), ())
        if optional or re.match(r"^max_az_.*Hz_m_s2$", key):
            continue
        expect_rejected(validator, without(document, path, key), "%s without %s" % (what, key))


# Keys the format marks "present only when …" (docs/results-format.md), per object path.
OPTIONAL = {
    (): ("consist", "tags", "time_step_s", "time_step_requested_s", "timing", "wall_time_s", "safety", "ride"),
    # The extremes name no side for an axle (ΣY).
    ("safety", "max_Y_over_Q"): ("side",),
    ("inputs",): ("consist", "consist_fnv", "consist_vehicles_fnv", "vehicle_fnv"),
    # Per probe: present when the coupling states a resolved band (and, for the maximum,
    # in dynamic cases only); the stress state in dynamic cases of couplings with tensors.
    ("probes",): ("resolved_band_Hz", "max_az_resolved_m_s2", "stress_state"),
    # A seed group's probe: the band when one is stated; the stopping record: where the
    # widest interval is, when there is one.
    ("seed_groups", "probes"): ("resolved_band_Hz",),
    ("seed_stopping",): ("widest_at",),
}

NUMBER = r"(-?[0-9]+(?:\.[0-9]+)?(?:e[+-][0-9]+)?)"
HISTORY_COLUMN = re.compile(r"^d" + NUMBER + r"_y" + NUMBER + r"_(sigma_zz_kPa|az_m_s2|uz_mm)$")
WHEEL_COLUMN = re.compile(r"^ws([1-9][0-9]*)_(left|right)_kN$")


def header(path):
    with open(path, newline="", encoding="utf-8") as f:
        return next(csv.reader(f))


def check_columns(case_dir, summary):
    """The column rule, applied as a user's script would apply it."""
    names = header(os.path.join(case_dir, "histories.csv"))
    check(names[0] == "time_s", "%s: histories.csv starts with %s" % (case_dir, names[0]))
    quantities = ["sigma_zz_kPa", "az_m_s2", "uz_mm"]
    check(len(names) == 1 + 3 * len(summary["probes"]),
          "%s: %d history columns for %d probes" % (case_dir, len(names), len(summary["probes"])))
    for i, name in enumerate(names[1:]):
        m = HISTORY_COLUMN.match(name)
        check(m is not None, "%s: history column %r breaks the naming rule" % (case_dir, name))
        if m is None or i // 3 >= len(summary["probes"]):
            continue
        probe = summary["probes"][i // 3]
        # The page's recipe: the probe's depth and lateral offset written with format "g".
        wanted = "d%s_y%s_%s" % (format(probe["depth_m"], "g"), format(probe["lateral_m"], "g"), quantities[i % 3])
        check(name == wanted, "%s: column %d is %r, the recipe gives %r" % (case_dir, i + 1, name, wanted))
    wheel_path = os.path.join(case_dir, "wheel_loads.csv")
    dynamic = "timing" in summary
    check(os.path.exists(wheel_path) == dynamic,
          "%s: wheel_loads.csv %s for a %s case" % (case_dir, "present" if os.path.exists(wheel_path) else "missing",
                                                   "dynamic" if dynamic else "quasi-static"))
    if os.path.exists(wheel_path):
        names = header(wheel_path)
        check(names[0] == "time_s", "%s: wheel_loads.csv starts with %s" % (case_dir, names[0]))
        expected = ["ws%d_%s_kN" % (n, side) for n in range(1, 4 * summary["cars"] + 1)
                    for side in ("left", "right")]
        check(names[1:] == expected and all(WHEEL_COLUMN.match(n) for n in names[1:]),
              "%s: wheel-load columns %s" % (case_dir, names[1:]))


def check_stress_state(case_dir, summary):
    """A dynamic track_subgrade case carries the stress state, consistent with rainflow.csv."""
    dynamic = "timing" in summary
    with_state = [p for p in summary["probes"] if "stress_state" in p]
    rainflow_path = os.path.join(case_dir, "rainflow.csv")
    if not (dynamic and summary.get("coupling") == "track_subgrade"):
        check(not with_state and not os.path.exists(rainflow_path),
              "%s: a stress state in a case that is not a dynamic track_subgrade one" % case_dir)
        return
    check(len(with_state) == len(summary["probes"]) and os.path.exists(rainflow_path),
          "%s: %d of %d probes carry stress_state, rainflow.csv %s" % (
              case_dir, len(with_state), len(summary["probes"]),
              "present" if os.path.exists(rainflow_path) else "missing"))
    if not os.path.exists(rainflow_path):
        return
    largest, total = {}, {}
    with open(rainflow_path, newline="", encoding="utf-8") as f:
        for row in csv.DictReader(f):
            i = int(float(row["probe"]))
            largest[i] = max(largest.get(i, 0.0), float(row["range_kPa"]))
            total[i] = total.get(i, 0.0) + float(row["cycles"])
    for i, p in enumerate(summary["probes"]):
        st = p.get("stress_state")
        if st is None:
            continue
        # rainflow.csv holds 9 significant digits: 1e-6 relative is far above that.
        check(abs(largest.get(i, -1.0) - st["rainflow_max_range_kPa"]) <= 1e-6 * max(1.0, st["rainflow_max_range_kPa"]),
              "%s: probe %d rainflow.csv's largest range %s, the summary %s" % (
                  case_dir, i, largest.get(i), st["rainflow_max_range_kPa"]))
        check(st["rainflow_cycles"] <= total.get(i, 0.0) + 1e-9,
              "%s: probe %d counts %s cycles, rainflow.csv has %s" % (case_dir, i, st["rainflow_cycles"], total.get(i)))
        # At any instant √6/6 q ≤ τ_oct ≤ √2/3 q (q = σ1 − σ3; τ_oct over the principal
        # differences a, b with a + b = q is smallest at a = b, largest at a = 0), so the
        # maxima over the run obey the same bounds; 1e-9 relative is round-off.
        q, t = st["max_deviator_kPa"], st["max_octahedral_shear_kPa"]
        check(6 ** 0.5 / 6 * q * (1 - 1e-9) <= t <= 2 ** 0.5 / 3 * q * (1 + 1e-9),
              "%s: probe %d octahedral shear %s outside [√6/6, √2/3] × deviator %s" % (case_dir, i, t, q))


def main(argv):
    if len(argv) != 3:
        sys.stderr.write(__doc__)
        return 2
    schema_dir, sample_dir = argv[1:]
    case_path = os.path.join(schema_dir, CASE_SCHEMA)
    sweep_path = os.path.join(schema_dir, SWEEP_SCHEMA)
    case_schema = load(case_path)
    sweep_schema = load(sweep_path)
    try:
        case_validator = make_validator(case_schema, case_path, {CASE_SCHEMA: case_schema})
        sweep_validator = make_validator(sweep_schema, sweep_path, {CASE_SCHEMA: case_schema})
    except jsonschema.SchemaError as e:
        sys.stderr.write("a schema is not valid JSON Schema 2020-12: %s\n" % e.message)
        return 1

    # 2. Real output validates.
    cases = {}
    sweeps = {}
    for name in ("sweep", "sweep-failed", "sweep-seeds", "sweep-seeds-stopping"):
        sweep_dir = os.path.join(sample_dir, name)
        sweep = load(os.path.join(sweep_dir, "summary.json"))
        sweeps[name] = sweep
        expect_valid(sweep_validator, sweep, name + "/summary.json")
        for entry in sweep["cases"]:
            case_dir = os.path.join(sweep_dir, entry["id"])
            check(os.path.isdir(case_dir) == (entry["status"] == "ok"),
                  "%s: a %s case %s a folder" % (case_dir, entry["status"],
                                                 "has" if os.path.isdir(case_dir) else "has no"))
            if entry["status"] != "ok":
                continue
            summary = load(os.path.join(case_dir, "summary.json"))
            expect_valid(case_validator, summary, case_dir + "/summary.json")
            check_columns(case_dir, summary)
            check_stress_state(case_dir, summary)
            cases[(name, entry["id"])] = summary
    statuses = [e["status"] for name in ("sweep", "sweep-failed") for e in sweeps[name]["cases"]]
    check(statuses.count("failed") == 1 and statuses.count("ok") == 3,
          "the sample has statuses %s, expected three ok and one failed" % statuses)
    for name in ("sweep-seeds", "sweep-seeds-stopping"):
        check([e["status"] for e in sweeps[name]["cases"]] == ["ok"] * 4,
              "%s: expected the reference and three seeds, all ok" % name)
        check(len(sweeps[name]["seed_groups"]) == 1 and sweeps[name]["seed_groups"][0]["seed_count"] == 3,
              "%s: expected one seed group of three seeds" % name)
    check(sweeps["sweep"]["seed_groups"][0]["seed_count"] == 1, "sweep: expected a seed group of one seed")
    check("seed_stopping" in sweeps["sweep-seeds-stopping"] and "seed_stopping" not in sweeps["sweep-seeds"],
          "seed_stopping only where the stopping rule ran")

    # 3. One change each is rejected. The dynamic case carries timing, time_step_s and the
    # low-pass maxima; the quasi-static case a disabled irregularity.
    dynamic = cases[("sweep", "30t_100kmh_seed1")]
    static = cases[("sweep", "30t_5kmh")]
    v = case_validator
    every_required_key_is_required(v, dynamic, [], "a case summary")
    every_required_key_is_required(v, dynamic, ["probes", 0], "a probe")
    every_required_key_is_required(v, dynamic, ["irregularity"], "an enabled irregularity")
    every_required_key_is_required(v, dynamic, ["timing"], "timing")
    every_required_key_is_required(v, dynamic, ["inputs"], "inputs")
    every_required_key_is_required(v, dynamic, ["inputs", "geometry"], "inputs.geometry")
    every_required_key_is_required(v, dynamic, ["inputs", "irregularity"], "inputs.irregularity")
    every_required_key_is_required(v, dynamic, ["inputs", "safety_ride"], "inputs.safety_ride")
    check("safety" in dynamic and "ride" in dynamic, "the dynamic case has no safety or ride")
    check("safety" not in static and "ride" not in static, "the quasi-static case has safety or ride")
    if "safety" in dynamic and "ride" in dynamic:
        every_required_key_is_required(v, dynamic, ["safety"], "safety")
        every_required_key_is_required(v, dynamic, ["safety", "max_Y_over_Q"], "safety.max_Y_over_Q")
        every_required_key_is_required(v, dynamic, ["safety", "wheels", 0], "a safety wheel")
        every_required_key_is_required(v, dynamic, ["safety", "axles", 0], "a safety axle")
        every_required_key_is_required(v, dynamic, ["ride"], "ride")
        every_required_key_is_required(v, dynamic, ["ride", "points", 0], "a ride point")
        expect_rejected(v, with_value(dynamic, ["safety"], "standard", "uic518"), "safety standard uic518")
        expect_rejected(v, with_value(dynamic, ["safety", "max_Y_over_Q"], "pass", "yes"), "pass as text")
        expect_rejected(v, with_value(dynamic, ["safety", "max_Y_over_Q"], "side", "middle"), "side middle")
        expect_rejected(v, with_value(dynamic, ["ride", "points", 0], "bogie", "middle"), "bogie middle")
        expect_rejected(v, with_value(dynamic, ["ride", "points", 0], "sperling_z", 1.0), "an unknown ride key")
    expect_rejected(v, without(dynamic, ["track_model"], "method"), "track_model without method")
    expect_rejected(v, with_value(dynamic, [], "speed_kmh", "100"), "speed_kmh as text")
    expect_rejected(v, with_value(dynamic, [], "cars", 1.5), "1.5 cars")
    expect_rejected(v, with_value(dynamic, [], "track_damping", "partial"), "track_damping partial")
    expect_rejected(v, with_value(dynamic, ["probes", 0], "max_sigma_zz_kPa", "12.5"), "a stress as text")
    expect_rejected(v, with_value(dynamic, ["probes", 0], "max_az_m_s2", -1.0), "a negative |az|")
    expect_rejected(v, with_value(dynamic, ["irregularity"], "enabled", "yes"), "enabled as text")
    expect_rejected(v, with_value(dynamic, ["inputs"], "integrator", "euler"), "integrator euler")
    expect_rejected(v, with_value(dynamic, ["inputs"], "vehicle_fnv", "12345"), "a short fingerprint")
    expect_rejected(v, with_value(dynamic, ["track_model"], "creep", True), "a boolean track_model entry")
    expect_rejected(v, with_value(dynamic, [], "max_stress_kPa", 1.0), "an unknown top-level key")
    expect_rejected(v, with_value(dynamic, ["probes", 0], "max_sigma_zz_Pa", 1.0), "an unknown probe key")
    expect_rejected(v, with_value(dynamic, ["probes", 0], "max_az_100hz_m_s2", 1.0), "a misspelt low-pass key")
    expect_rejected(v, with_value(dynamic, ["timing"], "gpu_s", 1.0), "an unknown timing key")
    expect_rejected(v, with_value(dynamic, ["inputs"], "mesh", "fine"), "an unknown inputs key")
    expect_rejected(v, with_value(static, ["irregularity"], "seed", 1), "a disabled irregularity with a seed")
    probe = dynamic["probes"][0]
    check(any(re.match(r"^max_az_.*Hz_m_s2$", k) for k in probe), "the dynamic case has no low-pass maxima")
    check(not any(re.match(r"^max_az_.*Hz_m_s2$", k) for k in static["probes"][0]),
          "the quasi-static case has low-pass maxima")

    sweep = sweeps["sweep-failed"]
    ok_index = next(i for i, e in enumerate(sweep["cases"]) if e["status"] == "ok")
    failed_index = next(i for i, e in enumerate(sweep["cases"]) if e["status"] == "failed")
    s = sweep_validator
    for key in ("scenario", "version", "parameters", "cases"):
        expect_rejected(s, without(sweep, [], key), "a sweep summary without " + key)
    every_required_key_is_required(s, sweep, ["cases", failed_index], "a failed sweep entry")
    for key in ("id", "probes", "inputs", "status"):
        expect_rejected(s, without(sweep, ["cases", ok_index], key), "a finished sweep entry without " + key)
    expect_rejected(s, with_value(sweep, ["cases", ok_index], "wall_time_s", 1.0), "a sweep entry with wall_time_s")
    expect_rejected(s, with_value(sweep, ["cases", ok_index], "note", "x"), "a finished sweep entry with an unknown key")
    expect_rejected(s, with_value(sweep, ["cases", ok_index], "status", "done"), "status done")
    expect_rejected(s, with_value(sweep, ["cases", failed_index], "probes", []), "a failed entry with probes")
    expect_rejected(s, with_value(sweep, ["parameters"], "cars", 1), "a parameter that is not text")

    # The seed statistics and the stopping rule's record.
    seeds = sweeps["sweep-seeds-stopping"]
    group = ["seed_groups", 0]
    probe = group + ["probes", 0]
    expect_rejected(s, without(seeds, [], "seed_groups"), "a sweep summary without seed_groups")
    every_required_key_is_required(s, seeds, group, "a seed group")
    every_required_key_is_required(s, seeds, probe, "a seed group's probe")
    every_required_key_is_required(s, seeds, probe + ["max_sigma_zz_kPa"], "statistics over seeds")
    every_required_key_is_required(s, seeds, probe + ["max_az_m_s2"], "the unfiltered acceleration's statistics")
    every_required_key_is_required(s, seeds, ["seed_stopping"], "the stopping record")
    expect_rejected(s, with_value(seeds, probe + ["max_sigma_zz_kPa"], "n", "3"), "a seed count as text")
    expect_rejected(s, with_value(seeds, probe + ["max_sigma_zz_kPa"], "p99.7", 1.0), "a misspelt percentile")
    expect_rejected(s, with_value(seeds, probe + ["max_az_m_s2"], "beyond_resolved_band", False),
                    "an unfiltered acceleration not beyond the band")
    expect_rejected(s, with_value(seeds, probe, "max_az_50Hz_m_s2", None), "a quantity the statistics do not have")
    expect_rejected(s, with_value(seeds, ["seed_stopping"], "converged", "no"), "converged as text")
    expect_rejected(s, with_value(seeds, ["seed_stopping"], "stopped_because", "tired"), "an unknown stopping reason")
    expect_rejected(s, with_value(seeds, ["seed_stopping", "widest_at"], "quantity", "max_az_m_s2"),
                    "the unfiltered acceleration as a deciding quantity")

    for f in failures:
        print("FAILED: " + f)
    print("results format: %d of %d checks failed" % (len(failures), checks[0]) if failures
          else "results format: all %d checks hold" % checks[0])
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
