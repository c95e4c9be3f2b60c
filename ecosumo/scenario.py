"""Scenario files (``scenarios/*.toml``): loaded and validated once into frozen dataclasses.

A scenario is a design: traffic traces x vehicles, one population of drivers drawn from one seed.
The simulation depends on the traffic and the drivers only; every vehicle's fuel is computed on
the same trajectories. Paths are relative to the scenario file. Every key is checked: an unknown
key, a wrong type, an inverted range or a missing trace gets one InputError naming the key.
"""

from __future__ import annotations

import dataclasses
import os
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ecosumo.errors import InputError

#: Table 1 of the paper: the realistic range of each IDM parameter.
TABLE1_RANGES = {"a_m_s2": (0.2, 2.0), "b_m_s2": (1.0, 3.0), "T_s": (0.8, 2.0), "s0_m": (1.0, 3.0)}
PARAMETERS = tuple(TABLE1_RANGES)
ENGINES = ("sumo", "fast")


@dataclass(frozen=True)
class TrafficSpec:
    """One leader trace. ``select`` picks a trip of a multi-trip source (see traces.io)."""

    name: str
    trace: Path
    trip: int | None = None
    date: str | None = None
    period: str | None = None
    kind: str = ""  # free label, e.g. "local" or "highway" (the report groups by it)


@dataclass(frozen=True)
class AnalysisSpec:
    dcor_resamples: int = 499
    gpr_basis: str = "linear"
    gpr_kernel: str = "isotropic"
    gpr_folds: int = 5
    gpr_max_train: int = 2000
    test_drivers: int = 1000
    kl_bins: int = 30
    alpha: float = 0.05
    convergence_points: int = 20


@dataclass(frozen=True)
class Scenario:
    name: str
    path: Path
    seed: int
    drivers: int
    traffic: tuple[TrafficSpec, ...]
    vehicles: tuple[str, ...]
    engine: str = "sumo"
    step_s: float = 0.1
    v0_m_s: float = 38.0
    settle_s: float = 60.0
    batch_size: int = 250
    workers: int = 0  # 0: one per core
    ranges: dict = field(default_factory=lambda: dict(TABLE1_RANGES))
    max_distance_deviation_pct: float = 1.0
    max_travel_time_excess_pct: float = 10.0
    emission_classes: dict = field(default_factory=dict)  # vehicle -> tuple of SUMO classes
    compare_emissions: bool = True
    emission_drivers: int = 0  # compare on the first N drivers (0: all)
    analysis: AnalysisSpec = AnalysisSpec()

    def with_overrides(self, **changes: Any) -> "Scenario":
        changes = {k: v for k, v in changes.items() if v is not None}
        return dataclasses.replace(self, **changes)

    def to_dict(self) -> dict:
        """The resolved scenario, JSON-ready (goes into the manifest)."""
        def conv(x):
            if isinstance(x, Path):
                return str(x)
            if dataclasses.is_dataclass(x):
                return {k: conv(v) for k, v in dataclasses.asdict(x).items()}
            if isinstance(x, dict):
                return {k: conv(v) for k, v in x.items()}
            if isinstance(x, (list, tuple)):
                return [conv(v) for v in x]
            return x
        return {f.name: conv(getattr(self, f.name)) for f in dataclasses.fields(self)}


_STUDY_KEYS = {"name": str, "seed": int, "drivers": int, "engine": str, "step_s": float,
               "v0_m_s": float, "settle_s": float, "batch_size": int, "workers": int,
               "vehicles": list}
_TRAFFIC_KEYS = {"name": str, "trace": str, "trip": int, "date": str, "period": str, "kind": str}
_REQ_KEYS = {"max_distance_deviation_pct": float, "max_travel_time_excess_pct": float}
_ANALYSIS_KEYS = {f.name: type(f.default) for f in dataclasses.fields(AnalysisSpec)}
_TOP_KEYS = {"study", "drivers", "traffic", "requirement", "emissions", "analysis"}


def _check_type(where: str, key: str, value: Any, want: type) -> Any:
    if want is float and isinstance(value, int) and not isinstance(value, bool):
        return float(value)
    if not isinstance(value, want) or (want is not bool and isinstance(value, bool)):
        raise InputError(where, f"key {key!r} must be a {want.__name__}, got {value!r}")
    return value


def _table(where: str, name: str, data: dict, allowed: dict) -> dict:
    out = {}
    for key, value in data.items():
        if key not in allowed:
            raise InputError(where, f"unknown key {name}.{key}",
                             f"valid keys of [{name}]: {', '.join(sorted(allowed))}")
        out[key] = _check_type(where, f"{name}.{key}", value, allowed[key])
    return out


