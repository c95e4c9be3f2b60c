"""Speed envelopes (Figs. 7-8): exact sums, so the same bits whatever the batching (QA F-DET-1)."""

from fractions import Fraction
from pathlib import Path

import numpy as np

from ecosumo.study.collect import collect
from ecosumo.study.simulate import plan_batches
from ecosumo.study.batch import run_batch
from ecosumo.study._reduction_kernel import envelope_columns, trip_scan
from ecosumo.study.reduction import (ENV_FRAC_BITS, ENV_MAX, N_SAMPLES, envelope_mean_std,
                                     fixed_point_sum, fixed_point_value)
from ecosumo.study.scenario import load_scenario

ROOT = Path(__file__).resolve().parent.parent


def test_fixed_point_sums_are_exact_and_independent_of_grouping():
    rng = np.random.default_rng(3)
    # speeds of every magnitude a study sees (0, creeping at 1e-9 m/s, 40 m/s)
    x = rng.choice([0.0, 1.0, 1e-9, 40.0], size=(30, 5)) * rng.random((30, 5))
    limbs = fixed_point_sum(x)
    # split into batches of 7 and 23 in another order: the same integers
    perm = rng.permutation(30)
    parts = fixed_point_sum(x[perm[:7]]) + fixed_point_sum(x[perm[7:]])
    assert np.array_equal(limbs, parts)
    # against the exact rational sum (Fraction): off only by the flooring to the grid,
    # at most one grid step 2**-81 per value
    for col in range(5):
        exact = sum(Fraction(v) for v in x[:, col])
        got = Fraction(fixed_point_value(limbs[:, col:col + 1])[0], 2 ** ENV_FRAC_BITS)
        assert 0 <= exact - got <= Fraction(30, 2 ** ENV_FRAC_BITS)


def test_mean_and_std_are_the_correctly_rounded_exact_values():
    # values on a 2**-20 grid are held exactly: mean and variance must be the correctly
    # rounded exact rationals (Fraction, by hand), bit for bit
    rng = np.random.default_rng(5)
    x = np.round(rng.random((11, 4)) * 30 * 2**20) / 2**20
    mean, std = envelope_mean_std(fixed_point_sum(x), fixed_point_sum(x * x), 11)
    for col in range(4):
        vals = [Fraction(v) for v in x[:, col]]
        m = sum(vals) / 11
        # the squares are the float squares (v * v rounded), as the reducer sums them
        var = sum(Fraction(v * v) for v in x[:, col]) / 11 - m * m
        assert mean[col] == float(m)
        assert std[col] == np.sqrt(float(var))


def _envelopes(tmp_path: Path, batch_size: int) -> dict:
    scenario = load_scenario(ROOT / "scenarios" / "quick.toml").with_overrides(
        drivers=24, batch_size=batch_size, engine="fast", step_s=1.0, compare_emissions=False)
    out = tmp_path / f"b{batch_size}"
    tasks = [t for t in plan_batches(scenario, out) if t.group == "train"]
    for task in tasks:
        run_batch(task)
    collect(scenario, out, tasks)
    return {p.stem: dict(np.load(p)) for p in sorted((out / "envelopes").glob("*.npz"))}


def test_envelopes_are_bit_identical_for_any_batch_size(tmp_path):
    small, whole = _envelopes(tmp_path, 6), _envelopes(tmp_path, 24)
    assert sorted(small) == sorted(whole) == ["highway", "local"]
    for traffic in small:
        a, b = small[traffic], whole[traffic]
        assert sorted(a) == sorted(b)
        for key in a:
            assert np.array_equal(a[key], b[key]), (traffic, key)
        # the sample drivers are the study's first N_SAMPLES, whatever the batching
        assert a["sample_driver"].tolist() == list(range(N_SAMPLES))
        assert int(a["n"]) == 24
        # the mean lies inside [min, max] at every step and is not all zero (a real run)
        assert np.all(a["v_min"] <= a["v_mean"]) and np.all(a["v_mean"] <= a["v_max"])
        assert a["v_mean"].max() > 10.0


def _numpy_trip_scan(v, x, prev_pos, first, at_rest, threshold):
    """TripReducer's trip-end scan as numpy array operations (the reference of the kernel)."""
    if at_rest:  # row j moved since row j-1
        in_trip = np.concatenate([prev_pos[:, None], x], axis=1)
        in_trip = in_trip[:, 1:] != in_trip[:, :-1]
    else:  # row j is driven at the threshold speed or faster
        in_trip = v >= threshold
    if first:
        in_trip[:, 0] = False  # row 0 is the insertion, no step
    last_col = in_trip.shape[1] - 1 - np.argmax(in_trip[:, ::-1], axis=1)
    return in_trip.any(axis=1), last_col, v.max(axis=1)


