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
import re
from pathlib import Path

import numpy as np

from ecosumo.errors import InputError
from ecosumo.traces.trace import Trace

#: Speeds above this [m/s] (324 km/h) are not a road vehicle: the file is wrong, not the car.
ABSURD_SPEED_M_S = 90.0
#: Grades beyond this (rise/run) are not a road: the column is wrong (e.g. percent, not fraction).
ABSURD_GRADE = 0.5

REQUIRED_COLUMNS = ("time_s", "speed_mps")
#: A cycle CSV whose top speed exceeds this [m/s] (162 km/h) is refused: no dynamometer
#: schedule goes that fast (US06, the fastest EPA cycle, peaks at 35.9 m/s), and it is what a
#: file in mph or km/h under a ``speed_mps`` header looks like (the UDDS in mph peaks at 56.7).
MAX_CYCLE_SPEED_M_S = 45.0
#: A run of at most this many samples above :data:`MAX_CYCLE_SPEED_M_S`, between samples below
#: it, is a glitch (one bad reading: removed, named, counted), not a column in another unit,
#: as long as such samples are at most :data:`MAX_GLITCH_SHARE` of the file: a UDDS in mph has
#: 103 "m/s" above 45 (7.5 % of it, in runs of up to 64), an 89 m/s typo in the m/s UDDS one.
#: (A file of fewer than 100 samples has no glitch: too short to tell one from a unit.)
MAX_GLITCH_RUN = 3
MAX_GLITCH_SHARE = 0.01
#: Plausible elevations [m]: the Dead Sea shore road (-430 m) to the highest roads (~5,800 m).
ELEVATION_RANGE_M = (-500.0, 9_000.0)
#: Most data rows a trace file may have (10 days at 1 Hz); ``ECOSUMO_MAX_TRACE_ROWS`` lifts it.
MAX_TRACE_ROWS = 1_000_000
#: A number as written in a trace file: no digit separators ("5_0" is not 50), no words.
#: (nan and inf are numbers here: the sample checks then name them as not finite.)
_NUMBER = re.compile(r"^[+-]?((\d+\.?\d*|\.\d+)([eE][+-]?\d+)?|nan|inf|infinity)$", re.IGNORECASE)


def max_trace_rows() -> int:
    """:data:`MAX_TRACE_ROWS`, or the ``ECOSUMO_MAX_TRACE_ROWS`` environment variable."""
    raw = os.environ.get("ECOSUMO_MAX_TRACE_ROWS")
    if raw is None:
        return MAX_TRACE_ROWS
    if not raw.strip().isdigit() or int(raw) < 2:
        raise InputError("ECOSUMO_MAX_TRACE_ROWS", f"must be a whole number >= 2, got {raw!r}")
    return int(raw)


def parse_number(cell: str, where: str, column: str) -> float:
    """A number of a trace file (empty -> NaN); InputError for anything else, "5_0" included."""
    cell = cell.strip()
    if not cell:
        return float("nan")
    if not _NUMBER.match(cell):
        raise InputError(where, f"column {column} is not a number: {cell!r}",
                         "write plain decimals like 12.5 or 1e3")
    return float(cell)


def check_elevation(where: str, elevation_m: np.ndarray, labels: list[str] | None = None) -> None:
    """InputError for an elevation outside :data:`ELEVATION_RANGE_M` (a wrong unit or a typo)."""
    lo, hi = ELEVATION_RANGE_M
    bad = np.flatnonzero((elevation_m < lo) | (elevation_m > hi))
    if bad.size:
        at = labels[bad[0]] if labels else f"sample {bad[0] + 1}"
        raise InputError(f"{where}, {at}", f"elevation {elevation_m[bad[0]]:g} m is not on "
                         f"Earth's roads ({lo:g} .. {hi:g} m)", "check the value and its unit (m)")


def check_cycle_speed(where: str, speed_m_s: np.ndarray, labels: list[str]) -> None:
    """InputError for a cycle whose speeds look like mph or km/h (see MAX_CYCLE_SPEED_M_S)."""
    k = int(np.argmax(speed_m_s))
    if speed_m_s[k] > MAX_CYCLE_SPEED_M_S:
        v = speed_m_s[k]
        raise InputError(f"{where}, {labels[k]}",
                         f"speed_mps peaks at {v:g} m/s ({v * 3.6:.0f} km/h), more than a drive "
                         f"cycle's {MAX_CYCLE_SPEED_M_S:g} m/s: is the column in mph "
                         f"({v * 0.44704:.1f} m/s) or km/h ({v / 3.6:.1f} m/s)?",
                         "convert it to m/s (mph x 0.44704, km/h / 3.6)")


