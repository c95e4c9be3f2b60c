"""Reader for the CMAP 2007 Travel Tracker logger files (via NREL TSDC, as shipped in FASTSim).

A vehicle's directory holds one day file per day, ``YYYY-MM-DD.csv`` with columns ``timestamp``
(local time, 1 s), ``cycle_sec``, ``timestep`` (s since the previous row), ``speed_mph`` and
``accel_meters_ps``, and ``trips.csv`` with one row per trip (``start_ts``, ``end_ts``,
``distance_total`` in miles and many summary columns). Only ``timestamp`` and ``speed_mph`` are
used: ``cycle_sec`` wraps around (it is a 16-bit counter) and ``timestep`` repeats the timestamps.

A trip is every logged sample with ``start_ts <= timestamp <= end_ts``. Its missing seconds are
filled with :func:`ecosumo.traces.clean.fill_gaps` (zero while stationary, linear while moving;
counted in meta). Linear filling leaves the trapezoidal distance unchanged, and that distance is
what ``trips.csv`` reports: ``distance_total`` equals the trapezoidal integral of the logged speeds
with gaps bridged linearly.

A trip with a hole while moving longer than interpolation may bridge
(:data:`ecosumo.traces.clean.MAX_INTERPOLATED_GAP_S`, e.g. five minutes the logger lost) is set
aside, not read: its distance cannot match ``trips.csv`` and a study would refuse it anyway. The
other trips read; :attr:`Trips.set_aside` says which trip was set aside and why, and trip numbers
and day/period selections still count it, so ``--trip 17`` means the same trip either way.
"""

from __future__ import annotations

import csv
import datetime as dt
import functools
import hashlib
import os
import re
from pathlib import Path

import numpy as np

from ecosumo.errors import InputError
from ecosumo.physics.fuel import M_PER_MILE  # trips.csv gives miles (the exact conversion, once)
from ecosumo.traces.clean import MAX_INTERPOLATED_GAP_S, STATIONARY_SPEED_M_S, fill_gaps
from ecosumo.traces.csv import check_samples, parse_number, read_columns
from ecosumo.traces.trace import Trace

#: Exact conversion of the logger's mph [m/s per mph].
M_S_PER_MPH = 0.44704
TRIPS_FILE = "trips.csv"
DAY_FILE_RE = re.compile(r"^\d{4}-\d{2}-\d{2}\.csv$")
#: Start hours (local, inclusive) of the parts of a day used by :func:`select_trip`.
PERIODS = {"night": (0, 5), "morning": (5, 12), "afternoon": (12, 18), "evening": (18, 24)}
#: Largest mismatch allowed between a trip's logged distance (trapezoidal, gaps bridged) and
#: trips.csv's distance_total: 2 % or 100 m, whichever is larger. On the shipped vehicle the two
#: agree to 4e-12 (the table was computed from the same samples), so a larger difference means
#: the table or the day file is not the one the other was made from.
MAX_TRIP_DISTANCE_MISMATCH = 0.02
MIN_TRIP_DISTANCE_MISMATCH_M = 100.0
class Trips(list):
    """The trips of a CMAP folder (a list of :class:`Trace`, time order) and those set aside.

    ``set_aside`` holds one dict per trip that was not read: ``number`` (1-based, in the same
    numbering as the trips' ``meta["trip_number"]``), ``start`` (ISO local time) and ``note``
    (why, in words).
    """

    def __init__(self, traces=(), set_aside=()):
        super().__init__(traces)
        self.set_aside = list(set_aside)

    def notes(self) -> list[str]:
        """One sentence per trip set aside."""
        return [a["note"] for a in self.set_aside]


WEEKDAYS = ("monday", "tuesday", "wednesday", "thursday", "friday", "saturday", "sunday")


def _parse_ts(text: str, where: str) -> dt.datetime:
    try:
        return dt.datetime.fromisoformat(text.strip())
    except ValueError:
        raise InputError(where, f"not a timestamp: {text!r}", "use YYYY-MM-DD HH:MM:SS") from None


