"""The Python module against the command line and the files it writes.

1. describe_vehicle / describe_track give the objects `trackbed describe … --json` prints;
2. run_scenario writes the sweep `trackbed run` writes and returns its summary; a rerun with the
   same inputs reuses the finished cases, one with another output_format runs them again, and
   the scenario's report reads an HDF5-only folder;
3. histories and wheel loads read the same from results.h5 and from the CSV files (to the CSV's
   9 significant digits), as DataFrames with pandas and as Tables without;
4. sweep_table has a row per probe of every finished case, the summary's maxima in it;
5. run_case runs one case given as a dict; bad input raises InputError naming the key.
"""
import json
import os
import shutil
import subprocess

import numpy as np
import pytest

import trackbed
from conftest import CACHE, SMALL_RUN, TRACK, fresh

CLI = os.environ["TRACKBED_CLI"]


def cli_json(*args):
    done = subprocess.run([CLI, *args], capture_output=True, text=True, check=True)
    return json.loads(done.stdout)


def test_describe_vehicle_is_the_commands_json():
    assert trackbed.describe_vehicle("wagon-30t", cars=2) == cli_json("describe", "vehicle", "wagon-30t", "--cars",
                                                                      "2", "--json")


def test_describe_track_is_the_commands_json():
    assert trackbed.describe_track(TRACK) == cli_json("describe", "track", TRACK, "--json")


def test_describe_scenario_is_the_commands_json():
    facts = trackbed.describe_scenario("heavy-haul-study")
    assert facts == cli_json("describe", "scenario", "heavy-haul-study", "--json")
    speeds = next(p for p in facts["parameters"] if p["name"] == "speeds")
    assert speeds["unit"] == "km/h" and speeds["type"] == "number list"


def test_describe_scenario_refuses_an_unknown_name():
    with pytest.raises(Exception, match="no-such-scenario"):
        trackbed.describe_scenario("no-such-scenario")


def test_describe_refuses_a_bad_vehicle():
    with pytest.raises(trackbed.InputError, match="no-such-wagon"):
        trackbed.describe_vehicle("no-such-wagon")


def test_run_scenario_returns_the_sweep_summary(both_sweep):
    out, summary = both_sweep
    assert summary["scenario"] == "heavy-haul-study"
    assert [c["status"] for c in summary["cases"]] == ["ok", "ok"]
    assert summary["parameters"]["output_format"] == "both"
    for case in summary["cases"]:
        folder = os.path.join(out, case["id"])
        assert trackbed.case_summary(folder)["id"] == case["id"]
        assert os.path.exists(os.path.join(folder, "results.h5"))
        assert os.path.exists(os.path.join(folder, "histories.csv"))
        assert case["inputs"]["output_format"] == "both"


def test_a_rerun_reuses_finished_cases_and_another_format_reruns_them(both_sweep, tmp_path):
    out, _ = both_sweep
    copy = str(tmp_path / "sweep")
    shutil.copytree(out, copy)
    case = os.path.join(copy, "30t_100kmh_seed1")
    before = os.stat(os.path.join(case, "summary.json")).st_mtime_ns
    trackbed.run_scenario("heavy-haul-study", dict(SMALL_RUN, output_format="both"), out=copy, cache=CACHE)
    assert os.stat(os.path.join(case, "summary.json")).st_mtime_ns == before, "same inputs: reused"
    trackbed.run_scenario("heavy-haul-study", dict(SMALL_RUN, output_format="hdf5"), out=copy, cache=CACHE)
    assert os.stat(os.path.join(case, "summary.json")).st_mtime_ns != before, "another format: run again"
    # The histories and wheel loads only in results.h5; rainflow.csv (small) in every format.
    assert sorted(os.listdir(case)) == ["rainflow.csv", "results.h5", "summary.json"]
    assert trackbed.case_summary(case)["inputs"]["output_format"] == "hdf5"
    # The report reads the histories from results.h5 alone: its history plot data has every row.
    with open(os.path.join(copy, "plots", "history_sigma_zz_kPa.dat")) as f:
        assert sum(1 for _ in f) == len(trackbed.histories(case))


# 9 significant digits in the CSV files: a relative difference up to 5e-9 of the value's
# magnitude, plus an absolute floor for values that are zero in one and 1e-300 in the other.
def assert_csv_close(from_hdf5, from_csv):
    np.testing.assert_allclose(from_csv, from_hdf5, rtol=5e-9, atol=1e-12)


