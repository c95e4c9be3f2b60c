"""Leader traces: readers, cleaning, resampling."""

from ecosumo.traces.trace import Trace

__all__ = ["Trace"]