def read_logger_day(path: str | os.PathLike) -> tuple[np.ndarray, np.ndarray]:
    """Timestamps and speeds of one logger day file.

    A day file already read in this process, with the same contents (a hash of its bytes, so
    an edited file is read again however quickly it was rewritten), is not parsed again: the
    report's Figs. 4-6 read the same week of files three times (issue 22).

    Returns
    -------
    timestamps : ndarray of datetime64[s]
        Local time of each row.
    speed_m_s : ndarray [m/s]
        Speed of each row (converted from mph).

    Raises
    ------
    InputError
        Empty file, missing ``timestamp``/``speed_mph`` column, bad timestamp or number, NaN,
        duplicate or non-monotonic timestamps, negative or absurd speed (file and line named).
    """
    path = Path(path)
    try:
        digest = hashlib.blake2b(path.read_bytes(), digest_size=16).digest()
    except OSError:
        digest = None  # the reader says what is wrong
    stamps, speed = _read_logger_day(str(path), digest) if digest else _parse_logger_day(path)
    return stamps.copy(), speed.copy()  # the cached arrays stay as read


@functools.lru_cache(maxsize=64)
def _read_logger_day(path: str, digest: bytes) -> tuple[np.ndarray, np.ndarray]:
    """:func:`_parse_logger_day`, once per file path and contents (an error is not cached); the
    arrays are read-only, so no caller can change what the next one gets."""
    stamps, speed = _parse_logger_day(Path(path))
    stamps.setflags(write=False)
    speed.setflags(write=False)
    return stamps, speed


def _parse_logger_day(path: Path) -> tuple[np.ndarray, np.ndarray]:
    where = str(path)
    nums, lines = read_columns(path, ("speed_mph",), text=("timestamp",))
    if "timestamp" not in nums:
        raise InputError(where, "missing column timestamp", "a CMAP logger day file needs "
                         "timestamp,speed_mph")
    texts = nums["timestamp"]
    try:
        stamps = np.array(texts, dtype="datetime64[s]")
    except ValueError:  # find the bad one for the message
        for text, line in zip(texts, lines):
            _parse_ts(text, f"{where}, line {line}")
        raise InputError(where, "unreadable timestamps") from None
    labels = [f"line {n}" for n in lines]
    secs = (stamps - stamps[0]).astype("timedelta64[s]").astype(float)
    speed = nums["speed_mph"] * M_S_PER_MPH
    check_samples(where, secs, speed, labels)
    return stamps, speed


def read_trips_table(path: str | os.PathLike) -> list[dict]:
    """Rows of a CMAP ``trips.csv``: ``row`` (0-based), ``start``, ``end`` (datetime),
    ``distance_m`` (from ``distance_total`` in miles) and ``day_id``.

    Raises
    ------
    InputError
        Missing file or column, bad timestamp or number, end before start (file and line named).
    """
    path = Path(path)
    where = str(path)
    try:
        with open(path, newline="", encoding="utf-8-sig") as fh:
            reader = csv.DictReader(fh)
            fields = reader.fieldnames or []
            missing = [c for c in ("start_ts", "end_ts", "distance_total") if c not in fields]
            if not fields:
                raise InputError(where, "empty file", "give the CMAP trips.csv")
            if missing:
                raise InputError(where, f"missing column(s) {', '.join(missing)}",
                                 "a CMAP trips.csv needs start_ts,end_ts,distance_total")
            rows = []
            for k, rec in enumerate(reader):
                at = f"{where}, line {reader.line_num}"
                start, end = _parse_ts(rec["start_ts"], at), _parse_ts(rec["end_ts"], at)
                if end <= start:
                    raise InputError(at, f"trip ends ({end}) before it starts ({start})")
                miles = parse_number(rec["distance_total"] or "", at, "distance_total")
                if not (np.isfinite(miles) and miles >= 0):
                    raise InputError(at, f"distance_total is {rec['distance_total']!r}",
                                     "give the trip's distance in miles (a number >= 0)")
                rows.append({"row": k, "start": start, "end": end,
                             "distance_m": miles * M_PER_MILE, "day_id": rec.get("day_id")})
    except FileNotFoundError:
        raise InputError(where, "file not found", "check the path") from None
    if not rows:
        raise InputError(where, "no trips in the table", "give the CMAP trips.csv")
    by_start = sorted(rows, key=lambda r: r["start"])
    for prev, row in zip(by_start, by_start[1:]):
        if row["start"] < prev["end"]:
            raise InputError(f"{where}, lines {prev['row'] + 2} and {row['row'] + 2}",
                             f"trips overlap: {prev['start']} - {prev['end']} and "
                             f"{row['start']} - {row['end']}", "each logged second belongs to "
                             "one trip: fix start_ts / end_ts")
    return rows


