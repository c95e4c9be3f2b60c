"""Numba kernel of SUMO 1.28's IDM follower step (MSCFModel_IDM::_v, MSCFModel::finalizeSpeed).

Pure numerics: arrays in, arrays out; from the package only the shared LLVM intrinsics. The C++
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
for about 2 s, later processes load the cache in about 0.3 s. Every kernel uses numba's numpy
error model (IEEE division, no ZeroDivisionError checks), which also lets loops vectorise.
"""

from __future__ import annotations

import numpy as np
from numba import njit
from numba.cpython.unsafe.numbers import trailing_zeros

from ecosumo._intrinsics import bits_float, float_bits, pow_int_candidates, pow_libm

#: SUMO's NUMERICAL_EPS (src/utils/common/StdDefs.h) [m or m/s].
NUMERICAL_EPS = 0.001
#: Drivers advanced together through a time chunk (their state stays in L1 cache: 64
#: drivers' constants, two copies of their state and the sub-steps' scratch are 13 KB). At
#: most 64: advance's bit mask of the drivers to recompute is an int64 (bit 63 the sign; its
#: arithmetic wraps). 64 rather than 32: 0.5 ns less per driver-step at 100, 1000 and 10000
#: drivers (fewer loop entries, each paying the vectorised loop's overlap checks).
DRIVER_BLOCK = 64
# Rows of advance's per-block arrays: the drivers' constants and their state.
_A, _TAU, _S0, _TSAB, _GUARD, _COMF, _EMER, _DROP, _N_CONST = range(9)
_V, _X, _MINGAP, _HIT, _COL, _BRK, _WAS, _N_STATE_F = range(8)


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def free_road_term(speed_m_s, desired_speed_m_s, delta):
    """SUMO's ``pow(v / max(NUMERICAL_EPS, vDes), delta)``, bit for bit (the C library's pow,
    :func:`ecosumo._intrinsics.pow_libm`)."""
    return pow_libm(speed_m_s / max(NUMERICAL_EPS, desired_speed_m_s), delta)


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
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
        acc = a * (1.0 - free_road_term(new, desired_speed_m_s, delta) - (s * s) / (gap * gap))
        new = max(0.0, new + acc * dt / iters)
        gap -= max(0.0, (new - leader_speed_m_s) * dt / iters)
    return max(0.0, new)


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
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


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def idm_substep(nw, g, vl, tau, two_sqrt_ab, s0, a, desired, dt, inv_iters, iters,
                pow2_iters):
    """One sub-step of :func:`idm_speed` with ``respect_min_gap``, branch-free, and the pow
    from :func:`ecosumo._intrinsics.pow_int_candidates`: ``(speed, gap, doubtful)``. Where
    ``doubtful`` is False these are :func:`idm_speed`'s values, bit for bit (``1 - pow`` is
    all the IDM uses of the pow, so a pow between two candidates with the same ``1 - p`` is
    decided too: of the UDDS driver-steps at 0.1 s, 2.7 % are not certain, 0.08 % not
    decided); ``x / iters`` is ``x * inv_iters`` when iters is a power of two (the same
    bits)."""
    s = nw * tau + nw * (nw - vl) / two_sqrt_ab
    s = (s if s > 0.0 else 0.0) + s0
    g = g if g > NUMERICAL_EPS else NUMERICAL_EPS
    p4, other, certain, bracketed = pow_int_candidates(nw / desired, 4.0)
    free = 1.0 - p4
    # pow's result is p4 or other where bracketed: if both give the same 1 - p4, so does pow
    unsure = ~certain & ~(bracketed & (free == 1.0 - other))
    acc = a * (free - (s * s) / (g * g))
    if pow2_iters:
        nw = nw + acc * dt * inv_iters
    else:
        nw = nw + acc * dt / iters
    nw = nw if nw > 0.0 else 0.0
    if pow2_iters:
        shrink = (nw - vl) * dt * inv_iters
    else:
        shrink = (nw - vl) * dt / iters
    return nw, g - (shrink if shrink > 0.0 else 0.0), unsure


