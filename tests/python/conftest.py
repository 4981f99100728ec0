"""Shared fixtures: one heavy-haul-study sweep on the small test track, written in both formats.

tests/data/small-track.toml (12 m, coarse mesh) with its reduced model from the results
sample's cache (CTest fixture results_sample), one 30 t wagon at 100 km/h on smooth rails, and
the quasi-static 5 km/h reference: a few seconds.
"""
import os
import shutil

import pytest

import trackbed

SOURCE = os.environ["TRACKBED_SOURCE_DIR"]
TRACK = os.path.join(SOURCE, "tests", "data", "small-track.toml")
CACHE = os.path.join(os.environ["TRACKBED_RESULTS_SAMPLE"], "cache")
SCRATCH = os.environ["TRACKBED_TEST_SCRATCH"]

SMALL_RUN = {"cars": 1, "axle_loads": [30], "speeds": [100], "irregularity": False, "track": TRACK}


def fresh(name):
    path = os.path.join(SCRATCH, name)
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(SCRATCH, exist_ok=True)
    return path


@pytest.fixture(scope="session")
def both_sweep():
    """(output folder, sweep summary) of the small run with output_format=both."""
    out = fresh("both")
    summary = trackbed.run_scenario("heavy-haul-study", dict(SMALL_RUN, output_format="both"), out=out,
                                    cache=CACHE)
    return out, summary