def _trip_samples(row: dict, stamps: np.ndarray, day_file: Path, trips_file: Path) -> np.ndarray:
    """The day file's rows inside the trip (a boolean mask); InputError if fewer than two."""
    lo, hi = np.datetime64(row["start"], "s"), np.datetime64(row["end"], "s")
    sel = (stamps >= lo) & (stamps <= hi)
    if sel.sum() < 2:
        raise InputError(f"{trips_file}, line {row['row'] + 2}",
                         f"trip {row['start']} - {row['end']} has {int(sel.sum())} logged "
                         f"sample(s) in {day_file.name}", "check the day file belongs to trips.csv")
    return sel


def _long_hole(stamps: np.ndarray, speed: np.ndarray) -> tuple[np.datetime64, float] | None:
    """(last logged time before it, length [s]) of the longest hole while moving that is longer
    than :data:`MAX_INTERPOLATED_GAP_S`, or None: a trip's samples, moving on either side."""
    gap = np.diff(stamps).astype("timedelta64[s]").astype(float)
    moving = (speed[:-1] > STATIONARY_SPEED_M_S) | (speed[1:] > STATIONARY_SPEED_M_S)
    long = np.flatnonzero(moving & (gap > MAX_INTERPOLATED_GAP_S))
    if not long.size:
        return None
    k = long[np.argmax(gap[long])]
    return stamps[k], float(gap[k])


def _trip_trace(row: dict, stamps: np.ndarray, speed: np.ndarray, sel: np.ndarray,
                day_file: Path, trips_file: Path, first_day: dt.date, trip_of_day: int,
                number: int) -> Trace:
    ts = stamps[sel]
    t = (ts - ts[0]).astype("timedelta64[s]").astype(float)
    start = ts[0].astype(dt.datetime)
    meta = {
        "start": start.isoformat(), "weekday": start.strftime("%A"),
        "day_index": (start.date() - first_day).days, "trip_of_day": trip_of_day,
        "trips_csv_row": row["row"], "trips_csv_day_id": row["day_id"],
        "trips_csv_distance_m": row["distance_m"], "logged_samples": int(sel.sum()),
        "trip_number": number,
        "day_file": str(day_file), "repairs": {}, "repaired_gaps": 0,
    }
    raw = Trace(name=start.strftime("%Y-%m-%d %H:%M:%S"), time_s=t, speed_m_s=speed[sel],
                source=str(day_file), meta=meta)
    trace = fill_gaps(raw)
    logged, listed = trace.total_distance_m, row["distance_m"]
    allowed = max(MAX_TRIP_DISTANCE_MISMATCH * listed, MIN_TRIP_DISTANCE_MISMATCH_M)
    if abs(logged - listed) > allowed:
        raise InputError(f"{trips_file}, line {row['row'] + 2}",
                         f"distance_total {listed / M_PER_MILE:.3f} mi ({listed:.0f} m) but "
                         f"{day_file.name} logs {logged:.0f} m for {row['start']} - {row['end']}",
                         "trips.csv and the day files must come from the same logger export")
    return trace


