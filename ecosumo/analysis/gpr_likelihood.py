"""The GPR's likelihood, Eqs. (16)-(19): the Matern 5/2 kernel and the profiled Eq. (19).

One likelihood, :func:`profiled_likelihood`: Eq. (19) at the GLS ``beta_hat`` from a Cholesky
factor of Ky. Three callers hand it their Ky:

* :class:`FastObjective`: what L-BFGS-B maximises in ``fit_gpr``, with its gradient (Ky and the
  gradient traces by the numba passes of :mod:`ecosumo.analysis._gpr_kernel`, LAPACK between);
  it keeps each evaluation, so the fitted state at the optimum (Eq. (19), beta_hat, alpha, the
  gradient) is the evaluation that found it, not a second computation;
* :func:`posterior`: the state at hyperparameters given without an optimisation (Ky by
  :func:`matern52_ky`, numpy), and the Cholesky factor a fitted model makes when asked;
* :func:`profiled_log_marginal_likelihood`: at a scikit-learn kernel's hyperparameters (Ky by
  scikit-learn), the public reference.

Why beta is profiled out and why the gradient needs no d beta_hat / d theta term: the module
docstring of :mod:`ecosumo.analysis.gpr`. Pure numerics, standardised units throughout.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from scipy.linalg import cho_solve, cholesky, lapack
from scipy.spatial.distance import cdist
from sklearn.gaussian_process.kernels import ConstantKernel, Kernel, Matern, WhiteKernel

from ecosumo.analysis import _gpr_kernel
from ecosumo.errors import InputError

#: Basis functions h(x) of Eq. (11): none, h = 1, or h = (1, x).
BASES = ("none", "constant", "linear")
#: Bounds on the hyperparameters in standardised units (sigma_f^2, length scale, noise variance).
SIGNAL_VARIANCE_BOUNDS = (1e-4, 1e4)
LENGTH_SCALE_BOUNDS = (1e-2, 1e3)
NOISE_VARIANCE_BOUNDS = (1e-8, 1e1)
#: Added to the diagonal of Ky before the Cholesky factorisation (as scikit-learn's alpha).
JITTER = 1e-10
SQRT5 = np.sqrt(5.0)


def basis_matrix(x_std: np.ndarray, basis: str) -> np.ndarray:
    """H of Eq. (15): rows h(x_i)^T for standardised inputs.

    Parameters
    ----------
    x_std : ndarray, shape (n, d)
        Standardised inputs.
    basis : {"none", "constant", "linear"}
        h(x) = () , (1,) or (1, x_1, ..., x_d).

    Returns
    -------
    ndarray, shape (n, m)
        m = 0, 1 or d + 1.
    """
    n = x_std.shape[0]
    if basis == "none":
        return np.empty((n, 0))
    if basis == "constant":
        return np.ones((n, 1))
    if basis == "linear":
        return np.column_stack([np.ones(n), x_std])
    raise InputError("gpr: basis", f"unknown basis {basis!r}", f"use one of {BASES}")


def make_kernel(n_inputs: int, *, ard: bool = False) -> Kernel:
    """Matern 5/2 kernel of Eq. (16) plus the noise term, in standardised units.

    Parameters
    ----------
    n_inputs : int
        Number of input columns d.
    ard : bool
        False: one length scale (Eq. (16)); True: one per input.

    Returns
    -------
    sklearn Kernel
        ``ConstantKernel(1) * Matern(1, nu=2.5) + WhiteKernel(0.1)`` with this module's bounds.
    """
    length_scale = np.ones(n_inputs) if ard else 1.0
    signal = ConstantKernel(1.0, constant_value_bounds=SIGNAL_VARIANCE_BOUNDS) * Matern(
        length_scale=length_scale, length_scale_bounds=LENGTH_SCALE_BOUNDS, nu=2.5)  # Eq. (16)
    return signal + WhiteKernel(0.1, noise_level_bounds=NOISE_VARIANCE_BOUNDS)  # sigma^2 I, Eq. (14)


def matern52_ky(x_std: np.ndarray, theta: np.ndarray, ard: bool) -> np.ndarray:
    """Ky = K + sigma^2 I of Eqs. (16) and (19), no jitter, at log-hyperparameters ``theta``
    (scikit-learn's layout of ``make_kernel``): the fit's posterior at the optimum.

    numpy, one n x n at a time (ARD: one input's squared differences at a time; d of them held
    cost 128 MB at n = 2,000 and 4 inputs). L-BFGS-B sees its numba twin
    (``_gpr_kernel.matern52_lower``), tested equal to rounding; both are tested against
    scikit-learn's kernel.
    """
    signal_var = np.exp(theta[0])
    length = np.exp(theta[1:-1])
    noise_var = np.exp(theta[-1])
    if ard:  # u^2 = sum_j (x_j - x_j')^2 / l_j^2, added in input order
        div = length ** 2
        for j, col in enumerate(np.ascontiguousarray(x_std.T)):
            term = (col[:, None] - col[None, :]) ** 2 / div[j]
            if j == 0:
                u = term
            else:
                u += term
        u = np.sqrt(u, out=u)
    else:
        u = cdist(x_std, x_std) / length[0]  # r / sigma_l of Eq. (16)
    su = SQRT5 * u
    e = np.exp(-su)
    k_mat = signal_var * (1.0 + su + su * su / 3.0) * e  # Eq. (16)
    k_mat[np.diag_indices_from(k_mat)] += noise_var  # K + sigma^2 I, Eq. (19)
    return k_mat


def profiled_likelihood(solve: Callable[[np.ndarray], np.ndarray], chol_diag: np.ndarray,
                         y_std: np.ndarray, h: np.ndarray
                         ) -> tuple[float, np.ndarray, np.ndarray]:
    """Eq. (19) at beta_hat from a Cholesky factor of Ky: the one likelihood of this module.

    Parameters
    ----------
    solve : callable
        ``b -> Ky^-1 b`` by the factor (both triangular solves).
    chol_diag : ndarray, shape (n,)
        Diagonal of the factor (log det Ky = 2 sum log chol_diag).
    y_std, h
        Standardised outputs and the basis matrix H.

    Returns
    -------
    lml, beta_hat, alpha = Ky^-1 (y - H beta_hat)
    """
    if h.shape[1]:
        ki_h = solve(h)
        beta = np.linalg.solve(h.T @ ki_h, ki_h.T @ y_std)  # GLS beta_hat maximises Eq. (19)
        resid = y_std - h @ beta
    else:
        beta = np.empty(0)
        resid = y_std
    alpha = solve(resid)
    n = y_std.size
    lml = (-0.5 * resid @ alpha - np.log(chol_diag).sum()
           - 0.5 * n * np.log(2.0 * np.pi))  # Eq. (19) at beta_hat
    return float(lml), beta, alpha


@dataclass(frozen=True, eq=False)
class Posterior:
    """Eq. (19) at beta_hat and what Eq. (21) needs: the lower factor of Ky, beta_hat, alpha."""

    lml: float
    chol: np.ndarray
    beta: np.ndarray
    alpha: np.ndarray


def posterior(k_mat: np.ndarray, y_std: np.ndarray, h: np.ndarray) -> Posterior | None:
    """Profiled Eq. (19) and the factor for Eq. (21) with Ky = k_mat (jitter added in place);
    None if Ky is not positive definite."""
    k_mat[np.diag_indices_from(k_mat)] += JITTER
    try:
        chol = cholesky(k_mat, lower=True, check_finite=False)
    except np.linalg.LinAlgError:
        return None
    lml, beta, alpha = profiled_likelihood(
        lambda b: cho_solve((chol, True), b, check_finite=False), np.diag(chol), y_std, h)
    return Posterior(lml=lml, chol=chol, beta=beta, alpha=alpha)


class FastObjective:
    """-Eq. (19) and its gradient at theta, for L-BFGS-B: the numba passes of
    ``ecosumo.analysis._gpr_kernel`` around LAPACK potrf/potri, buffers reused across calls.

    The likelihood is :func:`profiled_likelihood`, as everywhere here; its gradient is
    ``d lml / d theta_k = 0.5 (alpha^T G_k alpha - tr(Ky^-1 G_k))`` with G_k = dKy/dtheta_k:
    beta_hat is stationary (envelope theorem), so there is no d beta_hat / d theta term. The
    numba kernel costs one pass over the lower triangle instead of d + 1 dense gradient matrices
    (n = 1,000, 3 inputs, one thread: 19 vs 181 ms isotropic, 50 vs 267 ms ARD against
    scikit-learn's generic kernel gradient). Tested against scikit-learn's kernel gradients.
    """

    def __init__(self, x_std: np.ndarray, y_std: np.ndarray, h: np.ndarray, ard: bool) -> None:
        self.x = np.ascontiguousarray(x_std, dtype=float)
        self.y, self.h, self.ard = y_std, h, ard
        n = self.x.shape[0]
        self.k = np.zeros((n, n), order="F")  # potrf works in place on a Fortran array
        self.su = np.empty((n, n))
        self.e = np.empty((n, n))
        #: every evaluation (theta's bytes -> :class:`Evaluation`): the fit's state at the
        #: optimum L-BFGS-B returns is one of them, not computed again (:meth:`at`)
        self.seen: dict[bytes, Evaluation] = {}
        #: the same evaluations in the order they were made (the secant pairs of
        #: ``gpr.fold_hessian``)
        self.history: list[Evaluation] = []

    def at(self, theta: np.ndarray) -> "Evaluation | None":
        """What the evaluation at exactly ``theta`` found (None if it was not evaluated or Ky
        was not positive definite there)."""
        return self.seen.get(np.asarray(theta, dtype=float).tobytes())

    def __call__(self, theta: np.ndarray) -> tuple[float, np.ndarray]:
        found = self.at(theta)
        if found is not None:
            # evaluated before (``gpr._screened_pilot``'s start, then the fit's first point):
            # the same numbers, not computed again
            self.history.append(found)
            return -found.lml, found.gradient.copy()
        signal_var, noise_var = np.exp(theta[0]), np.exp(theta[-1])
        inv_length = 1.0 / np.broadcast_to(np.exp(theta[1:-1]), (self.x.shape[1],))
        inv_length = np.ascontiguousarray(inv_length)
        k = self.k
        _gpr_kernel.matern52_lower(self.x, inv_length, signal_var, noise_var + JITTER, k.T,
                                   self.su, self.e)  # k.T: C view of the Fortran buffer; fill
        chol, info = lapack.dpotrf(k, lower=0, overwrite_a=1, clean=0)  # its upper = our lower
        if info != 0:
            return 1e25, np.zeros_like(theta)

        def solve(b: np.ndarray) -> np.ndarray:  # Ky^-1 b from the factor in place
            return lapack.dpotrs(chol, b, lower=0)[0]

        lml, beta, alpha = profiled_likelihood(solve, np.diag(chol), self.y, self.h)
        k_inv, info = lapack.dpotri(chol, lower=0, overwrite_c=1)  # upper of F = lower of C
        if info != 0:
            return 1e25, np.zeros_like(theta)
        grad = np.empty(theta.size)
        _gpr_kernel.gradient_sums(self.x, inv_length, signal_var, self.su, self.e, k_inv.T,
                                  alpha, self.ard, grad[:-1])
        grad[-1] = 0.5 * noise_var * (alpha @ alpha - np.trace(k_inv))  # G = sigma^2 I
        found = Evaluation(np.array(theta, dtype=float), lml, beta, alpha, -grad)
        self.seen[found.theta.tobytes()] = found
        self.history.append(found)
        return -lml, -grad


@dataclass(frozen=True, eq=False)
class Evaluation:
    """One :class:`FastObjective` evaluation at ``theta``: Eq. (19) at beta_hat, beta_hat,
    alpha = Ky^-1 (y - H beta_hat) and the gradient of -Eq. (19) (standardised units)."""

    theta: np.ndarray
    lml: float
    beta: np.ndarray
    alpha: np.ndarray
    gradient: np.ndarray


def profiled_log_marginal_likelihood(kernel: Kernel, x_std: np.ndarray, y_std: np.ndarray,
                                     basis: str = "linear") -> tuple[float, np.ndarray]:
    """Eq. (19) maximised over beta, at the kernel's current hyperparameters (standardised data).

    Returns
    -------
    lml : float
        Log marginal likelihood of ``y_std`` at beta_hat (``-inf`` if Ky is singular).
    beta_hat : ndarray, shape (m,)
        GLS coefficients of the basis.
    """
    x_std = as_matrix(x_std, None, "profiled_log_marginal_likelihood: x_std")
    h = basis_matrix(x_std, basis)
    # scikit-learn's own kernel matrix (WhiteKernel puts sigma^2 on the diagonal): the reference
    # against which the fast path used by fit_gpr is tested.
    post = posterior(kernel(x_std), np.asarray(y_std, float), h)
    if post is None:
        return -np.inf, np.full(h.shape[1], np.nan)
    return post.lml, post.beta


def as_matrix(x, n_cols: int | None, where: str) -> np.ndarray:
    """``x`` as a finite (n, d) float array (1-D: one column); an InputError naming ``where``."""
    arr = np.asarray(x, dtype=float)
    if arr.ndim == 1:
        arr = arr[:, None]
    if arr.ndim != 2 or (n_cols is not None and arr.shape[1] != n_cols):
        raise InputError(where, f"shape {np.shape(x)}",
                         f"give an (n, {n_cols or 'd'}) array, one column per input parameter")
    if not np.all(np.isfinite(arr)):
        raise InputError(where, "non-finite inputs", "drop drivers with missing values")
    return arr
