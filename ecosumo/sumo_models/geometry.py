"""The slope SUMO 1.28 reports for a vehicle on a lane with 3-D shape points, vectorised.

``vehicle.getSlope`` on our corridor lanes is the angle of the chord from the vehicle's back to its
front bumper: both lane positions are mapped onto the lane's 3-D polyline (scaled by the ratio of
the polyline's 3-D length to the lane's length attribute), and the angle is
``atan2(dz, |dx_horizontal|)`` in degrees. Measured equal to SUMO bit for bit on the corridors of
real GPS traces (tests/test_sumo_models.py). Only straight lanes along x (ecosumo's corridors).
"""

from __future__ import annotations

import gzip
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ecosumo.errors import InputError


@dataclass(frozen=True)
class LaneShape:
    """A lane's polyline: horizontal coordinate x [m], elevation z [m], and its length attribute."""

    x_m: np.ndarray
    z_m: np.ndarray
    length_m: float


_LANE_RE = r'<lane id="{lane}"[^>]*?length="([^"]+)"[^>]*?shape="([^"]+)"'


def read_lane_shape(net_path: str | Path, lane_id: str = "e0_0") -> LaneShape:
    """The shape of one lane of a SUMO network file (.net.xml or .net.xml.gz)."""
    path = Path(net_path)
    opener = gzip.open if path.suffix == ".gz" else open
    with opener(path, "rt", encoding="utf-8") as fh:
        text = fh.read()
    m = re.search(_LANE_RE.format(lane=re.escape(lane_id)), text)
    if m is None:
        raise InputError(str(path), f"no lane {lane_id!r} with a length and a shape",
                         "rebuild the corridor network (delete the file; it is a cache)")
    # netconvert writes "x,y" for a point at elevation 0 and "x,y,z" otherwise
    points = [[float(c) for c in p.split(",")] for p in m.group(2).split()]
    x = np.array([p[0] for p in points])
    z = np.array([p[2] if len(p) > 2 else 0.0 for p in points])
    return LaneShape(x, z, float(m.group(1)))


def vehicle_slope_deg(shape: LaneShape, front_pos_m, length_m: float) -> np.ndarray:
    """SUMO's ``vehicle.getSlope`` [deg] for a vehicle of ``length_m`` with its front at lane
    positions ``front_pos_m`` [m] (the back must be on the lane: front >= length)."""
    from ecosumo.sumo_models._hbefa_kernel import chord_slopes  # numba kernel, on first use

    front = np.asarray(front_pos_m, dtype=float)
    z, x = np.asarray(shape.z_m), np.asarray(shape.x_m)
    if (z.size > 1 and np.all(z == z[0]) and np.all(x[1:] != x[:-1])
            and np.isfinite(front).all()):
        # a level lane (every commute without elevation): the kernel's z_front - z_back is
        # exactly 0 and atan2(+0, |dx|) is +0 for every position; no need to walk the shape
        return np.zeros(front.shape)
    rows = np.ascontiguousarray(front.reshape(-1, front.shape[-1]) if front.ndim else
                                front.reshape(1, 1))
    return chord_slopes(shape.x_m, shape.z_m, shape.length_m, rows,
                        float(length_m)).reshape(front.shape)
