"""Leader traces: readers, cleaning, resampling."""

from ecosumo.traces.clean import (
    ensure_rest_at_ends,
    fill_gaps,
    prepare_leader,
    remove_implausible,
    smooth_elevation,
)
from ecosumo.traces.csv import read_cycle_csv
from ecosumo.traces.gpx import geodesic_distance_m, read_gpx
from ecosumo.traces.io import load_traces
from ecosumo.traces.logger import read_cmap_trips, select_trip
from ecosumo.traces.resample import resample
from ecosumo.traces.summary import count_stops, plot_traces, summarize
from ecosumo.traces.trace import Trace

__all__ = [
    "Trace",
    "count_stops",
    "ensure_rest_at_ends",
    "fill_gaps",
    "geodesic_distance_m",
    "load_traces",
    "plot_traces",
    "prepare_leader",
    "read_cmap_trips",
    "read_cycle_csv",
    "read_gpx",
    "remove_implausible",
    "resample",
    "select_trip",
    "smooth_elevation",
    "summarize",
]
