"""The package's one certified pow (ecosumo._intrinsics.pow_libm) against the C library's pow.

SUMO calls the C library's ``pow`` (std::pow) in the IDM and in PHEMlight5; the bit-exact
kernels use :func:`ecosumo._intrinsics.pow_libm`, which forms x**3 and x**4 from error-free
products where that is certainly pow's result and calls pow elsewhere. The reference here is
Python's ``math.pow``: the same C library function libsumo calls in this process.
"""

from __future__ import annotations

import math

import numpy as np

from numba import njit

from ecosumo._intrinsics import pow_int_candidates, pow_libm_array


def test_certified_pow_is_the_c_library_pow():
    rng = np.random.default_rng(16)
    x = np.r_[
        rng.uniform(0.0, 50.0, 200_000),      # PHEMlight5: speeds [m/s]
        rng.uniform(0.0, 1.3, 100_000),       # IDM: v / v0
        rng.uniform(-2.0, 2.0, 20_000),       # negative x (odd exponent keeps the sign)
        10.0 ** rng.uniform(-75, 75, 20_000),  # both margins and beyond the certified range
        0.0, -0.0, 1.0, 2.0, 0.5, 1e-3, 1e3, 1e-70, 1e70, np.inf, -np.inf, np.nan]
    for exponent in (3.0, 4.0, 2.5):  # 2.5: an IDM delta that always calls pow
        if exponent == 2.5:
            x = x[~(x < 0)]  # Python's math.pow raises where C's pow returns NaN
        want = np.array([math.pow(t, exponent) for t in x.tolist()])
        got = pow_libm_array(x, exponent)
        assert np.array_equal(got, want, equal_nan=True), exponent
        assert np.array_equal(np.signbit(got), np.signbit(want))  # signed zeros too
        if exponent != 2.5:
            # the test can fail: plain products are not pow for a good share of these arguments
            naive = x * x * x if exponent == 3.0 else (x * x) * (x * x)
            assert (want != naive)[np.isfinite(x)].mean() > 0.1
    # shape kept, 0-d included (the numpy reference of PHEMlight5 calls it on any shape)
    assert pow_libm_array(3.0, 4.0).shape == () and pow_libm_array(3.0, 4.0) == 81.0
    assert pow_libm_array(np.ones((2, 3)), 3.0).shape == (2, 3)


@njit
def _candidates(x, exponent):
    value, other = np.empty(x.size), np.empty(x.size)
    certain, bracketed = np.empty(x.size, np.bool_), np.empty(x.size, np.bool_)
    for i in range(x.size):
        value[i], other[i], certain[i], bracketed[i] = pow_int_candidates(x[i], exponent)
    return value, other, certain, bracketed


def test_uncertain_pow_is_one_of_the_two_candidates():
    """Where the product is not certainly pow's result, pow returns it or its neighbour on
    the side of the exact power (the IDM kernel then needs no pow if both give the same
    1 - p): checked on arguments chosen to be close to a rounding midpoint."""
    rng = np.random.default_rng(22)
    x = np.r_[rng.uniform(0.0, 1.3, 400_000), rng.uniform(-2.0, 2.0, 40_000),
              10.0 ** rng.uniform(-75, 75, 40_000), 0.0, -0.0, 0.5, 1.0, 1e-3, 1e70]
    for exponent in (3.0, 4.0):
        value, other, certain, bracketed = _candidates(x, exponent)
        want = np.array([math.pow(t, exponent) for t in x.tolist()])
        assert np.array_equal(value[certain], want[certain])
        assert certain[bracketed].mean() < 1.0 and not (certain & ~bracketed).any()
        doubt = bracketed & ~certain
        got = want[doubt]
        assert ((got == value[doubt]) | (got == other[doubt])).all()
        # the test can fail: pow takes the neighbour for some of them, which is one ulp off
        assert (got == other[doubt]).sum() > 0 and (got == value[doubt]).sum() > 0
        assert (np.abs(other - value) == np.spacing(np.abs(value)))[doubt].all()