@njit(cache=True, nogil=True, error_model="numpy")
def division_thresholds(limit, divisor):
    """Per value of ``limit`` [N], the largest float d with ``d / divisor <= limit`` (IEEE
    division), for ``divisor`` > 0. ``d / divisor`` is monotone in d, so for every float x,
    ``x / divisor <= limit`` exactly when ``x <= threshold`` (NaN compares false on both
    sides): one comparison replaces a division in the step (derive's braking test). Found by
    bisection over the floats in their order (at most 64 halvings)."""
    out = np.empty(limit.size)
    for i in range(limit.size):
        lim = limit[i]
        if not lim == lim or lim == np.inf:  # NaN: never true; inf: true but for NaN
            out[i] = lim
            continue
        lo, hi = _order_key(-np.inf), _order_key(np.inf)  # lo passes, hi fails
        while lo + 1 < hi:
            mid = (lo >> 1) + (hi >> 1) + (lo & hi & 1)  # the floor of the mean, no overflow
            if _key_float(mid) / divisor <= lim:
                lo = mid
            else:
                hi = mid
        out[i] = _key_float(lo)
    return out


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _order_key(x):
    """An int64 that orders as the float ``x`` does (-0.0 just below +0.0), NaN aside."""
    b = float_bits(x)
    return b ^ ((b >> 63) & 0x7FFFFFFFFFFFFFFF)


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _key_float(key):
    """The float of :func:`_order_key` ``key`` (the mapping is its own inverse)."""
    return bits_float(key ^ ((key >> 63) & 0x7FFFFFFFFFFFFFFF))


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def finalize_speed(v, v_follow, a, emergency_decel, comfort_decel, max_speed, lane_max, dt,
                   eps_speed):
    """SUMO's ``MSCFModel::finalizeSpeed`` and executeMove's speed clamp: the next speed from
    the current ``v`` and the follower term ``v_follow``, branch-free (selects only)."""
    max_next = v + a * dt
    max_next = max_next if max_next < max_speed else max_speed
    v_pos = max_next if max_next < lane_max else lane_max
    v_pos = v_pos if v_pos < v_follow else v_follow
    v_min_em = v - emergency_decel * dt
    v_min_em = v_min_em if v_min_em > 0.0 else 0.0
    v_min_comf = v - comfort_decel * dt
    v_min_comf = v_min_comf if v_min_comf > 0.0 else 0.0
    lo = v_pos if v_pos > v_min_em else v_min_em
    v_min = v_min_comf if v_min_comf < lo else lo
    v_max = v + (lane_max - v) / dt * dt
    v_max = v_max if v_max < max_next else max_next
    v_max = v_max if v_max < v_pos else v_pos
    v_next = v_max if v_max > v_min else v_min
    return 0.0 if abs(v_next) < eps_speed else v_next


@njit(cache=True, nogil=True, error_model="numpy")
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


