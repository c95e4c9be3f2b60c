"""Sobol' and delta sensitivity (ecosumo.analysis.sobol) against the Ishigami function."""

from __future__ import annotations

import numpy as np
import pytest

from ecosumo.analysis.sobol import (DELTA_MIN_DRIVERS, check_sobol_n, delta_indices,
                                    delta_skip_reason, saltelli_design,
                                    sobol_indices)
from ecosumo.errors import InputError

NAMES = ("x1", "x2", "x3")
RANGES = {name: (-np.pi, np.pi) for name in NAMES}
A, B = 7.0, 0.1  # Ishigami & Homma (1990), the usual constants


def ishigami(x: np.ndarray) -> np.ndarray:
    return np.sin(x[:, 0]) + A * np.sin(x[:, 1]) ** 2 + B * x[:, 2] ** 4 * np.sin(x[:, 0])


def ishigami_analytic() -> dict:
    """First-order and total indices, from the variance decomposition (Sobol' & Levitan 1999)."""
    v1 = 0.5 * (1 + B * np.pi**4 / 5) ** 2
    v2 = A**2 / 8
    v13 = B**2 * np.pi**8 * (1 / 18 - 1 / 50)
    v = v1 + v2 + v13
    return {"S1": [v1 / v, v2 / v, 0.0], "ST": [(v1 + v13) / v, v2 / v, v13 / v]}


def test_sobol_indices_match_ishigami_analytic_values():
    n = 2048
    x = saltelli_design(RANGES, NAMES, n, seed=1)
    assert x.shape == (n * (len(NAMES) + 2), len(NAMES))  # second order off: N (d + 2)
    rows = sobol_indices(RANGES, NAMES, ishigami(x), seed=2)
    truth = ishigami_analytic()
    for i, row in enumerate(rows):
        for key in ("S1", "ST"):
            # Saltelli/Jansen estimators at N = 2048: standard error ~0.01-0.02 on this function;
            # 0.05 is about 3 standard errors
            assert row[key] == pytest.approx(truth[key][i], abs=0.05)
            assert row[f"{key}_low"] < row[key] < row[f"{key}_high"]


@pytest.mark.slow
def test_delta_first_order_index_on_ishigami_given_data():
    rng = np.random.default_rng(4)
    x = rng.uniform(-np.pi, np.pi, size=(2000, 3))
    rows = delta_indices(RANGES, NAMES, x, ishigami(x), seed=5, resamples=10)
    truth = ishigami_analytic()["S1"]
    for i, row in enumerate(rows):
        # the given-data S1 estimator with ~7 bins per input at n = 2000: bias and noise
        # of a few hundredths on this function; 0.08 leaves room for both
        assert row["S1"] == pytest.approx(truth[i], abs=0.08)
    # delta of x3 (which acts only through its interaction with x1) is smallest
    assert rows[2]["delta"] < rows[0]["delta"] and rows[2]["delta"] < rows[1]["delta"]


def test_delta_minimum_drivers_is_where_salib_stops_failing(capfd):
    """QA F-SENS-1: below the minimum SALib's delta fails parameters (and only warns);
    at it, every value is finite, and nothing reaches the terminal either way."""
    import warnings

    from SALib.analyze import delta as delta_analyze

    rng = np.random.default_rng(6)
    formatter = warnings.formatwarning
    small = rng.uniform(-np.pi, np.pi, size=(24, 3))  # the tiny study's 24 drivers
    with warnings.catch_warnings(record=True):  # SALib itself, unguarded
        res = delta_analyze.analyze({"num_vars": 3, "names": list(NAMES),
                                     "bounds": [list(RANGES[n]) for n in NAMES]},
                                    small, ishigami(small), num_resamples=10, seed=7)
    warnings.formatwarning = formatter  # SALib replaces it
    if "delta_raw" in res:  # SALib >= 1.6: "Dataset size error", NaN for (here 2 of 3) inputs
        assert np.isnan(res["delta_raw"]).any()
    # (SALib 1.5, the floor, has no delta_raw and returns numbers at 24 drivers; ecosumo's
    # minimum, from 1.6's failures, holds for every version:)
    assert delta_skip_reason(24).startswith("SALib's delta method skipped")
    with pytest.raises(InputError, match=f"at least {DELTA_MIN_DRIVERS}"):
        delta_indices(RANGES, NAMES, small, ishigami(small), seed=7, resamples=10)
    capfd.readouterr()
    x = rng.uniform(-np.pi, np.pi, size=(DELTA_MIN_DRIVERS, 3))
    rows = delta_indices(RANGES, NAMES, x, ishigami(x), seed=7, resamples=10)
    assert delta_skip_reason(DELTA_MIN_DRIVERS) is None
    assert all(np.isfinite([r["delta"], r["delta_low"], r["S1"]]).all() for r in rows)
    assert capfd.readouterr() == ("", "")  # SALib's notices are recorded, not printed
    assert warnings.formatwarning is formatter


def test_sobol_n_must_be_a_power_of_two():
    assert check_sobol_n(1024) == 1024
    for bad in (1000, 0, 3, -8):
        with pytest.raises(InputError, match="power of two"):
            check_sobol_n(bad)



def _salib_delta(x: np.ndarray, y: np.ndarray, seed: int, resamples: int) -> dict:
    import contextlib
    import io
    import warnings

    from SALib.analyze import delta as delta_analyze
    with warnings.catch_warnings(record=True), contextlib.redirect_stdout(io.StringIO()):
        return delta_analyze.analyze({"num_vars": x.shape[1], "names": list(NAMES[:x.shape[1]]),
                                      "bounds": [[0.0, 1.0]] * x.shape[1]}, x, y,
                                     num_resamples=resamples, seed=seed)


@pytest.mark.parametrize("low", [0.1, -np.pi])
def test_delta_rows_are_salibs_numbers(low):
    """delta_indices' vectorised densities (issue 22) give SALib's delta.analyze to rounding, with
    SALib's resamples: inputs > 0 as the drivers' (the fast path), and inputs with values <= 0
    (SALib's "step" delta draws too: SALib itself runs)."""
    rng = np.random.default_rng(11)
    x = rng.uniform(low, np.pi, size=(700, 3))
    y = ishigami(x)
    rows = delta_indices({n: (low, np.pi) for n in NAMES}, NAMES, x, y, seed=3, resamples=12)
    ref = _salib_delta(x, y, seed=3, resamples=12)
    key = "delta_raw" if "delta_raw" in ref else "delta"
    for i, row in enumerate(rows):
        assert row["delta"] == pytest.approx(ref[key][i], rel=1e-12)
        assert row["delta_high"] - row["delta"] == pytest.approx(ref[f"{key}_conf"][i], rel=1e-9)
        assert row["S1"] == pytest.approx(ref["S1"][i], rel=1e-12)
        assert row["S1_high"] - row["S1"] == pytest.approx(ref["S1_conf"][i], rel=1e-9)
    assert len({row["delta"] for row in rows}) == 3  # three inputs, three different numbers
