"""Engines: SUMO (engine of record) and a vectorised re-implementation of its IDM."""

from types import ModuleType

ENGINES = ("sumo", "fast")


def get_engine(name: str) -> ModuleType:
    """The engine module by name; each has ``simulate(trace, drivers, config, **kw)``."""
    from ecosumo.errors import EcosumoError

    if name == "sumo":
        from ecosumo.engines import sumo
        return sumo
    if name == "fast":
        from ecosumo.engines import fast
        return fast
    raise EcosumoError(f"unknown engine {name!r}: use one of {', '.join(ENGINES)}")