@njit(cache=True, nogil=True, error_model="numpy")
def advance(a, tau, min_gap, two_sqrt_ab, comfort_decel, emergency_decel, free_gap_guard,
            max_speed, lane_max, lane_end, delta, dt, iters, leader_speed, leader_back,
            k_begin, k_end, speed, pos, colliding, collisions, out_speed, out_pos, pos_offset,
            col0, derive, leader_gap_pos, brake_drop, brakings, min_bumper_gap, was_braking):
    """Advance every follower from row ``k_begin - 1`` to row ``k_end - 1``.

    Parameters (SI units; per-driver arrays [N])
    --------------------------------------------
    a, tau, min_gap : IDM accel, headway, minimum gap (decel enters via two_sqrt_ab and
        comfort_decel).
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
    derive : also do :func:`derive_chunk`'s work in the same pass, on the values just computed
        (issue 22: the streamed engine without a reducer then writes no chunk at all), for
        rows after the first of the run: gap ``leader_gap_pos[k] - (pos - pos_offset)``, a
        braking where ``(v[k] - v[k-1]) / dt <= limit`` begins (``was_braking`` [N] bool,
        updated), ``brakings`` and ``min_bumper_gap`` [N] accumulated. The braking test is
        ``v[k] - v[k-1] <= brake_drop`` with ``brake_drop = division_thresholds(limit, dt)``
        [N]: the same outcome as :func:`derive_chunk`'s division, for every value.
    leader_gap_pos : [K] the leader's back in the output frame, ``leader_pos - length``.

    Each step sweeps a block of drivers in branch-free loops the compiler vectorises (IDM
    sub-steps with :func:`ecosumo._intrinsics.pow_int_candidates`, finalizeSpeed, the collision
    and derive updates), into a second copy of the block's state; drivers whose pow term the
    sweep could not decide, or for whom the arrival bound might bind, are then recomputed from
    the first copy exactly (:func:`idm_speed` with :func:`free_road_term`,
    :func:`arrival_free_speed`), found by a bit mask. At one sub-step (``iters == 1``: steps
    below 1.5 IDM steppings, 0.375 s by default) the whole step is one loop over the block.
    """
    n = a.size
    keep = out_speed.shape[1] > 0
    eps_speed = 0.1 * NUMERICAL_EPS * dt
    desired = max(NUMERICAL_EPS, lane_max)
    inv_iters = 1.0 / iters
    pow2_iters = (iters & (iters - 1)) == 0
    always_exact = delta != 4.0
    for i in range(n):
        # The arrival bound's speed map is monotone only for moderate a*dt/iters.
        if not a[i] * dt / iters * 4.0 / lane_max < 0.5:
            always_exact = True
    exact = np.int64(always_exact)
    # Per-block copies of the drivers' constants and of their state, indexed by the block's
    # own j (indexing the [N] arrays by i0 + j made numba's wraparound check turn every load
    # into a gather), as rows of three 2-D arrays (the compiler checks every pair of arrays
    # a vectorised loop writes and reads for overlap, at each entry of the loop: with one
    # array per field these checks cost more than the loop); the state twice, this row's
    # (cf) and the next (nf), swapped per step. The collision and braking flags and counts
    # are floats in the same rows (0.0/1.0 and whole numbers, exact far beyond any run's
    # steps): one array fewer to check, 0.2-0.4 ns per driver-step less than int64 rows.
    cst = np.zeros((_N_CONST, DRIVER_BLOCK))
    cst[_DROP] = -np.inf
    cf, nf = np.zeros((_N_STATE_F, DRIVER_BLOCK)), np.zeros((_N_STATE_F, DRIVER_BLOCK))
    work = np.zeros((2, DRIVER_BLOCK))  # the sub-steps' speed and gap (iters > 1)
    doubt = np.zeros(DRIVER_BLOCK, dtype=np.int64)
    for i0 in range(0, n, DRIVER_BLOCK):
        m = min(DRIVER_BLOCK, n - i0)
        for j in range(m):
            i = i0 + j
            cst[_A, j] = a[i]
            cst[_TAU, j] = tau[i]
            cst[_S0, j] = min_gap[i]
            cst[_TSAB, j] = two_sqrt_ab[i]
            cst[_GUARD, j] = free_gap_guard[i]
            cst[_COMF, j] = comfort_decel[i]
            cst[_EMER, j] = emergency_decel[i]
            cf[_V, j] = speed[i]
            cf[_X, j] = pos[i]
            cf[_HIT, j] = colliding[i]
            cf[_COL, j] = collisions[i]
            if derive:
                cst[_DROP, j] = brake_drop[i]
                cf[_MINGAP, j] = min_bumper_gap[i]
                cf[_BRK, j] = brakings[i]
                cf[_WAS, j] = was_braking[i]
        for k in range(k_begin, k_end):
            vl = leader_speed[k - 1]
            back = leader_back[k - 1]
            back_now = leader_back[k]
            gap_now = leader_gap_pos[k] if derive else 0.0
            free_may_bind = np.int64(always_exact or vl > lane_max)
            mask = np.int64(0)  # bit j: driver j is recomputed exactly
            if iters == 1:  # planMove, finalizeSpeed, executeMove, collision and derive
                for j in range(m):
                    v = cf[_V, j]
                    s0 = cst[_S0, j]
                    g = (back - cf[_X, j] - s0) + s0
                    nw, _, unsure = idm_substep(v, g, vl, cst[_TAU, j], cst[_TSAB, j], s0,
                                                cst[_A, j], desired, dt, 1.0, 1, True)
                    flag = (exact | np.int64(unsure) | free_may_bind
                            | np.int64(g > cst[_GUARD, j]) | np.int64(v > lane_max))
                    mask |= flag << j
                    _move(j, nw, cst, cf, nf, max_speed, lane_max, dt, eps_speed,
                          back_now, gap_now, pos_offset)
            else:  # the same with the sub-steps in loops of their own
                for j in range(m):
                    g = (back - cf[_X, j] - cst[_S0, j]) + cst[_S0, j]
                    work[0, j] = cf[_V, j]
                    work[1, j] = g
                    doubt[j] = (exact | free_may_bind | np.int64(g > cst[_GUARD, j])
                                | np.int64(cf[_V, j] > lane_max))
                for _ in range(iters):
                    for j in range(m):
                        nw, g, unsure = idm_substep(work[0, j], work[1, j], vl, cst[_TAU, j],
                                                    cst[_TSAB, j], cst[_S0, j], cst[_A, j],
                                                    desired, dt, inv_iters, iters, pow2_iters)
                        work[0, j] = nw
                        work[1, j] = g
                        doubt[j] |= np.int64(unsure)
                for j in range(m):
                    mask |= doubt[j] << j
                    _move(j, work[0, j], cst, cf, nf, max_speed, lane_max, dt,
                          eps_speed, back_now, gap_now, pos_offset)
            while mask != 0:  # the few drivers the sweep could not decide, from this row
                j = trailing_zeros(mask)
                mask &= mask - 1
                v = cf[_V, j]
                x = cf[_X, j]
                s0 = cst[_S0, j]
                nw = idm_speed(back - x - s0, v, vl, lane_max, cst[_A, j], cst[_TAU, j], s0,
                               cst[_TSAB, j], delta, dt, iters, True)
                if free_may_bind or (back - x - s0) + s0 > cst[_GUARD, j] or v > lane_max:
                    dist = lane_end - x - lane_max * dt
                    nw = min(nw, arrival_free_speed(v, dist, lane_max, cst[_A, j],
                                                    cst[_TAU, j], cst[_TSAB, j], delta, dt,
                                                    iters))
                _move(j, nw, cst, cf, nf, max_speed, lane_max, dt, eps_speed, back_now,
                      gap_now, pos_offset)
            cf, nf = nf, cf
            if keep:
                c = k - k_begin + col0
                for j in range(m):
                    out_speed[i0 + j, c] = cf[_V, j]
                    out_pos[i0 + j, c] = cf[_X, j] - pos_offset
        for j in range(m):
            i = i0 + j
            speed[i] = cf[_V, j]
            pos[i] = cf[_X, j]
            colliding[i] = cf[_HIT, j] != 0
            collisions[i] = np.int64(cf[_COL, j])
            if derive:
                min_bumper_gap[i] = cf[_MINGAP, j]
                brakings[i] = np.int64(cf[_BRK, j])
                was_braking[i] = cf[_WAS, j] != 0


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _move(j, v_follow, cst, cf, nf, max_speed, lane_max, dt, eps_speed, back_now,
          gap_now, pos_offset):
    """finalizeSpeed, executeMove and the collision check of block driver j, and derive's
    braking and gap updates (harmless when not derived: their results are then not read),
    from this row's state (cf) into the next row's (nf)."""
    v = cf[_V, j]
    v_next = finalize_speed(v, v_follow, cst[_A, j], cst[_EMER, j], cst[_COMF, j], max_speed,
                            lane_max, dt, eps_speed)
    x_next = cf[_X, j] + v_next * dt
    nf[_V, j] = v_next
    nf[_X, j] = x_next
    hit = 1.0 if back_now - x_next < -NUMERICAL_EPS else 0.0
    nf[_COL, j] = cf[_COL, j] + (hit if cf[_HIT, j] == 0.0 else 0.0)
    nf[_HIT, j] = hit
    g = gap_now - (x_next - pos_offset)
    lo = cf[_MINGAP, j]
    nf[_MINGAP, j] = g if g < lo else lo
    now = 1.0 if v_next - v <= cst[_DROP, j] else 0.0
    nf[_BRK, j] = cf[_BRK, j] + (now if cf[_WAS, j] == 0.0 else 0.0)
    nf[_WAS, j] = now