def load_scenario(path: str | os.PathLike) -> Scenario:
    """Read and validate a scenario TOML file."""
    path = Path(path)
    where = str(path)
    if not path.exists():
        raise InputError(where, "scenario file not found", "give a path to a scenarios/*.toml file")
    try:
        raw = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as exc:
        raise InputError(where, f"not valid TOML: {exc}") from None
    for key in raw:
        if key not in _TOP_KEYS:
            raise InputError(where, f"unknown table [{key}]", f"valid tables: {', '.join(sorted(_TOP_KEYS))}")
    if "study" not in raw:
        raise InputError(where, "missing table [study]", "add [study] with name, seed, drivers, vehicles")
    study = _table(where, "study", raw["study"], _STUDY_KEYS)
    for key in ("name", "seed", "drivers", "vehicles"):
        if key not in study:
            raise InputError(where, f"missing key study.{key}")
    if study["drivers"] < 2:
        raise InputError(where, f"study.drivers must be at least 2, got {study['drivers']}")
    if study.get("engine", "sumo") not in ENGINES:
        raise InputError(where, f"study.engine {study['engine']!r} unknown", f"use one of {', '.join(ENGINES)}")
    for key in ("step_s", "v0_m_s", "batch_size"):
        if key in study and study[key] <= 0:
            raise InputError(where, f"study.{key} must be positive, got {study[key]}")
    if study.get("settle_s", 0.0) < 0 or study.get("workers", 0) < 0:
        raise InputError(where, "study.settle_s and study.workers must not be negative")
    vehicles = tuple(_check_type(where, "study.vehicles[]", v, str) for v in study.pop("vehicles"))
    if not vehicles:
        raise InputError(where, "study.vehicles is empty", "name vehicles from data/vehicles.toml")
    _check_vehicles(where, vehicles)

    ranges = dict(TABLE1_RANGES)
    for key, value in raw.get("drivers", {}).get("ranges", {}).items():
        if key not in TABLE1_RANGES:
            raise InputError(where, f"unknown key drivers.ranges.{key}", f"valid: {', '.join(PARAMETERS)}")
        if (not isinstance(value, list) or len(value) != 2
                or not all(isinstance(v, (int, float)) for v in value)):
            raise InputError(where, f"drivers.ranges.{key} must be [low, high], got {value!r}")
        lo, hi = map(float, value)
        if not 0 < lo < hi:
            raise InputError(where, f"drivers.ranges.{key} = [{lo}, {hi}] is inverted or not positive",
                             "write [low, high] with 0 < low < high")
        ranges[key] = (lo, hi)
    for key in raw.get("drivers", {}):
        if key != "ranges":
            raise InputError(where, f"unknown key drivers.{key}", "only [drivers.ranges] is read")

    if not raw.get("traffic"):
        raise InputError(where, "no [[traffic]] tables", "add at least one [[traffic]] with name and trace")
    traffic = []
    for i, t in enumerate(raw["traffic"]):
        t = _table(where, f"traffic[{i}]", t, _TRAFFIC_KEYS)
        if "name" not in t or "trace" not in t:
            raise InputError(where, f"traffic[{i}] needs keys name and trace")
        trace = (path.parent / t["trace"]).resolve()
        if not trace.exists():
            raise InputError(where, f"traffic[{i}].trace: {trace} does not exist",
                             "paths are relative to the scenario file")
        traffic.append(TrafficSpec(name=t["name"], trace=trace, trip=t.get("trip"),
                                   date=t.get("date"), period=t.get("period"), kind=t.get("kind", "")))
    names = [t.name for t in traffic]
    if len(set(names)) != len(names):
        raise InputError(where, f"traffic names must be unique, got {names}")

    req = _table(where, "requirement", raw.get("requirement", {}), _REQ_KEYS)
    analysis = AnalysisSpec(**_table(where, "analysis", raw.get("analysis", {}), _ANALYSIS_KEYS))
    if analysis.gpr_basis not in ("none", "constant", "linear"):
        raise InputError(where, f"analysis.gpr_basis {analysis.gpr_basis!r} unknown",
                         "use none, constant or linear")

    emissions = raw.get("emissions", {})
    compare = True
    emission_drivers = 0
    classes: dict[str, tuple[str, ...]] = {}
    for key, value in emissions.items():
        if key == "compare":
            compare = _check_type(where, "emissions.compare", value, bool)
        elif key == "drivers":
            emission_drivers = _check_type(where, "emissions.drivers", value, int)
            if emission_drivers < 0:
                raise InputError(where, f"emissions.drivers must be >= 0, got {value}",
                                 "0 compares every driver")
        elif key == "classes":
            if not isinstance(value, dict):
                raise InputError(where, "emissions.classes must be a table vehicle = [classes]")
            for veh, cls in value.items():
                if veh not in vehicles:
                    raise InputError(where, f"emissions.classes.{veh}: not a vehicle of this study",
                                     f"study.vehicles is {list(vehicles)}")
                cls = tuple(_check_type(where, f"emissions.classes.{veh}[]", c, str) for c in cls)
                _check_classes(where, f"emissions.classes.{veh}", cls)
                classes[veh] = cls
        else:
            raise InputError(where, f"unknown key emissions.{key}",
                             "valid keys: compare, drivers, classes")
    return Scenario(path=path.resolve(), traffic=tuple(traffic), vehicles=vehicles, ranges=ranges,
                    emission_classes=classes, compare_emissions=compare, analysis=analysis,
                    emission_drivers=emission_drivers,
                    **study, **req)


def _check_vehicles(where: str, vehicles: tuple[str, ...]) -> None:
    from ecosumo.vehicles import load_vehicles

    known = load_vehicles()
    for v in vehicles:
        if v not in known:
            raise InputError(where, f"study.vehicles: unknown vehicle {v!r}",
                             f"known vehicles: {', '.join(sorted(known))}")


def _check_classes(where: str, key: str, classes: tuple[str, ...]) -> None:
    from ecosumo.emissions import validate_classes

    validate_classes(classes, f"{where}: {key}")
