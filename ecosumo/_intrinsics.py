"""What the bit-exact numba kernels share (IDM engine, PHEMlight5, the personal fit): LLVM
intrinsics and the C library's ``pow``, certified.

``fma`` (one rounding, for error-free products), the reinterpretation of a float64's bits as an
int64 and back (for ulp arithmetic), and :func:`pow_libm`, the one implementation of SUMO's
``pow`` in the package (its one margin derivation is beside it; its one test is
``tests/test_exact_pow.py``). Pure numerics; nothing else from the package.
"""

from __future__ import annotations

import math

import numpy as np
from llvmlite import ir
from numba import njit, types
from numba.extending import intrinsic


@intrinsic
def fma(typingctx, x, y, z):
    """x*y + z with one rounding (llvm.fma: an FMA instruction, or libm's fma without one)."""
    sig = types.float64(types.float64, types.float64, types.float64)

    def codegen(context, builder, signature, args):
        d = ir.DoubleType()
        fn = builder.module.declare_intrinsic("llvm.fma", [d], ir.FunctionType(d, [d, d, d]))
        return builder.call(fn, args)

    return sig, codegen


@intrinsic
def float_bits(typingctx, x):
    sig = types.int64(types.float64)

    def codegen(context, builder, signature, args):
        return builder.bitcast(args[0], ir.IntType(64))

    return sig, codegen


@intrinsic
def bits_float(typingctx, n):
    sig = types.float64(types.int64)

    def codegen(context, builder, signature, args):
        return builder.bitcast(args[0], ir.DoubleType())

    return sig, codegen


# --- the C library's pow, certified ----------------------------------------------------------
#
# SUMO calls the C library's ``pow`` (IDM: ``pow(v/vDes, delta)``; PHEMlight5: ``pow(v, 3)``,
# ``pow(v, 4)``), which costs about 20 ns a call and is not always correctly rounded, so neither
# numpy's ``power`` nor a product ``(x*x)*(x*x)`` gives its bits (each differs in the last bit
# for about half of all arguments). :func:`pow_int_products` forms x**3 or x**4 with error-free
# products (FMA) to about 2^-104 relative error and rounds it once, r. Where r is *certainly*
# what pow returns, the kernels use it; elsewhere they call pow itself. The one derivation:
#
# glibc's pow (sysdeps/ieee754/dbl-64/e_pow.c, the ARM optimized-routines code) errs by at most
# the exp step's 0.511 ulp plus log's relative error 1.5 * 2^-68 amplified by |y ln x|, at
# 2^53 ulp per unit of relative error: for y <= 4 that is 0.5123 ulp for 1e-3 <= |x| <= 1e3
# (|y ln x| <= 27.7) and 0.541 ulp for 1e-70 <= |x| <= 1e70 (|y ln x| <= 645). If the exact
# power lies within m ulp of r, pow's result lies within m + bound ulp of r, which is below one
# ulp (so it is r) for m = 1 - bound: 0.4877 and 0.459, rounded down to POW_MARGIN_ULP and
# POW_MARGIN_WIDE_ULP (the ~2^-51 ulp error of the products is far inside the rounding). At a
# power of two the ulp below r is half the ulp above: such r, and |x| outside 1e-70..1e70, zero
# excepted, and non-finite x always go to pow. About 3 % of arguments near 1 go to pow.

