"""trackbed from Python: describe vehicles and tracks, run scenarios and cases, read results.

Everything here calls the C++ entry points of the `trackbed` command line (the extension
module _trackbed); see docs/python.md. Bad input raises trackbed.InputError (a ValueError)
with the command line's message. Results are read from the case folders `trackbed run` writes,
whether their tables are CSV files or results.h5 (docs/results-format.md).
"""
import json
import os

import numpy as np

from ._trackbed import InputError, describe_scenario, describe_track, describe_vehicle, output_formats, version
from . import _trackbed

try:
    import pandas as _pandas
except ImportError:  # histories as Table, the sweep table as a list of dicts
    _pandas = None

__all__ = ["InputError", "Table", "case_summary", "describe_scenario", "describe_track", "describe_vehicle", "histories",
           "output_formats", "run_case", "run_scenario", "sweep_summary", "sweep_table", "version",
           "wheel_loads"]


class Table:
    """A case table without pandas: `columns` (names, time_s first) and `values` (rows x columns).

    table["d0.7_y0_sigma_zz_kPa"] is that column as a NumPy array.
    """

    def __init__(self, columns, values, source):
        self.columns = list(columns)
        self.values = values
        self.source = source

    def __getitem__(self, name):
        return self.values[:, self.columns.index(name)]

    def __len__(self):
        return self.values.shape[0]

    def __repr__(self):
        return "Table(%d rows x %d columns from %s)" % (self.values.shape[0], len(self.columns), self.source)


def _parameter_text(value):
    """A parameter value as --set takes it: true/false, lists comma-separated, numbers as repr."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (list, tuple, np.ndarray)):
        return ",".join(_parameter_text(v) for v in value)
    if isinstance(value, (np.floating, float)):
        return repr(float(value))
    return str(value)


def run_scenario(name, params=None, out="trackbed-out", cache=None, jobs=1, quiet=True):
    """Runs scenario NAME with PARAMS (a dict, the keys of `trackbed describe scenario NAME`) into
    the folder OUT, as `trackbed run NAME --set k=v … --out OUT`; finished cases with the same
    inputs are reused. Returns the sweep summary (OUT/summary.json) as a dict; failed cases are
    in it with status "failed" and their error."""
    texts = {str(k): _parameter_text(v) for k, v in (params or {}).items()}
    _trackbed.run_scenario(name, texts, str(out), "" if cache is None else str(cache), int(jobs), bool(quiet))
    return sweep_summary(out)


def run_case(case, out="trackbed-out", cache=None, quiet=True):
    """Runs one case given as a dict (keys: docs/python.md, "Running one case") into OUT/<id>.
    Returns its summary (summary.json) as a dict; raises RuntimeError with the run's message
    when the case failed."""
    failed = _trackbed.run_case(dict(case), str(out), "" if cache is None else str(cache), bool(quiet))
    if failed:
        entry = sweep_summary(out)["cases"][0]
        raise RuntimeError("case %s failed: %s" % (entry["id"], entry.get("error", "")))
    return case_summary(os.path.join(str(out), case["id"]))


def _read_json(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def case_summary(case_dir):
    """A finished case's summary.json as a dict (keys: docs/results-format.md)."""
    return _read_json(os.path.join(str(case_dir), "summary.json"))


def sweep_summary(out_dir):
    """A sweep's summary.json as a dict: every case, failed ones with their message."""
    return _read_json(os.path.join(str(out_dir), "summary.json"))


def _table(case_dir, name):
    columns, values, source = _trackbed.read_table(str(case_dir), name)
    if _pandas is not None:
        frame = _pandas.DataFrame(values, columns=columns)
        frame.attrs["source"] = source
        return frame
    return Table(columns, values, source)


def histories(case_dir):
    """σzz (kPa), az (m/s²), uz (mm) of every probe against time_s: a pandas DataFrame, or a
    Table without pandas; columns as in histories.csv, from results.h5 or histories.csv."""
    return _table(case_dir, "histories")


def wheel_loads(case_dir):
    """Every wheel's load (kN) against time_s (dynamic cases), as histories()."""
    return _table(case_dir, "wheel_loads")


def sweep_table(out_dir):
    """Every probe of every finished case of a sweep, one row each: the probe's keys
    (depth_m, lateral_m, x_m, label, the maxima) with the case's id, axle_load_t and speed_kmh.
    A pandas DataFrame, or a list of dicts without pandas."""
    rows = []
    for case in sweep_summary(out_dir)["cases"]:
        if case.get("status") != "ok":
            continue
        for probe in case.get("probes", []):
            row = {"id": case["id"], "axle_load_t": case["axle_load_t"], "speed_kmh": case["speed_kmh"]}
            row.update(probe)
            rows.append(row)
    return _pandas.DataFrame(rows) if _pandas is not None else rows
