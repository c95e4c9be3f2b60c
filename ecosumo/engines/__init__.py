"""Engines: SUMO (engine of record) and a vectorised re-implementation of its IDM."""
