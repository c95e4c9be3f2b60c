"""ecosumo's numpy PHEMlight5 fuel model against libsumo 1.28 itself, bit for bit.

The reference is the replay of ecosumo.emissions (``sumo_fuel_rates``): each trajectory driven in
libsumo and ``vehicle.getFuelConsumption`` / ``getAcceleration`` / ``getSlope`` read after every
step, for class PHEMlight5/PC_EU4_G. Trajectories:

- IDM followers of real traces: the Bremen GPS commute (1 s steps; uphill, downhill, coasting,
  idling) and the EPA UDDS (0.1 s steps, flat), Table 1 drivers plus two corners of Table 1.
- Designed probes on the Bremen road, driven by SUMO like any trajectory: accelerations placed
  within about 1e-4 m/s2 of the coasting threshold (they tell the grade conventions apart), and
  acceleration bursts beyond what the engine can deliver (SUMO then limits the acceleration).

Exact equality is the point: the native model is claimed to be SUMO's, not an approximation.
"""

from __future__ import annotations

import json
import math
import shutil
from pathlib import Path

import numpy as np
import pytest

from ecosumo import emissions as em
from ecosumo.drivers import draw_uniform_drivers
from ecosumo.engines import fast
from ecosumo.engines.base import LEADER_DEPART_POS_M, Drivers, EngineConfig
from ecosumo.errors import InputError
from ecosumo.scenario import TABLE1_RANGES
from ecosumo.sumo_models.phemlight5 import PHEMlight5Model, _libm_pow_int
from ecosumo.traces.io import leader_trace

DATA = Path(__file__).resolve().parent.parent / "data"
CLASS = "PHEMlight5/PC_EU4_G"
BREMEN = ("bremen", "gps/bremen_2020-03-25.gpx")


@pytest.fixture(scope="module")
def model() -> PHEMlight5Model:
    return PHEMlight5Model.load(CLASS.split("/", 1)[1])


def tan_equiv(slope_deg):
    """The slope whose sine is tan(slope): a threshold with a tan(slope) grade."""
    return np.degrees(np.arcsin(np.tan(np.radians(slope_deg))))


def followers(name: str, rel: str, step_s: float):
    trace = leader_trace({"name": name, "trace": str(DATA / rel)}, step_s)
    d = draw_uniform_drivers(TABLE1_RANGES, np.arange(3), seed=2)
    # plus two corners of Table 1: the strongest accelerator with hard brakes and the weakest
    # with gentle brakes, both at the shortest headway and standstill gap
    drivers = Drivers(np.r_[d.a_m_s2, 2.0, 0.2], np.r_[d.b_m_s2, 3.0, 1.0],
                      np.r_[d.T_s, 0.8, 0.8], np.r_[d.s0_m, 1.0, 1.0], np.arange(5))
    return trace, fast.simulate(trace, drivers, EngineConfig(step_s=step_s))


def sumo(trace, speed, step_s, net_dir, position=None):
    """SUMO's record for speeds [N, T] (positions by SUMO's update x += v dt unless given)."""
    if position is None:
        # the running sum in SUMO's order
        lane = np.empty_like(speed)
        lane[:, 0] = LEADER_DEPART_POS_M
        for k in range(1, speed.shape[1]):
            lane[:, k] = lane[:, k - 1] + speed[:, k] * step_s
        position = lane - LEADER_DEPART_POS_M
    return em.sumo_fuel_rates((speed, position), trace, [CLASS], step_s=step_s,
                              net_dir=net_dir)[CLASS]


@pytest.fixture(scope="module", params=[(*BREMEN, 1.0), ("udds", "cycles/udds.csv", 0.1)],
                ids=["bremen-1s", "udds-0.1s"])
def replay(request, tmp_path_factory):
    name, rel, step_s = request.param
    trace, traj = followers(name, rel, step_s)
    rec = em.sumo_fuel_rates(traj, trace, [CLASS], step_s=step_s,
                             net_dir=tmp_path_factory.mktemp("nets"))[CLASS]
    return trace, traj, rec