def test_compiled_chunk_scan_and_envelope_are_the_numpy_bits():
    """_reduction_kernel against the numpy operations it replaced: the same bits (signed
    zeros compared as bits too), the trip end of each rule and the limbs of fixed_point_sum."""
    rng = np.random.default_rng(11)
    for n, t in [(1, 1), (3, 1), (7, 5), (40, 262), (300, 17)]:
        v = rng.choice([0.0, -0.0, 0.05, 0.1, 1e-9, 40.0], size=(n, t)) * rng.random((n, t))
        v[rng.random((n, t)) < 0.3] = 0.1  # exactly at the threshold
        x = np.cumsum(v, axis=1) + rng.choice([0.0, 1.0], size=(n, 1))
        prev = x[:, 0] - rng.choice([0.0, 0.5], size=n)
        for first in (True, False):
            for at_rest in (True, False):
                found = np.empty(n, dtype=bool)
                last = np.empty(n, dtype=np.int64)
                top = np.empty(n)
                trip_scan(v, x, prev, first, at_rest, 0.1, found, last, top)
                ref = _numpy_trip_scan(v, x, prev, first, at_rest, 0.1)
                assert np.array_equal(found, ref[0])
                assert np.array_equal(last, ref[1])
                assert np.array_equal(top.view(np.int64), ref[2].view(np.int64))
        k, col0 = t + 3, 2
        v_min, v_max = np.full(k, 7.0), np.full(k, 7.0)
        v_sum, v_sq = np.zeros((3, k), dtype=np.int64), np.zeros((3, k), dtype=np.int64)
        assert envelope_columns(v, 2.0 ** (ENV_FRAC_BITS - 64), ENV_MAX, col0, v_min, v_max,
                                v_sum, v_sq)
        cols = slice(col0, col0 + t)
        assert np.array_equal(v_min[cols].view(np.int64), v.min(axis=0).view(np.int64))
        assert np.array_equal(v_max[cols].view(np.int64), v.max(axis=0).view(np.int64))
        assert np.array_equal(v_sum[:, cols], fixed_point_sum(v))
        assert np.array_equal(v_sq[:, cols], fixed_point_sum(v * v))
    bad = np.array([[1.0, np.nan], [2.0, 3.0]])
    assert not envelope_columns(bad, 2.0 ** (ENV_FRAC_BITS - 64), ENV_MAX, 0, np.empty(2),
                                np.empty(2), np.zeros((3, 2), dtype=np.int64),
                                np.zeros((3, 2), dtype=np.int64))


def test_the_reducer_refuses_what_fixed_point_sum_refuses():
    """The compiled envelope pass refuses a speed whose value or square is not finite or not
    below ENV_MAX (the sums would no longer be exact), as fixed_point_sum (the numpy reference)
    does for the same columns; a speed just inside is summed to fixed_point_sum's limbs."""
    import pytest

    from ecosumo.drivers import draw_uniform_drivers
    from ecosumo.engines import fast
    from ecosumo.engines.base import EngineConfig, iter_chunks
    from ecosumo.study.reduction import TripReducer
    from ecosumo.study.scenario import TABLE1_RANGES
    from ecosumo.traces.io import leader_trace
    from ecosumo.traces.trace import Trace
    from ecosumo.vehicles.catalog import get_vehicle

    trace = leader_trace({"name": "udds", "trace": str(ROOT / "data/cycles/udds.csv")}, 1.0)
    traj = fast.simulate(trace, draw_uniform_drivers(TABLE1_RANGES, np.arange(4), seed=2),
                         EngineConfig(step_s=1.0))
    flat = Trace("udds", traj.time_s, traj.leader_speed_m_s)
    car = {"car": get_vehicle("accord_table2")}
    inside = np.sqrt(ENV_MAX) * (1 - 1e-9)  # its square is below ENV_MAX
    for bad, refused in ((inside, False), (np.sqrt(ENV_MAX), True), (np.nan, True),
                         (np.inf, True), (-ENV_MAX, True)):
        red = TripReducer(flat, 4, traj.n_steps, car, envelope=True)
        chunks = iter_chunks(traj, 64, 1.0)
        red(next(chunks))
        chunk = next(chunks)
        chunk.speed_m_s[2, 5] = bad
        v = chunk.speed_m_s.copy()
        if refused:  # the column the reference refuses: the speeds, or only their squares
            column = v if not np.isfinite(bad) or abs(bad) >= ENV_MAX else v * v
            with pytest.raises(ValueError, match="envelope values must be finite"):
                fixed_point_sum(column)
            with pytest.raises(ValueError, match="envelope values must be finite"):
                red(chunk)
        else:
            red(chunk)
            cols = slice(chunk.start, chunk.stop)
            assert np.array_equal(red.v_sum[:, cols], fixed_point_sum(v))
            assert np.array_equal(red.v_sq[:, cols], fixed_point_sum(v * v))
