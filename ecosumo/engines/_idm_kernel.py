"""Numba kernel of SUMO 1.28's IDM follower step (MSCFModel_IDM::_v, MSCFModel::finalizeSpeed).

Pure numerics: arrays in, arrays out, nothing imported from the rest of the package. The C++
this mirrors, operation by operation (the order of floating-point operations is kept, so results
are bit for bit SUMO's; see ``ecosumo.engines.fast`` for what was verified):

- ``MSCFModel_IDM::_v``: ``iters`` sub-steps with the leader speed held; per sub-step
  ``s = max(0, v*tau + v*(v - vL)/(2*sqrt(a*b))) + minGap``, ``gap = max(1e-3, gap)``,
  ``acc = a*(1 - pow(v/max(1e-3, vDes), delta) - (s*s)/(gap*gap))``,
  ``v = max(0, v + acc*dt/iters)``, ``gap -= max(0, (v - vL)*dt/iters)``.
- ``MSVehicle::planMoveInternal``: ``vPos = min(v + a*dt, vMax, laneMaxV, vFollow, vArrival)``
  where the leader term uses the leader's speed and back position *before* this step (every
  vehicle plans before any moves) and ``gap2pred = (leaderBack - pos) - minGap``.
- ``MSCFModel::finalizeSpeed`` with the IDM's ``minNextSpeed`` (comfortable decel
  ``max(b, min(emergencyDecel, 1.5))``) and ``minNextSpeedEmergency``.
- ``MSVehicle::executeMove``: ``|vNext| < NUMERICAL_EPS_SPEED`` -> 0; ``pos += vNext*dt``.
- ``MSLane::detectCollisionBetween`` with ``collision.mingap-factor 0``: a collision is
  ``leaderBack - pos < -NUMERICAL_EPS``; SUMO reports it once, in the step it begins.

Compilation is cached on disk (``cache=True``); the first call in a fresh environment compiles
for about 2-4 s, later processes load the cache in well under a second.
"""

from __future__ import annotations

import math

import numpy as np
from llvmlite import ir
from numba import njit, types
from numba.extending import intrinsic

#: SUMO's NUMERICAL_EPS (src/utils/common/StdDefs.h) [m or m/s].
NUMERICAL_EPS = 0.001
#: Drivers advanced together through a time chunk (their state stays in L1 cache).
DRIVER_BLOCK = 64
_MANTISSA = (1 << 52) - 1


@intrinsic
def _fma(typingctx, x, y, z):
    """x*y + z with one rounding (llvm.fma)."""
    sig = types.float64(types.float64, types.float64, types.float64)

    def codegen(context, builder, signature, args):
        d = ir.DoubleType()
        fn = builder.module.declare_intrinsic("llvm.fma", [d], ir.FunctionType(d, [d, d, d]))
        return builder.call(fn, args)

    return sig, codegen


@intrinsic
def _float_bits(typingctx, x):
    sig = types.int64(types.float64)

    def codegen(context, builder, signature, args):
        return builder.bitcast(args[0], ir.IntType(64))

    return sig, codegen


@intrinsic
def _bits_float(typingctx, n):
    sig = types.float64(types.int64)

    def codegen(context, builder, signature, args):
        return builder.bitcast(args[0], ir.DoubleType())

    return sig, codegen


@njit(cache=True, nogil=True, inline="always")
def pow_exact(x, delta):
    """``pow(x, delta)`` bit for bit as the C library computes it (SUMO calls libm's pow).

    For delta = 4 and x >= 1e-70 it first forms x**4 with error-free products (FMA) to about
    2^-104 relative error and rounds it once. When that exact value lies within 0.45 ulp of the
    rounded result, the rounded result is the correctly rounded x**4 and, since glibc documents
    pow's worst-case error as 0.52 ulp, the only double pow can return; otherwise (about one
    argument in ten, and at powers of two) it calls pow. Plain ``(x*x)*(x*x)`` differs from pow
    in about half of all arguments. Other deltas always call pow (about 24 ns per call here).
    """
    if delta != 4.0 or not x >= 1e-70:
        return math.pow(x, delta)
    p = x * x
    e1 = _fma(x, x, -p)          # x*x = p + e1 exactly
    q = p * p
    e2 = _fma(p, p, -q)          # p*p = q + e2 exactly
    t = e2 + 2.0 * p * e1        # x**4 = q + t (+ e1**2, ~2^-106 relative)
    r = q + t
    residual = (q - r) + t       # x**4 - r
    bits = _float_bits(r)
    ulp = _bits_float((bits & ~_MANTISSA) - (52 << 52))
    if (bits & _MANTISSA) == 0 or abs(residual) > 0.45 * ulp:
        return math.pow(x, delta)
    return r


@njit(cache=True, nogil=True, inline="always")
def idm_speed(gap_m, speed_m_s, leader_speed_m_s, desired_speed_m_s, a, tau, min_gap,
              two_sqrt_ab, delta, dt, iters, respect_min_gap):
    """SUMO's ``MSCFModel_IDM::_v``: the IDM speed after one step, with sub-steps.

    ``gap_m`` is SUMO's gap2pred (bumper gap minus minGap) when ``respect_min_gap``.
    """
    new = speed_m_s
    gap = gap_m
    if respect_min_gap:
        gap += min_gap
    for _ in range(iters):
        dv = new - leader_speed_m_s
        s = max(0.0, new * tau + new * dv / two_sqrt_ab)
        if respect_min_gap:
            s += min_gap
        gap = max(NUMERICAL_EPS, gap)
        acc = a * (1.0 - pow_exact(new / max(NUMERICAL_EPS, desired_speed_m_s), delta)
                   - (s * s) / (gap * gap))
        new = max(0.0, new + acc * dt / iters)
        gap -= max(0.0, (new - leader_speed_m_s) * dt / iters)
    return max(0.0, new)