#: Certified margin [ulp of r] for 1e-3 <= |x| <= 1e3 (see the derivation above).
POW_MARGIN_ULP = 0.485
#: Certified margin [ulp of r] for 1e-70 <= |x| <= 1e70.
POW_MARGIN_WIDE_ULP = 0.455
POW_NARROW_MIN, POW_NARROW_MAX = 1e-3, 1e3
POW_WIDE_MIN, POW_WIDE_MAX = 1e-70, 1e70
_MANTISSA = (1 << 52) - 1
_SIGN = 1 << 63


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def pow_int_candidates(x, exponent):
    """x**3 or x**4 (``exponent`` 3.0 or 4.0) from error-free products, and what is certain
    of the C library's ``pow(x, exponent)``.

    Returns
    -------
    value : float
        The correctly rounded power r (signed zero for x = +-0).
    other : float
        r's neighbour on the side of the exact power.
    certain : bool
        pow certainly returns ``value``.
    bracketed : bool
        pow certainly returns ``value`` or ``other``: pow errs by less than 0.55 ulp and the
        exact power lies within half an ulp of r, so the float one ulp beyond r on the other
        side (1 + |residual| away) and those two ulps away are out of its reach (where r's
        mantissa is not zero, so that the ulp below r is the ulp above; and within
        1e-70..1e70, where the bound holds). A caller whose result is the same for both
        candidates (``1 - p`` rounding to the same float, say) then needs no pow.

    Branch-free, so loops over it vectorise.
    """
    ax = abs(x)
    p = x * x
    e1 = fma(x, x, -p)  # x*x = p + e1 exactly
    if exponent == 3.0:
        hi = p * x
        lo = fma(p, x, -hi) + e1 * x  # x**3 = hi + lo (+ ~2^-106 relative)
    else:
        hi = p * p
        lo = fma(p, p, -hi) + 2.0 * p * e1  # x**4 = hi + lo (+ e1**2)
    r = hi + lo
    residual = (hi - r) + lo  # x**exponent - r
    r_bits = float_bits(r)
    bits = r_bits & ~_SIGN
    ulp = bits_float((bits & ~_MANTISSA) - (52 << 52))
    narrow = (ax >= POW_NARROW_MIN) & (ax <= POW_NARROW_MAX)
    wide = (ax >= POW_WIDE_MIN) & (ax <= POW_WIDE_MAX)
    margin = POW_MARGIN_ULP if narrow else POW_MARGIN_WIDE_ULP
    zero = x == 0.0
    inside = wide & ((bits & _MANTISSA) != 0)
    certain = (inside & (abs(residual) <= margin * ulp)) | zero
    # one step of the bit pattern up in magnitude where the exact power lies beyond r
    away = (residual > 0.0) == (r > 0.0)
    other = bits_float(r_bits + (1 if away else -1))
    return (hi if zero else r), other, certain, inside | zero


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def pow_int_products(x, exponent):
    """x**3 or x**4 (``exponent`` 3.0 or 4.0) from error-free products, and whether pow might
    differ from it (:func:`pow_int_candidates`).

    Returns
    -------
    value : float
        The correctly rounded power (signed zero for x = +-0).
    doubtful : bool
        True where ``value`` is not certainly the C library's ``pow(x, exponent)``; then call
        pow. Branch-free, so loops over it vectorise.
    """
    value, _, certain, _ = pow_int_candidates(x, exponent)
    return value, ~certain


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def pow_libm(x, y):
    """``pow(x, y)`` bit for bit as the C library computes it (what SUMO's ``std::pow`` calls).

    Exponents 3 and 4 take :func:`pow_int_products` where it is certain; everything else calls
    the C library's pow (numba's ``math.pow`` with a float exponent compiles to it).
    """
    if y == 3.0 or y == 4.0:
        value, doubtful = pow_int_products(x, y)
        if not doubtful:
            return value
    return math.pow(x, y)


@njit(cache=True, nogil=True, error_model="numpy")
def pow_libm_into(x, y, out):
    """``out[i] = pow_libm(x[i], y)`` over 1-D arrays."""
    for i in range(x.size):
        out[i] = pow_libm(x[i], y)


def pow_libm_array(x, y: float) -> np.ndarray:
    """:func:`pow_libm` elementwise on an array of any shape (a new float64 array)."""
    x = np.asarray(x, dtype=np.float64)
    out = np.empty(x.shape)
    pow_libm_into(np.ascontiguousarray(x).reshape(-1), float(y), out.reshape(-1))
    return out