def _locate(path: Path) -> tuple[Path, Path, str | None]:
    """(directory, trips.csv, only-this-day or None) for a directory, trips.csv or a day file."""
    if path.is_dir():
        return path, path / TRIPS_FILE, None
    if path.name == TRIPS_FILE:
        return path.parent, path, None
    if DAY_FILE_RE.match(path.name):
        return path.parent, path.parent / TRIPS_FILE, path.stem
    raise InputError(str(path), "not a CMAP directory, trips.csv or YYYY-MM-DD.csv day file")


def read_cmap_trips(directory_or_trips_csv: str | os.PathLike) -> Trips:
    """Every trip of a CMAP vehicle's logger files, in time order, gaps filled.

    Parameters
    ----------
    directory_or_trips_csv : path
        The vehicle's directory, its ``trips.csv``, or one ``YYYY-MM-DD.csv`` day file (then only
        that day's trips, still cut by the ``trips.csv`` beside it).

    Returns
    -------
    Trips
        A list of Trace, one per trip, named ``"YYYY-MM-DD HH:MM:SS"`` (its start), on the logger's 1 s grid from
        0. ``meta``: ``start`` (ISO local time), ``weekday`` (``"Thursday"``), ``day_index``
        (days since the first trip's day, 0-based), ``trip_of_day`` (1-based), ``trips_csv_row``
        (0-based data row), ``trips_csv_distance_m``, ``repaired_gaps`` and ``repairs`` (counts
        from :func:`ecosumo.traces.clean.fill_gaps`) and ``trip_number`` (1-based, counting
        the trips set aside). ``.set_aside``: the trips with a hole while moving longer than
        :data:`MAX_INTERPOLATED_GAP_S`, not read (module docstring).

    Raises
    ------
    InputError
        A missing trips.csv or day file, or any bad row in them (file and line named).
    """
    path = Path(directory_or_trips_csv)
    if not path.exists():
        raise InputError(str(path), "file or directory not found", "check the path")
    directory, trips_file, only_day = _locate(path)
    if not trips_file.exists():
        raise InputError(str(trips_file), "file not found",
                         "a CMAP logger directory needs its trips.csv to cut days into trips")
    rows = sorted(read_trips_table(trips_file), key=lambda r: r["start"])
    first_day = rows[0]["start"].date()
    days: dict[str, tuple[np.ndarray, np.ndarray]] = {}
    traces = Trips()
    per_day: dict[str, int] = {}
    for row in rows:
        day = row["start"].date().isoformat()
        per_day[day] = per_day.get(day, 0) + 1
        if only_day is not None and day != only_day:
            continue
        day_file = directory / f"{day}.csv"
        if day not in days:
            if not day_file.exists():
                raise InputError(str(day_file), f"file not found (trips.csv line "
                                 f"{row['row'] + 2} starts on {day})", "add the day file")
            days[day] = read_logger_day(day_file)
        stamps, speed = days[day]
        sel = _trip_samples(row, stamps, day_file, trips_file)
        number = len(traces) + len(traces.set_aside) + 1
        hole = _long_hole(stamps[sel], speed[sel])
        if hole is not None:
            at, gap = hole
            traces.set_aside.append({
                "number": number, "start": row["start"].isoformat(),
                "note": f"trip {number} ({row['start']}, {trips_file.name} line {row['row'] + 2}) "
                        f"set aside: {day_file.name} logs nothing for {gap:.0f} s while moving "
                        f"after {str(at)[11:19]}, more than interpolation may bridge "
                        f"({MAX_INTERPOLATED_GAP_S:g} s); the other trips are read"})
            continue
        traces.append(_trip_trace(row, stamps, speed, sel, day_file, trips_file, first_day,
                                  per_day[day], number))
    if not traces:
        if traces.set_aside:
            raise InputError(str(path), "no trip left to read: " + "; ".join(traces.notes()),
                             "give day files without holes while moving")
        raise InputError(str(path), f"{trips_file} lists no trip on {only_day}")
    return traces


