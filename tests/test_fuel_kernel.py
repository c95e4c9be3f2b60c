"""The compiled trip sums (ecosumo.physics._fuel_kernel) against the numpy block path they
replace: the same bits, not merely close (issue 22: tables byte-identical).

``trip_fuel_l`` and ``trip_energy_kwh`` take the compiled pass when acceleration, grade and
elevation come as full [rows, steps] arrays or as scalar zeros, and the numpy blocks when a
profile is one row broadcast over the drivers; so the same values given both ways compare the
two paths through the public functions.
"""

from __future__ import annotations

import numpy as np
import pytest

from ecosumo.physics import _fuel_kernel
from ecosumo.physics.electric import trip_energy_kwh
from ecosumo.physics.fuel import trip_fuel_l
from ecosumo.vehicles.catalog import get_vehicle, load_vehicles

# steps: below numpy's 8-value leaf, one leaf, two leaves (a chunk row), the iterative split
STEPS = [1, 7, 8, 9, 127, 128, 129, 262, 1000, 14290]


def _drive(rows: int, steps: int, seed: int):
    """Speeds, accelerations, grades and elevations with the cases that select a branch: at
    rest, below the regeneration cut-off, braking (negative power), hills up and down."""
    rng = np.random.default_rng(seed)
    v = rng.uniform(0.0, 35.0, (rows, steps))
    v[:, ::5] = 0.0
    v[:, 1::7] = rng.uniform(0.0, 2.5, v[:, 1::7].shape)
    a = rng.normal(0.0, 2.0, (rows, steps))
    grade = rng.uniform(-0.08, 0.08, (rows, steps))
    elev = rng.uniform(-50.0, 2500.0, (rows, steps))
    return v, a, grade, elev


@pytest.mark.parametrize("steps", STEPS)
def test_compiled_fuel_sums_are_the_numpy_blocks_bits(steps):
    car = get_vehicle("accord_table2")
    v, a, grade, elev = _drive(5, steps, steps)
    assert _fuel_kernel.kernel_inputs(v, a, grade, elev) is not None  # compiled path
    assert _fuel_kernel.kernel_inputs(v[:1], a[:1], grade[0], elev[0]) is None  # numpy path
    compiled = trip_fuel_l(v, a, 0.1, vehicle=car, grade=grade, elevation_m=elev)
    for i in range(v.shape[0]):
        numpy_path = trip_fuel_l(v[i:i + 1], a[i:i + 1], 0.1, vehicle=car, grade=grade[i],
                                 elevation_m=elev[i])
        assert compiled[i] == numpy_path[0], i
    flat = trip_fuel_l(v, a, 0.1, vehicle=car)  # scalar zeros: the kernel's flat road
    assert np.array_equal(flat, trip_fuel_l(v, a, 0.1, vehicle=car, grade=np.zeros(steps)))


@pytest.mark.parametrize("steps", STEPS)
def test_compiled_battery_sums_are_the_numpy_blocks_bits(steps):
    evs = [name for name, car in load_vehicles().items() if car.electric is not None]
    assert evs
    v, a, grade, elev = _drive(4, steps, 1000 + steps)
    for name in evs:
        car = get_vehicle(name)
        compiled = trip_energy_kwh(v, a, 0.1, vehicle=car, grade=grade, elevation_m=elev)
        for i in range(v.shape[0]):
            numpy_path = trip_energy_kwh(v[i:i + 1], a[i:i + 1], 0.1, vehicle=car,
                                         grade=grade[i], elevation_m=elev[i])
            assert compiled[i] == numpy_path[0], (name, i)
        flat = trip_energy_kwh(v, a, 0.1, vehicle=car)
        assert np.array_equal(flat, trip_energy_kwh(v, a, 0.1, vehicle=car,
                                                    grade=np.zeros(steps)))


def test_pairwise_sum_is_numpys_summation_order():
    """Values whose sum depends on the order of additions: only numpy's own order agrees."""
    rng = np.random.default_rng(7)
    for n in [0, 1, 5, 8, 15, 16, 100, 128, 129, 256, 257, 1000, 4099, 70001]:
        x = rng.standard_normal(n) * 10.0 ** rng.integers(-8, 9, n)
        assert _fuel_kernel.pairwise_sum(x, 0, n) == x.sum(), n
        if n > 3:
            assert _fuel_kernel.pairwise_sum(x, 3, n - 3) == x[3:].sum(), n


@pytest.mark.parametrize("model", ["fuel", "energy"])
def test_row_lengths_are_each_rows_slice_alone(model):
    """``lengths`` (a trip that ends inside a study's chunk, TripReducer._settle_pending):
    each row's value is the 1-D numpy path's on its first ``lengths[i]`` samples, whatever the
    rest of the row holds (NaN here), on a hilly road and a flat one."""
    if model == "fuel":
        fn, cars = trip_fuel_l, ["accord_table2", "f150_table2"]
    else:
        fn = trip_energy_kwh
        cars = [n for n, car in load_vehicles().items() if car.electric is not None]
    v, a, grade, elev = _drive(9, 256, 7)
    lengths = np.array([0, 1, 7, 8, 9, 128, 129, 200, 256])
    for i, k in enumerate(lengths):  # past a row's length: nothing that may be summed
        for x in (v, a, grade, elev):
            x[i, k:] = np.nan
    for name in cars:
        car = get_vehicle(name)
        hilly = fn(v, a, 0.1, vehicle=car, grade=grade, elevation_m=elev, lengths=lengths)
        flat = fn(v, a, 0.1, vehicle=car, lengths=lengths)
        for i, k in enumerate(lengths):
            assert hilly[i] == fn(v[i, :k], a[i, :k], 0.1, vehicle=car, grade=grade[i, :k],
                                  elevation_m=elev[i, :k]), (name, k)
            assert flat[i] == fn(v[i, :k], a[i, :k], 0.1, vehicle=car), (name, k)
        assert flat[0] == 0.0 and np.isfinite(hilly).all()


def test_row_lengths_refuse_what_they_cannot_mean():
    car = get_vehicle("accord_table2")
    v, a, _, _ = _drive(3, 20, 3)
    for bad in ([1, 2], [0, 5, 21], [-1, 2, 3], [1.0, 2.0, 3.0]):
        with pytest.raises(ValueError, match="lengths"):
            trip_fuel_l(v, a, 0.1, vehicle=car, lengths=np.array(bad))
    with pytest.raises(ValueError, match="lengths"):
        trip_fuel_l(v[0], a[0], 0.1, vehicle=car, lengths=np.array([3]))
    with pytest.raises(ValueError, match="lengths"):
        trip_fuel_l(v, a, 0.1, vehicle=car, mask=v > 1, lengths=np.array([1, 2, 3]))