def test_followers_equal_sumo_bit_for_bit(model, replay):
    trace, traj, rec = replay
    v, a, slope, want = traj.speed_m_s, rec["accel_m_s2"], rec["slope_deg"], rec["fuel_mg_s"]
    got = model.fuel_mg_s(v, a, slope)  # every row, the insertion row 0 included
    assert np.array_equal(got, want), np.abs(got - want).max()
    # the data exercise every branch: idling (v = 0 and 0 < v <= 0.5 m/s), coasting zeros,
    # burning, and below 10 km/h the scaled-down coasting threshold
    moving = v > 0.5
    assert ((v == 0) & (want > 0)).any() and ((v > 0) & ~moving).any()
    assert (moving & (want == 0)).sum() > 100 and (want > 0).sum() > 100
    assert (moving & (v < 10 / 3.6) & (want == 0)).any()
    if trace.name == "bremen":  # real grade: uphill and downhill, coasting downhill
        assert slope.max() > 2.0 and slope.min() < -2.0  # degrees
        assert (moving & (slope < 0) & (want == 0)).sum() > 100


def test_coasting_threshold_uses_sin_of_slope(model, tmp_path_factory):
    """Probes within ~1e-4 m/s2 of the threshold: SUMO agrees on every step, and the probes
    are close enough that a tan(slope) grade (or the slope in degrees read as percent, as in
    the power) would put many of them on the other side."""
    trace = leader_trace({"name": BREMEN[0], "trace": str(DATA / BREMEN[1])}, 1.0)
    net_dir = tmp_path_factory.mktemp("nets")
    base = np.array([4.0, 8.0, 12.0, 16.0, 20.0, 25.0, 30.0])  # m/s
    steps = 700
    flat = np.repeat(base[:, None], steps, axis=1)
    slope_seen = sumo(trace, flat, 1.0, net_dir)["slope_deg"]  # pass 1: where the slopes are
    rng = np.random.default_rng(4)
    speed = flat.copy()
    for k in range(1, steps, 2):  # odd steps probe, even steps return to the base speed
        s = slope_seen[:, k]
        a = np.full(base.size, -0.4)
        for _ in range(6):  # the threshold is taken at the new speed v[k-1] + a dt
            v = speed[:, k - 1] + a
            d_sin = model.coasting_decel_m_s2(v, s)
            d_tan = model.coasting_decel_m_s2(v, tan_equiv(s))
            a = d_sin + (d_tan - d_sin) * 0.5
        width = np.maximum(np.abs(d_tan - d_sin), 1e-6)
        speed[:, k] = speed[:, k - 1] + a + rng.uniform(-1.5, 1.5, base.size) * width
    rec = sumo(trace, speed, 1.0, net_dir)
    v, a, s, want = speed, rec["accel_m_s2"], rec["slope_deg"], rec["fuel_mg_s"]
    got = model.fuel_mg_s(v, a, s)
    assert np.array_equal(got, want), np.abs(got - want).max()
    moving = v > 0.5
    coast_sin = a < model.coasting_decel_m_s2(v, s)
    coast_tan = a < model.coasting_decel_m_s2(v, tan_equiv(s))
    coast_pct = a < model.coasting_decel_m_s2(v, np.degrees(np.arcsin(s / 100)))
    assert np.array_equal(moving & coast_sin, want == 0)
    # tan would decide >= 20 probe steps differently (the count a weaker probe would miss)
    assert (moving & (coast_sin != coast_tan)).sum() >= 20
    assert (moving & (coast_sin != coast_pct)).sum() >= 100


