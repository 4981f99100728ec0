"""results.h5 as another program sees it (h5py), and the output_format key on the command line.

1. one group per table; one dataset per quantity with its unit, meaning and CSV column names;
   the probe layout (depth, lateral, x, label) as the summary gives it; every dataset chunked,
   shuffled and deflate-compressed;
2. the datasets hold the CSV files' values (to their 9 significant digits);
3. a bad output_format exits 2 with one message naming the key, the value and the allowed
   values, before anything is written.
"""
import os
import subprocess

import numpy as np
import pytest

import trackbed
from conftest import CACHE, TRACK, fresh

h5py = pytest.importorskip("h5py", reason="h5py (python3-h5py) is needed to read results.h5 as another program")


def test_layout_units_and_compression(both_sweep):
    out, _ = both_sweep
    case = os.path.join(out, "30t_100kmh_seed1")
    summary = trackbed.case_summary(case)
    with h5py.File(os.path.join(case, "results.h5"), "r") as f:
        assert f.attrs["format"] == "trackbed case results"
        assert f.attrs["id"] == "30t_100kmh_seed1"
        assert f.attrs["version"] == summary["version"]
        h = f["histories"]
        probes = summary["probes"]
        np.testing.assert_array_equal(h.attrs["probe_depth_m"], [p["depth_m"] for p in probes])
        np.testing.assert_array_equal(h.attrs["probe_lateral_m"], [p["lateral_m"] for p in probes])
        np.testing.assert_array_equal(h.attrs["probe_x_m"], [p["x_m"] for p in probes])
        assert list(h.attrs["probe_label"]) == [p["label"] for p in probes]
        rows = h["time_s"].shape[0]
        units = {"time_s": "s", "sigma_zz_kPa": "kPa", "az_m_s2": "m/s2", "uz_mm": "mm"}
        assert set(h.keys()) == set(units)
        for name, unit in units.items():
            d = h[name]
            assert d.attrs["unit"] == unit and d.attrs["meaning"]
            assert d.shape == ((rows,) if name == "time_s" else (rows, len(probes)))
            assert d.compression == "gzip" and d.shuffle and d.chunks is not None
        assert list(h["sigma_zz_kPa"].attrs["columns"])[0] == "d%g_y%g_sigma_zz_kPa" % (
            probes[0]["depth_m"], probes[0]["lateral_m"])
        w = f["wheel_loads"]
        assert w["load_kN"].shape == (rows, 8), "one wagon: 4 wheelsets, 2 wheels each"
        assert list(w.attrs["wheelset"]) == [1, 1, 2, 2, 3, 3, 4, 4]
        assert list(w.attrs["side"]) == ["left", "right"] * 4
        assert w["load_kN"].attrs["unit"] == "kN"


def test_datasets_hold_the_csv_values(both_sweep):
    pandas = pytest.importorskip("pandas")
    out, _ = both_sweep
    case = os.path.join(out, "30t_100kmh_seed1")
    csv = pandas.read_csv(os.path.join(case, "histories.csv"))
    with h5py.File(os.path.join(case, "results.h5"), "r") as f:
        h = f["histories"]
        assert list(h.attrs["columns"]) == list(csv.columns)
        sigma = h["sigma_zz_kPa"]
        for k, name in enumerate(sigma.attrs["columns"]):
            # 9 significant digits in the CSV file (relative 5e-9), a floor for zeros.
            np.testing.assert_allclose(csv[name].to_numpy(), sigma[:, k], rtol=5e-9, atol=1e-12)
        np.testing.assert_allclose(csv["time_s"].to_numpy(), h["time_s"][:], rtol=5e-9, atol=1e-12)


@pytest.mark.parametrize("value", ["xlsx", "HDF5", ""])
def test_a_bad_output_format_exits_2_naming_key_value_and_choices(value):
    out = fresh("bad-format")
    done = subprocess.run([os.environ["TRACKBED_CLI"], "run", "heavy-haul-study", "--quiet", "--set",
                           "output_format=" + value, "--set", "track=" + TRACK, "--cache", CACHE, "--out", out],
                          capture_output=True, text=True)
    assert done.returncode == 2, done.stderr
    lines = [line for line in done.stderr.splitlines() if line.strip()]
    assert len(lines) == 1, done.stderr
    assert "output_format" in lines[0] and '"%s"' % value in lines[0]
    assert "csv" in lines[0] and ("hdf5" in lines[0]) == ("hdf5" in trackbed.output_formats())
    assert not os.path.exists(out), "nothing written"