def test_histories_read_the_same_from_hdf5_and_csv(both_sweep, tmp_path):
    out, _ = both_sweep
    for name, reader in (("histories", trackbed.histories), ("wheel_loads", trackbed.wheel_loads)):
        case = os.path.join(out, "30t_100kmh_seed1")
        from_hdf5 = reader(case)
        csv_only = tmp_path / name
        csv_only.mkdir()
        shutil.copy(os.path.join(case, name + ".csv"), csv_only)
        from_csv = reader(str(csv_only))
        assert list(from_hdf5.columns) == list(from_csv.columns)
        assert from_hdf5.columns[0] == "time_s"
        assert from_hdf5.attrs["source"].endswith("results.h5:/" + name)
        assert from_csv.attrs["source"].endswith(name + ".csv")
        assert_csv_close(from_hdf5.to_numpy(), from_csv.to_numpy())
        assert len(from_hdf5) > 1000, "more rows than one HDF5 chunk (1024)"


def test_histories_hold_the_summary_maxima(both_sweep):
    out, _ = both_sweep
    case = os.path.join(out, "30t_100kmh_seed1")
    h = trackbed.histories(case)
    for probe in trackbed.case_summary(case)["probes"]:
        column = "d%s_y%s_sigma_zz_kPa" % (format(probe["depth_m"], "g"), format(probe["lateral_m"], "g"))
        # The maximum is taken from the same samples the file holds (exactly, in HDF5).
        assert h[column].max() == pytest.approx(probe["max_sigma_zz_kPa"], rel=1e-12)


def test_without_pandas_tables_are_numpy(both_sweep, monkeypatch):
    out, _ = both_sweep
    monkeypatch.setattr(trackbed, "_pandas", None)
    t = trackbed.wheel_loads(os.path.join(out, "30t_100kmh_seed1"))
    assert isinstance(t, trackbed.Table) and isinstance(t.values, np.ndarray)
    assert t.columns[:3] == ["time_s", "ws1_left_kN", "ws1_right_kN"]
    # A 30 t axle on smooth rails: the wheel carries about its static load, 30 t · g / 2.
    static = 30e3 * 9.80665 / 2 / 1e3
    assert np.median(t["ws1_left_kN"]) == pytest.approx(static, rel=0.05)
    rows = trackbed.sweep_table(out)
    assert isinstance(rows, list) and isinstance(rows[0], dict)


def test_sweep_table_has_every_probe(both_sweep):
    out, summary = both_sweep
    table = trackbed.sweep_table(out)
    probes = sum(len(c["probes"]) for c in summary["cases"])
    assert len(table) == probes
    first = summary["cases"][0]
    row = table[(table["id"] == first["id"])].iloc[0]
    assert row["max_sigma_zz_kPa"] == first["probes"][0]["max_sigma_zz_kPa"]
    assert {"depth_m", "lateral_m", "x_m", "label", "axle_load_t", "speed_kmh"} <= set(table.columns)


def test_run_case_from_a_dict(both_sweep):
    out, summary = both_sweep
    # The study's probes (x negative: the model's mid-length) find the cached reduced model.
    probes = [{"depth_m": p["depth_m"], "lateral_m": p["lateral_m"], "x_m": -1.0, "label": p["label"]}
              for p in summary["cases"][0]["probes"]]
    case = {"id": "qs_30t", "vehicle": "wagon-30t", "cars": 1, "speed_kmh": 5, "axle_load_t": 30,
            "track": TRACK, "probes": probes, "quasi_static": True, "output_format": "hdf5"}
    where = fresh("single-case")
    s = trackbed.run_case(case, out=where, cache=CACHE)
    assert s["id"] == "qs_30t" and s["method"].startswith("quasi-static")
    reference = next(c for c in summary["cases"] if c["id"] == "30t_5kmh")
    # The same quasi-static walk as the scenario's reference case: the same maxima.
    assert [p["max_sigma_zz_kPa"] for p in s["probes"]] == pytest.approx(
        [p["max_sigma_zz_kPa"] for p in reference["probes"]], rel=1e-12)
    assert sorted(os.listdir(os.path.join(where, "qs_30t"))) == ["results.h5", "summary.json"]


@pytest.mark.parametrize("case, key", [
    ({"id": "x", "track": TRACK, "probes": [{"depth_m": 0}], "colour": "red"}, "colour"),
    ({"id": "x", "track": TRACK, "probes": [{"depth_m": 0}], "cars": "two"}, "cars"),
    ({"id": "x", "track": TRACK, "probes": [{"depth_m": 0}], "output_format": "xlsx"}, "output_format"),
    ({"id": "x", "track": TRACK, "probes": []}, "probes"),
])
def test_run_case_refuses_bad_keys(case, key):
    with pytest.raises(trackbed.InputError, match=key):
        trackbed.run_case(case, out=fresh("bad-case"), cache=CACHE)


def test_run_scenario_refuses_a_bad_parameter():
    with pytest.raises(trackbed.InputError, match="output_format"):
        trackbed.run_scenario("heavy-haul-study", {"output_format": "parquet"}, out=fresh("bad-param"))