@njit(cache=True, nogil=True, error_model="numpy")
def derive_chunk(speed, pos, t, leader_pos, leader_length, prev_speed, prev_limit, first_row,
                 limit, dt, accel, gap, brakings, min_gap):
    """Acceleration, gap, emergency-braking onsets and minimum gap of ``t`` rows of a chunk.

    The same operations as ``ecosumo.engines.base.assemble`` (so the same bits):
    ``accel = (v[k] - v[k-1]) / dt`` (0 in row 0 of the run), ``gap = (xL - length) - x``,
    a braking where ``accel <= limit`` begins. ``prev_speed``/``prev_limit`` [N] hold the last
    row of the previous chunk and are updated; ``brakings``, ``min_gap`` [N] accumulate.
    """
    n = speed.shape[0]
    for i in range(n):
        v_prev = prev_speed[i]
        was = prev_limit[i]
        lo = min_gap[i]
        count = 0
        for c in range(t):
            v = speed[i, c]
            if first_row and c == 0:
                acc = 0.0
            else:
                acc = (v - v_prev) / dt
            accel[i, c] = acc
            g = (leader_pos[c] - leader_length) - pos[i, c]
            gap[i, c] = g
            lo = g if g < lo else lo
            now = acc <= limit[i]
            if now and (not was or (first_row and c == 0)):
                count += 1
            was = now
            v_prev = v
        prev_speed[i] = v_prev
        prev_limit[i] = was
        brakings[i] += count
        min_gap[i] = lo
