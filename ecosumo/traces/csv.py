"""Reader for speed-cycle CSV files: ``time_s,speed_mps``, optionally ``elevation_m`` or ``grade``.

The EPA dynamometer schedules in ``data/cycles`` are in this form (1 Hz, speed in m/s). An
``elevation_m`` column (elevation at each sample) or a ``grade`` column (rise/run at each sample)
becomes an elevation profile against the trace's own distance (trapezoidal integral of speed);
grade is integrated to elevation along that distance. The reader converts, checks and returns; it
never smooths or resamples (see :mod:`ecosumo.traces.clean` and :mod:`ecosumo.traces.resample`).

The sample checks shared by every reader (:func:`check_samples`) live here too.
"""

from __future__ import annotations

import csv
import os
from pathlib import Path

import numpy as np

from ecosumo.errors import InputError
from ecosumo.traces.trace import Trace

#: Speeds above this [m/s] (324 km/h) are not a road vehicle: the file is wrong, not the car.
ABSURD_SPEED_M_S = 90.0
#: Grades beyond this (rise/run) are not a road: the column is wrong (e.g. percent, not fraction).
ABSURD_GRADE = 0.5

REQUIRED_COLUMNS = ("time_s", "speed_mps")


def check_samples(where: str, time_s: np.ndarray, speed_m_s: np.ndarray,
                  labels: list[str] | None = None) -> None:
    """Raise :class:`InputError` for samples no trace may have.

    Parameters
    ----------
    where : str
        The file, for the message.
    time_s, speed_m_s : ndarray [s], [m/s]
        Sample times and speeds.
    labels : list of str, optional
        Per-sample location for messages (``"line 17"``, ``"point 3"``); default ``"sample i"``.

    Raises
    ------
    InputError
        Fewer than two samples, NaN/inf, times not strictly increasing (duplicate or going back),
        negative speed, or speed above :data:`ABSURD_SPEED_M_S`.
    """
    def at(i: int) -> str:
        return f"{where}, {labels[i] if labels else f'sample {i + 1}'}"

    if time_s.size < 2:
        raise InputError(where, f"only {time_s.size} sample(s); a trace needs at least two",
                         "give a file with a time series")
    for name, arr in (("time", time_s), ("speed", speed_m_s)):
        bad = np.flatnonzero(~np.isfinite(arr))
        if bad.size:
            raise InputError(at(int(bad[0])), f"{name} is not a finite number ({arr[bad[0]]})",
                             "remove or repair the sample")
    dt = np.diff(time_s)
    bad = np.flatnonzero(dt <= 0)
    if bad.size:
        i = int(bad[0]) + 1
        kind = "duplicate" if dt[i - 1] == 0 else "non-monotonic"
        raise InputError(at(i), f"{kind} time {time_s[i]:g} s after {time_s[i - 1]:g} s",
                         "times must strictly increase; sort the file or drop the repeated sample")
    bad = np.flatnonzero(speed_m_s < 0)
    if bad.size:
        raise InputError(at(int(bad[0])), f"negative speed {speed_m_s[bad[0]]:g} m/s",
                         "speeds are magnitudes; fix the sample")
    bad = np.flatnonzero(speed_m_s > ABSURD_SPEED_M_S)
    if bad.size:
        raise InputError(at(int(bad[0])),
                         f"absurd speed {speed_m_s[bad[0]]:g} m/s (> {ABSURD_SPEED_M_S:g} m/s)",
                         "speed_mps must be in m/s; check the unit")


def profile_from_samples(distance_m: np.ndarray, elevation_m: np.ndarray
                         ) -> tuple[np.ndarray, np.ndarray]:
    """Elevation profile on strictly increasing distance from per-sample values.

    Samples at the same distance (standing still) are merged into one point, their elevation
    averaged, so the profile has no vertical steps.
    """
    keys, inverse = np.unique(distance_m, return_inverse=True)
    z = np.bincount(inverse, weights=elevation_m) / np.bincount(inverse)
    return keys, z


def elevation_from_grade(distance_m: np.ndarray, grade: np.ndarray) -> np.ndarray:
    """Elevation [m] (0 at the start) by trapezoidal integration of grade over distance [m]."""
    dz = 0.5 * (grade[1:] + grade[:-1]) * np.diff(distance_m)
    return np.concatenate([[0.0], np.cumsum(dz)])