@njit(cache=True, nogil=True, inline="always")
def arrival_free_speed(speed, dist_to_arrival, lane_max, a, tau, two_sqrt_ab, delta, dt, iters):
    """SUMO's ``MSCFModel_IDM::freeSpeed`` towards the route end (arrival speed = lane max)."""
    sec_gap = max(0.0, lane_max * tau + lane_max * lane_max / two_sqrt_ab)
    if speed <= lane_max:
        v = idm_speed(1e6, speed, lane_max, lane_max, a, tau, 0.0, two_sqrt_ab, delta, dt,
                      iters, False)
    else:
        v = idm_speed(max(dist_to_arrival, sec_gap), speed, 0.0, lane_max, a, tau, 0.0,
                      two_sqrt_ab, delta, dt, iters, False)
    if dist_to_arrival < sec_gap:
        v = min(v, lane_max)
    return max(NUMERICAL_EPS, v)


@njit(cache=True, nogil=True)
def leader_lane_motion(schedule_m_s, depart_pos_m, dt):
    """The leader's speed and lane position per row as SUMO moves it (speedMode 0, Euler)."""
    k_rows = schedule_m_s.size
    eps_speed = 0.1 * NUMERICAL_EPS * dt
    speed = np.empty(k_rows)
    pos = np.empty(k_rows)
    speed[0] = 0.0
    pos[0] = depart_pos_m
    for k in range(1, k_rows):
        v = schedule_m_s[k]
        if abs(v) < eps_speed:
            v = 0.0
        speed[k] = v
        pos[k] = pos[k - 1] + v * dt
    return speed, pos


@njit(cache=True, nogil=True)
def advance(a, b, tau, min_gap, two_sqrt_ab, comfort_decel, emergency_decel, free_gap_guard,
            max_speed, lane_max, lane_end, delta, dt, iters, leader_speed, leader_back,
            k_begin, k_end, speed, pos, colliding, collisions, out_speed, out_pos, pos_offset,
            col0):
    """Advance every follower from row ``k_begin - 1`` to row ``k_end - 1``.

    Parameters (SI units; per-driver arrays [N])
    --------------------------------------------
    a, b, tau, min_gap : IDM accel, decel, headway, minimum gap.
    two_sqrt_ab : ``2*sqrt(a*b)`` as SUMO stores it.
    comfort_decel : ``max(b, min(emergency_decel, 1.5))`` (IDM's minNextSpeed).
    emergency_decel : emergencyDecel.
    free_gap_guard : bumper gap [m] beyond which the arrival free-speed bound is evaluated
        (below it, it provably never binds; see ``ecosumo.engines.fast``).
    max_speed, lane_max : vType maxSpeed and the lane's max speed for the vehicle [m/s].
    lane_end : lane position of the route end [m].
    leader_speed, leader_back : [K] the leader's speed and back position per row (lane coords).
    speed, pos : [N] state of row ``k_begin - 1``, updated in place (lane coordinates).
    colliding : [N] bool, in collision at row ``k_begin - 1``; updated in place.
    collisions : [N] int64, collision onsets so far; incremented in place.
    out_speed, out_pos : [N, >= col0 + k_end - k_begin] (or [N, 0] to keep nothing): row k
        goes to column ``k - k_begin + col0``; positions are written minus ``pos_offset``.
    """
    n = a.size
    keep = out_speed.shape[1] > 0
    eps_speed = 0.1 * NUMERICAL_EPS * dt
    stable_free = True
    for i in range(n):
        # The arrival bound's speed map is monotone only for moderate a*dt/iters.
        if not a[i] * dt / iters * 4.0 / lane_max < 0.5:
            stable_free = False
    for i0 in range(0, n, DRIVER_BLOCK):
        i1 = min(i0 + DRIVER_BLOCK, n)
        for k in range(k_begin, k_end):
            vl = leader_speed[k - 1]
            back = leader_back[k - 1]
            back_now = leader_back[k]
            for i in range(i0, i1):
                v = speed[i]
                x = pos[i]
                ai = a[i]
                # planMove: every vehicle plans from the state before the step.
                max_next = min(v + ai * dt, max_speed)
                v_pos = min(max_next, lane_max)
                gap2pred = back - x - min_gap[i]
                v_follow = idm_speed(gap2pred, v, vl, lane_max, ai, tau[i], min_gap[i],
                                     two_sqrt_ab[i], delta, dt, iters, True)
                v_pos = min(v_pos, v_follow)
                if (not stable_free or vl > lane_max or v > lane_max
                        or gap2pred + min_gap[i] > free_gap_guard[i]):
                    dist = lane_end - x - lane_max * dt
                    v_pos = min(v_pos, arrival_free_speed(v, dist, lane_max, ai, tau[i],
                                                          two_sqrt_ab[i], delta, dt, iters))
                # finalizeSpeed
                v_min_emergency = max(v - emergency_decel[i] * dt, 0.0)
                v_min = min(max(v - comfort_decel[i] * dt, 0.0), max(v_pos, v_min_emergency))
                a_max = (lane_max - v) / dt
                v_max = min(v + a_max * dt, min(max_next, v_pos))
                v_next = max(v_min, v_max)
                if abs(v_next) < eps_speed:
                    v_next = 0.0
                x = x + v_next * dt
                speed[i] = v_next
                pos[i] = x
                hit = back_now - x < -NUMERICAL_EPS
                if hit and not colliding[i]:
                    collisions[i] += 1
                colliding[i] = hit
                if keep:
                    out_speed[i, k - k_begin + col0] = v_next
                    out_pos[i, k - k_begin + col0] = x - pos_offset
