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

from ecosumo._intrinsics import pow_int_products, pow_libm

#: SUMO's NUMERICAL_EPS (src/utils/common/StdDefs.h) [m or m/s].
NUMERICAL_EPS = 0.001
#: Drivers advanced together through a time chunk (their state stays in L1 cache).
DRIVER_BLOCK = 32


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
            col0, derive, derive_dt, leader_gap_pos, limit, brakings, min_bumper_gap,
            was_braking):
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
        rows after the first of the run: acceleration ``(v[k] - v[k-1]) / derive_dt`` (the
        configured step, as ``derive_chunk`` is given), gap
        ``leader_gap_pos[k] - (pos - pos_offset)``, a braking where ``accel <= limit`` begins
        (``was_braking`` [N] bool, updated), ``brakings`` and ``min_bumper_gap`` [N]
        accumulated. The same operations as :func:`derive_chunk`, so the same bits.
    leader_gap_pos : [K] the leader's back in the output frame, ``leader_pos - length``.

    Each step sweeps a block of drivers in branch-free loops the compiler vectorises (IDM
    sub-steps with :func:`ecosumo._intrinsics.pow_int_products`); drivers whose pow could not be
    certified, or for whom the arrival bound might bind, are then recomputed exactly
    (:func:`idm_speed` with :func:`free_road_term`, :func:`arrival_free_speed`).
    """
    n = a.size
    keep = out_speed.shape[1] > 0
    eps_speed = 0.1 * NUMERICAL_EPS * dt
    desired = max(NUMERICAL_EPS, lane_max)
    # x / iters == x * (1 / iters) exactly when iters is a power of two (1, 2, 4, ...).
    inv_iters = 1.0 / iters
    pow2_iters = (iters & (iters - 1)) == 0
    always_exact = delta != 4.0
    for i in range(n):
        # The arrival bound's speed map is monotone only for moderate a*dt/iters.
        if not a[i] * dt / iters * 4.0 / lane_max < 0.5:
            always_exact = True
    # Per-block copies of the drivers' constants and state, indexed by the block's own j: the
    # loops read them contiguously (indexing the [N] arrays by i0 + j made numba's wraparound
    # check turn every load into a gather). Flags are int64 0/1, as wide as the doubles, so
    # the loops that mix them vectorise.
    b_a = np.empty(DRIVER_BLOCK)
    b_tau = np.empty(DRIVER_BLOCK)
    b_s0 = np.empty(DRIVER_BLOCK)
    b_tsab = np.empty(DRIVER_BLOCK)
    b_guard = np.empty(DRIVER_BLOCK)
    b_comf = np.empty(DRIVER_BLOCK)
    b_emer = np.empty(DRIVER_BLOCK)
    b_v = np.empty(DRIVER_BLOCK)
    b_x = np.empty(DRIVER_BLOCK)
    b_lim = np.empty(DRIVER_BLOCK)
    b_mgap = np.empty(DRIVER_BLOCK)
    b_col = np.zeros(DRIVER_BLOCK, dtype=np.int64)
    b_brk = np.zeros(DRIVER_BLOCK, dtype=np.int64)
    b_hit = np.zeros(DRIVER_BLOCK, dtype=np.int64)
    b_was = np.zeros(DRIVER_BLOCK, dtype=np.int64)
    new = np.empty(DRIVER_BLOCK)
    gap = np.empty(DRIVER_BLOCK)
    uncertain = np.zeros(DRIVER_BLOCK, dtype=np.int64)
    free_check = np.zeros(DRIVER_BLOCK, dtype=np.int64)
    exact = np.int64(always_exact)
    for i0 in range(0, n, DRIVER_BLOCK):
        m = min(DRIVER_BLOCK, n - i0)
        for j in range(m):
            i = i0 + j
            b_a[j] = a[i]
            b_tau[j] = tau[i]
            b_s0[j] = min_gap[i]
            b_tsab[j] = two_sqrt_ab[i]
            b_guard[j] = free_gap_guard[i]
            b_comf[j] = comfort_decel[i]
            b_emer[j] = emergency_decel[i]
            b_v[j] = speed[i]
            b_x[j] = pos[i]
            b_hit[j] = colliding[i]
            b_col[j] = collisions[i]
            if derive:
                b_lim[j] = limit[i]
                b_mgap[j] = min_bumper_gap[i]
                b_brk[j] = brakings[i]
                b_was[j] = was_braking[i]
        for k in range(k_begin, k_end):
            vl = leader_speed[k - 1]
            back = leader_back[k - 1]
            back_now = leader_back[k]
            free_may_bind = np.int64(always_exact or vl > lane_max)
            # planMove, follower term (MSCFModel_IDM::_v), vectorised over the block.
            flagged = 0
            for j in range(m):
                g = (back - b_x[j] - b_s0[j]) + b_s0[j]
                new[j] = b_v[j]
                gap[j] = g
                uncertain[j] = exact
                f = free_may_bind | np.int64(g > b_guard[j]) | np.int64(b_v[j] > lane_max)
                free_check[j] = f
                flagged += f
            for _ in range(iters):
                for j in range(m):
                    nw = new[j]
                    s = nw * b_tau[j] + nw * (nw - vl) / b_tsab[j]
                    s = (s if s > 0.0 else 0.0) + b_s0[j]
                    g = gap[j]
                    g = g if g > NUMERICAL_EPS else NUMERICAL_EPS
                    p4, unsure = pow_int_products(nw / desired, 4.0)
                    acc = b_a[j] * (1.0 - p4 - (s * s) / (g * g))
                    if pow2_iters:
                        nw = nw + acc * dt * inv_iters
                    else:
                        nw = nw + acc * dt / iters
                    nw = nw if nw > 0.0 else 0.0
                    if pow2_iters:
                        shrink = (nw - vl) * dt * inv_iters
                    else:
                        shrink = (nw - vl) * dt / iters
                    gap[j] = g - (shrink if shrink > 0.0 else 0.0)
                    new[j] = nw
                    u = np.int64(unsure)
                    uncertain[j] = uncertain[j] | u
                    flagged += u
            if flagged + exact > 0:  # the few drivers the vectorised sweep cannot decide
                for j in range(m):
                    if uncertain[j] | free_check[j]:
                        v = b_v[j]
                        if uncertain[j]:
                            new[j] = idm_speed(back - b_x[j] - b_s0[j], v, vl, lane_max,
                                               b_a[j], b_tau[j], b_s0[j], b_tsab[j], delta, dt,
                                               iters, True)
                        if free_check[j]:
                            dist = lane_end - b_x[j] - lane_max * dt
                            v_free = arrival_free_speed(v, dist, lane_max, b_a[j], b_tau[j],
                                                        b_tsab[j], delta, dt, iters)
                            new[j] = min(new[j], v_free)
            # finalizeSpeed, executeMove, collision check; with derive also derive_chunk's
            # operations on the values it would read back (two loops: no branch inside).
            if derive:
                for j in range(m):
                    v = b_v[j]
                    v_next = finalize_speed(v, new[j], b_a[j], b_emer[j], b_comf[j],
                                            max_speed, lane_max, dt, eps_speed)
                    x = b_x[j] + v_next * dt
                    b_v[j] = v_next
                    b_x[j] = x
                    hit = np.int64(back_now - x < -NUMERICAL_EPS)
                    b_col[j] += hit & (b_hit[j] ^ 1)
                    b_hit[j] = hit
                    acc = (v_next - v) / derive_dt
                    g = leader_gap_pos[k] - (x - pos_offset)
                    lo = b_mgap[j]
                    b_mgap[j] = g if g < lo else lo
                    now = np.int64(acc <= b_lim[j])
                    b_brk[j] += now & (b_was[j] ^ 1)
                    b_was[j] = now
            else:
                for j in range(m):
                    v = b_v[j]
                    v_next = finalize_speed(v, new[j], b_a[j], b_emer[j], b_comf[j],
                                            max_speed, lane_max, dt, eps_speed)
                    x = b_x[j] + v_next * dt
                    b_v[j] = v_next
                    b_x[j] = x
                    hit = np.int64(back_now - x < -NUMERICAL_EPS)
                    b_col[j] += hit & (b_hit[j] ^ 1)
                    b_hit[j] = hit
            if keep:
                c = k - k_begin + col0
                for j in range(m):
                    out_speed[i0 + j, c] = b_v[j]
                    out_pos[i0 + j, c] = b_x[j] - pos_offset
        for j in range(m):
            i = i0 + j
            speed[i] = b_v[j]
            pos[i] = b_x[j]
            colliding[i] = b_hit[j] != 0
            collisions[i] = b_col[j]
            if derive:
                min_bumper_gap[i] = b_mgap[j]
                brakings[i] = b_brk[j]
                was_braking[i] = b_was[j] != 0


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