def trip_by_number(traces: list[Trace], n: int, where: str) -> Trace:
    """Trip ``n`` (1-based, counting the trips set aside, :class:`Trips`) of ``traces``.

    Raises
    ------
    InputError
        No such trip, or trip ``n`` was set aside (the note says why).
    """
    aside = {a["number"]: a for a in getattr(traces, "set_aside", [])}
    total = len(traces) + len(aside)
    if not 1 <= n <= total:
        raise InputError(where, f"trip {n} does not exist: there are {total} trip(s)",
                         f"give --trip between 1 and {total}")
    if n in aside:
        raise InputError(where, aside[n]["note"], "choose another trip, or give a day file "
                         "without the hole")
    return traces[n - 1 - sum(1 for k in aside if k < n)]


def select_trip(traces: list[Trace], *, day: str | None = None, period: str | None = None,
                nth: int = 1) -> Trace:
    """One trip by day and part of the day, e.g. Thursday 2007-05-24, the afternoon trip.

    Parameters
    ----------
    traces : list of Trace
        Trips from :func:`read_cmap_trips`.
    day : str, optional
        ``"YYYY-MM-DD"`` or a weekday name (``"Thursday"``, case-insensitive).
    period : str, optional
        ``"night"`` (00-05 h), ``"morning"`` (05-12 h), ``"afternoon"`` (12-18 h), ``"evening"``
        (18-24 h) by start time, or ``"HH:MM"`` (the trip starting in that minute).
    nth : int
        Which of the matching trips, 1-based, in time order (default the first: the afternoon
        commute is the first trip that starts after noon).

    Raises
    ------
    InputError
        Nothing matches (the message lists the trips there are) or a bad ``day``/``period``.
    """
    def start(tr: Trace | dict) -> dt.datetime:
        return dt.datetime.fromisoformat(tr["start"] if isinstance(tr, dict) else tr.meta["start"])

    # a trip set aside still counts, so "Wednesday evening" never silently means the next trip
    match = sorted([tr for tr in traces if tr.meta.get("start")]
                   + list(getattr(traces, "set_aside", [])), key=start)
    if day is not None:
        d = day.strip().lower()
        if d in WEEKDAYS:
            match = [tr for tr in match if start(tr).strftime("%A").lower() == d]
        elif re.fullmatch(r"\d{4}-\d{2}-\d{2}", d):
            match = [tr for tr in match if start(tr).date().isoformat() == d]
        else:
            raise InputError(f"trip day {day!r}", "not a date or weekday",
                             "use YYYY-MM-DD or e.g. Thursday")
    if period is not None:
        p = period.strip().lower()
        if p in PERIODS:
            h0, h1 = PERIODS[p]
            match = [tr for tr in match if h0 <= start(tr).hour < h1]
        elif re.fullmatch(r"\d{1,2}:\d{2}", p):
            match = [tr for tr in match if start(tr).strftime("%H:%M") == p.zfill(5)]
        else:
            raise InputError(f"trip period {period!r}", "not a part of the day or HH:MM",
                             f"use one of {', '.join(PERIODS)} or HH:MM")
    if not 1 <= nth <= len(match):
        listing = ", ".join(f"{tr.meta['start']} ({tr.meta.get('weekday', '')})"
                            for tr in traces if tr.meta.get("start"))
        raise InputError(f"trip day={day} period={period} nth={nth}",
                         f"{len(match)} trip(s) match", f"the trips are: {listing}")
    if isinstance(match[nth - 1], dict):
        raise InputError(f"trip day={day} period={period} nth={nth}", match[nth - 1]["note"],
                         "choose another trip, or give a day file without the hole")
    return match[nth - 1]