def test_full_load_limits_acceleration(model, tmp_path_factory):
    """Bursts of 0.5-4 m/s2 from 0.6-30 m/s: where they exceed the full-load acceleration,
    SUMO computes the power with the limited acceleration; the native model agrees."""
    trace = leader_trace({"name": BREMEN[0], "trace": str(DATA / BREMEN[1])}, 1.0)
    base = np.array([0.6, 1.0, 2.0, 4.0, 8.0, 15.0, 22.0, 30.0])  # m/s
    steps = 300
    rng = np.random.default_rng(3)
    speed = np.repeat(base[:, None], steps, axis=1)
    for k in range(1, steps - 3, 4):  # one step up by A, three steps back down by A/3
        burst = rng.uniform(0.5, 4.0, base.size)
        for j in range(4):
            speed[:, k + j] = base + burst * (1 - j / 3)
    rec = sumo(trace, speed, 1.0, tmp_path_factory.mktemp("nets"))
    a, s, want = rec["accel_m_s2"], rec["slope_deg"], rec["fuel_mg_s"]
    got = model.fuel_mg_s(speed, a, s)
    assert np.array_equal(got, want), np.abs(got - want).max()
    limited = a > model.max_accel_m_s2(speed, s)
    assert limited.sum() > 100  # the limit was exercised, at low and high speed
    assert limited[base < 3].any() and limited[base > 20].any()


def test_scalars_and_broadcasting(model):
    v = np.array([0.0, 0.3, 5.0, 20.0, 30.0])
    rates = model.fuel_mg_s(v[:, None], np.array([-1.0, 0.0, 0.8]), 1.5)
    assert rates.shape == (5, 3)
    assert model.fuel_mg_s(20.0, 0.8, 1.5).shape == ()
    assert model.fuel_mg_s(20.0, 0.8, 1.5) == rates[3, 2]
    # idling (v <= 0.5 m/s): the idle row of PC_EU4_G_FC.csv, 10.187415005433 g/h per kW rated,
    # times the rated 84 kW, in mg/s (exact: the same operations as SUMO's)
    assert np.all(rates[:2] == 10.187415005433 * 84.0 / 3600 * 1000)
    assert model.fuel_type == "Gasoline"


def test_libm_pow_is_the_c_library_pow():
    """SUMO's std::pow is the C library's; numpy's power differs from it in the last bit."""
    rng = np.random.default_rng(0)
    x = np.r_[rng.uniform(0.0, 50.0, 100_000), rng.uniform(-2.0, 2.0, 20_000), 0.0, 1.0, 2.0]
    for exponent in (3, 4):
        want = np.array([math.pow(t, exponent) for t in x.tolist()])
        assert np.array_equal(_libm_pow_int(x, exponent), want), exponent


def test_unknown_class_names_directory_and_choices(model):
    with pytest.raises(InputError) as err:
        PHEMlight5Model.load("PC_EU9_X")
    message = str(err.value)
    assert "PC_EU9_X" in message and model.source in message and "PC_EU4_G" in message


@pytest.mark.parametrize("edit, problem", [
    (lambda veh: veh["VehicleData"].update(CalcType="BEV"), "not implemented"),
    (lambda veh: veh["TransmissionData"]["Transm"]["Speed"].reverse(), "increase strictly"),
])
def test_class_file_problems_are_input_errors(model, tmp_path, edit, problem):
    for path in Path(model.source).glob("PC_EU4_G*"):
        shutil.copy(path, tmp_path / path.name)
    veh_path = tmp_path / "PC_EU4_G.PHEMLight.veh"
    veh = json.loads(veh_path.read_text(encoding="utf-8-sig"))
    edit(veh)
    veh_path.write_text(json.dumps(veh))
    with pytest.raises(InputError, match=problem):
        PHEMlight5Model.load("PC_EU4_G", tmp_path)
    shutil.copy(Path(model.source) / veh_path.name, veh_path)  # the unedited copy loads
    assert PHEMlight5Model.load("PC_EU4_G", tmp_path).rated_power_kw == 84.0