def _read_rows(path: Path) -> tuple[list[str], list[list[str]], list[int]]:
    where = str(path)
    try:
        with open(path, newline="", encoding="utf-8-sig") as fh:
            reader = csv.reader(fh)
            header = next(reader, None)
            rows, lines = [], []
            for row in reader:
                if not row or all(not c.strip() for c in row):
                    continue
                rows.append(row)
                lines.append(reader.line_num)
    except FileNotFoundError:
        raise InputError(where, "file not found", "check the path") from None
    except (UnicodeDecodeError, csv.Error) as exc:
        raise InputError(where, f"not a readable CSV file ({exc})") from None
    if header is None:
        raise InputError(where, "empty file", "give a CSV with a header time_s,speed_mps")
    return [h.strip() for h in header], rows, lines


def read_columns(path: Path, required: tuple[str, ...], optional: tuple[str, ...] = ()
                 ) -> tuple[dict[str, np.ndarray], list[int]]:
    """Numeric columns of a CSV file by name, with the file line of each row.

    Raises :class:`InputError` naming the file and line for an empty file, a missing column, a
    short row or a value that is not a number.
    """
    where = str(path)
    header, rows, lines = _read_rows(path)
    missing = [c for c in required if c not in header]
    if missing:
        raise InputError(where, f"missing column(s) {', '.join(missing)}; the header is "
                         f"{','.join(header)}", f"the file needs columns {','.join(required)}")
    if not rows:
        raise InputError(where, "no data rows after the header", "give at least two samples")
    wanted = [c for c in required + optional if c in header]
    idx = {c: header.index(c) for c in wanted}
    out = {c: np.empty(len(rows)) for c in wanted}
    for k, (row, line) in enumerate(zip(rows, lines)):
        for c, j in idx.items():
            if j >= len(row):
                raise InputError(f"{where}, line {line}", f"row has no value for column {c}",
                                 "every row needs every column")
            cell = row[j].strip()
            try:
                out[c][k] = float(cell) if cell else np.nan
            except ValueError:
                raise InputError(f"{where}, line {line}",
                                 f"column {c} is not a number: {cell!r}") from None
    return out, lines


def read_cycle_csv(path: str | os.PathLike, *, name: str | None = None) -> Trace:
    """Read a ``time_s,speed_mps`` CSV (optionally with ``elevation_m`` or ``grade``) as a Trace.

    Parameters
    ----------
    path : path
        The CSV file. Times in s (shifted so the first is 0), speeds in m/s.
    name : str, optional
        Trace name (default: the file stem, e.g. ``"udds"``).

    Returns
    -------
    Trace
        ``meta`` holds ``start`` (None: cycles have no clock time), ``t0_s`` (the file's first
        time), ``columns`` and ``elevation_source`` (``"elevation_m"``, ``"grade"`` or None).

    Raises
    ------
    InputError
        Empty file, missing column, bad number, NaN, duplicate or non-monotonic time, negative or
        absurd speed, both ``elevation_m`` and ``grade`` given, or absurd grade; the message names
        the file and line.
    """
    path = Path(path)
    where = str(path)
    cols, lines = read_columns(path, REQUIRED_COLUMNS, ("elevation_m", "grade"))
    labels = [f"line {n}" for n in lines]
    time_s, speed = cols["time_s"], cols["speed_mps"]
    check_samples(where, time_s, speed, labels)
    if "elevation_m" in cols and "grade" in cols:
        raise InputError(where, "both elevation_m and grade columns", "give one of them")
    trace = Trace(name=name or path.stem, time_s=time_s - time_s[0], speed_m_s=speed, source=where)
    profile_d = profile_z = None
    source = None
    for col in ("elevation_m", "grade"):
        if col not in cols:
            continue
        values = cols[col]
        bad = np.flatnonzero(~np.isfinite(values))
        if bad.size:
            raise InputError(f"{where}, {labels[bad[0]]}", f"{col} is empty or not finite",
                             f"give {col} on every row or drop the column")
        if col == "grade":
            bad = np.flatnonzero(np.abs(values) > ABSURD_GRADE)
            if bad.size:
                raise InputError(f"{where}, {labels[bad[0]]}",
                                 f"absurd grade {values[bad[0]]:g} (|grade| > {ABSURD_GRADE:g})",
                                 "grade is rise/run as a fraction, not percent")
            values = elevation_from_grade(trace.distance_m, values)
        profile_d, profile_z = profile_from_samples(trace.distance_m, values)
        source = col
    meta = {"start": None, "t0_s": float(time_s[0]), "columns": sorted(cols),
            "elevation_source": source, "repairs": {}, "repaired_gaps": 0}
    if profile_d is not None and profile_d.size < 2:
        profile_d = profile_z = None  # never moved: no profile to speak of
    return trace.replace(profile_distance_m=profile_d, profile_elevation_m=profile_z, meta=meta)