def speed_glitches(speed_m_s: np.ndarray, limit_m_s: float) -> np.ndarray | None:
    """Samples above ``limit_m_s`` that are lone glitches (:data:`MAX_GLITCH_RUN`), as a mask;
    None when they are too many or too long a run to be glitches (the unit is wrong)."""
    high = speed_m_s > limit_m_s
    if high.sum() > MAX_GLITCH_SHARE * speed_m_s.size:  # a short file: no telling
        return None
    edges = np.diff(np.concatenate([[0], high.astype(int), [0]]))
    starts, ends = np.flatnonzero(edges == 1), np.flatnonzero(edges == -1)
    return high if np.all(ends - starts <= MAX_GLITCH_RUN) else None


def check_samples(where: str, time_s: np.ndarray, speed_m_s: np.ndarray,
                  labels: list[str] | None = None,
                  columns: tuple[str, str] | None = None) -> None:
    """Raise :class:`InputError` for samples no trace may have.

    Parameters
    ----------
    where : str
        The file, for the message.
    time_s, speed_m_s : ndarray [s], [m/s]
        Sample times and speeds.
    labels : list of str, optional
        Per-sample location for messages (``"line 17"``, ``"point 3"``); default ``"sample i"``.
    columns : (str, str), optional
        The file's names of the time and speed columns (``("time_s", "speed_mps")``), named in
        the message of a value that is not a finite number (a CSV's empty or ``nan`` cell).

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
    for k, (name, arr) in enumerate((("time", time_s), ("speed", speed_m_s))):
        bad = np.flatnonzero(~np.isfinite(arr))
        if bad.size:
            value = arr[bad[0]]
            if columns is None:
                raise InputError(at(int(bad[0])), f"{name} is not a finite number ({value})",
                                 "remove or repair the sample")
            raise InputError(at(int(bad[0])), f"{name} is not a finite number: column "
                             f"{columns[k]} is "
                             + ("empty or nan" if np.isnan(value) else f"{value}"),
                             f"write the measured value in {columns[k]}, or delete the row")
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
    if bad.size:  # the file's own speed column, or none: a logger's mph, a GPX has no speed
        raise InputError(at(int(bad[0])),
                         f"absurd speed {speed_m_s[bad[0]]:g} m/s (> {ABSURD_SPEED_M_S:g} m/s)",
                         f"{columns[1]} must be in m/s; check the unit" if columns else
                         "check the sample and the unit of the file's speeds")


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


def _too_long(where: str, limit: int) -> InputError:
    return InputError(where, f"more than {limit:,} data rows (at 1 Hz, {limit / 86400:.0f} days)",
                      "cut the file to the trips you need, or raise the limit with "
                      "ECOSUMO_MAX_TRACE_ROWS")


def _too_many_lines(path: Path, limit: int) -> bool:
    """Whether the file has more than ``limit`` + 1 lines (header), counted in binary chunks and
    stopped as soon as it has: a 10-million-row file is refused in a fraction of a second."""
    n = 0
    try:
        with open(path, "rb") as fh:
            while chunk := fh.read(1 << 20):
                n += chunk.count(b"\n")
                if n > limit + 1:
                    return True
    except OSError:
        return False  # the reader below says what is wrong
    return False


def _read_rows(path: Path, required: tuple[str, ...]
               ) -> tuple[list[str], list[list[str]], list[int]]:
    where = str(path)
    if _too_many_lines(path, max_trace_rows()):
        raise _too_long(where, max_trace_rows())
    try:
        with open(path, newline="", encoding="utf-8-sig") as fh:
            reader = csv.reader(fh)
            header = next(reader, None)
            rows, lines = [], []
            limit = max_trace_rows()
            for row in reader:
                if not row or not "".join(row).strip():  # a blank line, or only commas
                    continue
                rows.append(row)
                lines.append(reader.line_num)
                if len(rows) > limit:
                    raise _too_long(where, limit)
    except FileNotFoundError:
        raise InputError(where, "file not found", "check the path") from None
    except (UnicodeDecodeError, csv.Error) as exc:
        raise InputError(where, f"not a readable CSV file ({exc})") from None
    except OSError as exc:  # a folder, no permission, ...
        raise InputError(where, f"cannot read the file ({exc.strerror or exc})") from None
    header = [h.strip() for h in header or []]
    if not any(header):
        fix = f"the first line must be the header {','.join(required)}, then one row per sample"
        if not rows:
            blank = "only blank lines" if path.stat().st_size else "0 bytes"
            raise InputError(where, f"empty file ({blank}): no header, no rows", fix)
        raise InputError(where, "line 1 is blank, not the header", fix)
    if all(_is_number(h) for h in header):  # "0,10": before "column(s) 0 appear more than once"
        raise InputError(where, f"no header row: line 1 holds numbers ({','.join(header)}), not "
                         "column names", "add a first line naming the columns: "
                         f"{','.join(required)} for a cycle, time_s,speed_m_s,"
                         "leader_speed_m_s,gap_m for car following")
    dupes = sorted({h for h in header if header.count(h) > 1 and h})
    if dupes:
        raise InputError(where, f"column(s) {', '.join(dupes)} appear more than once in the "
                         "header", "keep one column of each name")
    return header, rows, lines


def _is_number(cell: str) -> bool:
    try:
        float(cell)
    except ValueError:
        return False
    return True


def read_columns(path: Path, required: tuple[str, ...], optional: tuple[str, ...] = (), *,
                 text: tuple[str, ...] = ()) -> tuple[dict[str, np.ndarray | list[str]], list[int]]:
    """Numeric columns of a CSV file by name, with the file line of each row.

    ``text`` names columns returned as their cells (stripped strings, a list) instead, when the
    header has them (the caller says what a missing one means), read in the same pass.

    Raises :class:`InputError` naming the file and line for an empty file, a missing column, a
    short row or a value that is not a number.
    """
    where = str(path)
    header, rows, lines = _read_rows(path, required)
    missing = [c for c in required if c not in header]
    if missing:
        fix = f"the file needs columns {','.join(required)}"
        if required == REQUIRED_COLUMNS and any("gap" in h or "leader" in h for h in header):
            fix = ("it looks like a car-following record (a leader's speed, a gap): fit it with "
                   "`ecosumo driver fit` (time_s,speed_m_s,leader_speed_m_s,gap_m); a leader "
                   f"trace needs {','.join(required)}")
        raise InputError(where, f"missing column(s) {', '.join(missing)}; the header is "
                         f"{','.join(header)}", fix)
    if not rows:
        raise InputError(where, f"no data rows after the header ({','.join(header)}): the file "
                         "holds no samples", "give at least two samples, one row each below "
                         "the header")
    wanted = [c for c in required + optional + text if c in header]
    idx = {c: header.index(c) for c in wanted}
    width = max(idx.values()) + 1
    out: dict = {}
    if all(len(row) >= width for row in rows):
        out = {c: [row[j].strip() for row in rows] for c, j in idx.items()}
        if all(all(map(_NUMBER.match, out[c])) for c in idx if c not in text):
            # every cell a number (an empty cell or "5_0" does not match): numpy converts them
            return {c: v if c in text else np.array(v, dtype=float) for c, v in out.items()}, lines
    # a short row, an empty cell or a bad one: row by row, so the first in the file is named
    out = {c: [] if c in text else np.empty(len(rows)) for c in wanted}
    for k, (row, line) in enumerate(zip(rows, lines)):
        for c, j in idx.items():
            if j >= len(row):
                raise InputError(f"{where}, line {line}", f"row has no value for column {c}",
                                 "every row needs every column")
            if c in text:
                out[c].append(row[j].strip())
            else:
                out[c][k] = parse_number(row[j], f"{where}, line {line}", c)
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
        time), ``columns``, ``elevation_source`` (``"elevation_m"``, ``"grade"`` or None) and
        ``notes``: one per lone speed glitch removed (:func:`speed_glitches`; line, time, value;
        counted as ``repairs["speed_glitches_removed"]``).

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
    glitch = speed_glitches(speed, MAX_CYCLE_SPEED_M_S)
    if glitch is None:  # the whole column: a unit
        check_samples(where, time_s, speed, labels, columns=REQUIRED_COLUMNS)
        check_cycle_speed(where, speed, labels)
        glitch = np.zeros(speed.size, bool)
    else:  # lone bad readings are named and removed, the rest checked as always
        check_samples(where, time_s, np.where(glitch, 0.0, speed), labels,
                      columns=REQUIRED_COLUMNS)
    notes = [f"{labels[k]} (t = {time_s[k]:g} s): speed_mps {speed[k]:g} m/s, a lone glitch "
             f"above a drive cycle's {MAX_CYCLE_SPEED_M_S:g} m/s, removed"
             for k in np.flatnonzero(glitch)]
    if glitch.any():
        cols = {c: v[~glitch] for c, v in cols.items()}
        labels = [lab for lab, bad in zip(labels, glitch) if not bad]
        time_s, speed = cols["time_s"], cols["speed_mps"]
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
        else:
            check_elevation(where, values, labels)
        profile_d, profile_z = profile_from_samples(trace.distance_m, values)
        source = col
    meta = {"start": None, "t0_s": float(time_s[0]), "columns": sorted(cols),
            "elevation_source": source, "repaired_gaps": 0, "notes": notes,
            "repairs": {"speed_glitches_removed": len(notes)} if notes else {}}
    if profile_d is not None and profile_d.size < 2:
        profile_d = profile_z = None  # never moved: no profile to speak of
    return trace.replace(profile_distance_m=profile_d, profile_elevation_m=profile_z, meta=meta)
