"""Gaussian process regression of trip fuel on driving-preference parameters, Eqs. (11)-(21).

Model (Ma & Wang, Sec. III C)::

    y = h(x)^T beta + g(x),   g ~ GP(0, k),   y_i observed with noise variance sigma^2   (11)-(14)
    k(x, x') = sigma_f^2 (1 + sqrt5 r / l + 5 r^2 / (3 l^2)) exp(-sqrt5 r / l)            (16)

with beta, the kernel hyperparameters theta = (sigma_f, l) and sigma chosen together by maximum
marginal likelihood, Eqs. (18)-(19), and predictions by Eq. (21).

Implementation
--------------
* Kernel: scikit-learn ``ConstantKernel(sigma_f^2) * Matern(l, nu=2.5) + WhiteKernel(sigma^2)``;
  isotropic (one length scale, Eq. (16)) by default, ARD (one length scale per input) on request.
* Basis h(x): scikit-learn has no explicit basis, so beta is profiled out. For fixed hyperparameters
  the maximiser of Eq. (19) over beta is the generalised-least-squares estimate
  ``beta_hat = (H^T Ky^-1 H)^-1 H^T Ky^-1 y`` with ``Ky = K + sigma^2 I``; the profiled
  log-likelihood ``L(theta) = log P(Y | X, beta_hat(theta), theta)`` is maximised over theta with
  L-BFGS-B. Because d log P / d beta = 0 at beta_hat, the gradient of the profiled likelihood is the
  ordinary GP gradient with the residual ``y - H beta_hat`` (envelope theorem), computed by the
  numba passes of ``_gpr_kernel`` (tested against scikit-learn's kernel gradients). The joint
  maximiser (beta_hat, theta_hat) is the one of Eq. (18) (maximum likelihood, not REML). This is what MATLAB's ``fitrgp`` (FitMethod "exact") does.
* Standardisation: inputs are standardised with the training mean and standard deviation of each
  column, and y with its training mean and standard deviation, before fitting; length scales are
  therefore in standard deviations of the inputs. Reported sigma_f, sigma and beta are converted
  back to the units of y (L) and of the inputs. With ``basis="none"`` the prior mean is the training
  mean of y (as scikit-learn's ``normalize_y=True``); with "constant" or "linear" the centring is
  absorbed exactly by beta.
* Predictive standard deviation and covariance (``predict(..., return_std=True)``,
  ``return_cov=True``, :meth:`GPRModel.predict_paired`) are those of the latent g at x, with beta
  treated as known (as in Eq. (21)); they exclude the observation noise sigma.

Rooms: the likelihood, Eqs. (16)-(19), is :mod:`ecosumo.analysis.gpr_likelihood`; this module
fits it and predicts (Eq. (21)); :mod:`ecosumo.analysis.gpr_cv` cross-validates the fit (Table 5's
k-fold, and the exact leave-one-out at fixed hyperparameters).
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
from scipy.linalg import cholesky, solve_triangular
from scipy.optimize import OptimizeResult, minimize
from sklearn.base import BaseEstimator, RegressorMixin
from sklearn.exceptions import NotFittedError
from sklearn.gaussian_process.kernels import Kernel
from threadpoolctl import threadpool_limits

from ecosumo.analysis.gpr_likelihood import (BASES, FastObjective, as_matrix, basis_matrix,
                                             JITTER, Posterior, make_kernel, matern52_ky,
                                             posterior)
from ecosumo.errors import InputError


@dataclass(frozen=True, eq=False)
class GPRModel:
    """A fitted GPR (Eqs. (11)-(21)).

    The fitted state others need is public, named as scikit-learn's
    ``GaussianProcessRegressor`` names it (``X_train_``, ``L_``, ``alpha_``): like there, the
    factor and the weights are in the standardised units the GPR was fitted in.

    Attributes
    ----------
    basis : str
        "none", "constant" or "linear".
    ard : bool
        True if one length scale per input.
    kernel : sklearn Kernel
        Fitted kernel in standardised units (``k1`` signal, ``k2`` noise).
    sigma_f : float
        Signal standard deviation of Eq. (16), in the units of y [L].
    length_scale : ndarray, shape (1,) or (d,)
        Length scale(s) of Eq. (16) in standard deviations of the inputs [-].
    sigma_noise : float
        Noise standard deviation sigma of Eq. (14), in the units of y [L].
    beta : ndarray, shape (m,)
        Basis coefficients in original units: (intercept [L], slope per input unit [L/unit]...)
        for "linear", (intercept,) for "constant", empty for "none".
    beta_standardized : ndarray, shape (m,)
        The same in standardised units (as estimated).
    log_marginal_likelihood : float
        Eq. (19) at the optimum, for y in its original units.
    x_mean, x_scale : ndarray, shape (d,)
        Input standardisation (training mean and standard deviation).
    y_mean, y_scale : float
        Output standardisation.
    fit_time_s : float
        Wall time of the fit [s].
    feature_names : tuple of str
        Input column names (may be empty).
    X_train_ : ndarray, shape (n, d)
        The training inputs, standardised (:meth:`standardize`).
    L_ : ndarray, shape (n, n)
        Lower Cholesky factor of Ky = K + (sigma^2 + jitter) I at the fitted hyperparameters
        (standardised units). Factorised when first asked for (Eq. (21)'s variance, a
        leave-one-out): the mean needs only ``alpha_``, which the fit's own evaluation at the
        optimum found (issue 22: nothing computed twice).
    alpha_ : ndarray, shape (n,)
        ``Ky^-1 (y_std - H beta_hat)``, the weights of Eq. (21) (standardised units).
    theta_ : ndarray
        The fitted log-hyperparameters exactly as optimised (``kernel.theta`` is them after an
        exp and a log).
    gradient_ : ndarray or None
        The gradient of -Eq. (19) there, from the fit's evaluation (None without one):
        :func:`likelihood_hessian` starts from it.
    secant_hessian_ : ndarray or None
        A fit from its pilot: the Hessian of -Eq. (19) per driver at the optimum estimated from
        the fit's own evaluations (BFGS updates of the pilot's, :func:`fold_hessian`); None
        when it cannot be trusted or there was no pilot.
    """

    basis: str
    ard: bool
    kernel: Kernel
    sigma_f: float
    length_scale: np.ndarray
    sigma_noise: float
    beta: np.ndarray
    beta_standardized: np.ndarray
    log_marginal_likelihood: float
    x_mean: np.ndarray
    x_scale: np.ndarray
    y_mean: float
    y_scale: float
    fit_time_s: float
    feature_names: tuple[str, ...]
    X_train_: np.ndarray
    alpha_: np.ndarray
    theta_: np.ndarray
    gradient_: np.ndarray | None = None
    secant_hessian_: np.ndarray | None = None
    _factor: np.ndarray | None = field(default=None, repr=False)
    _y_std: np.ndarray | None = field(default=None, repr=False)  # the standardised outputs

    @property
    def L_(self) -> np.ndarray:
        """The lower Cholesky factor of Ky at ``theta_`` (the class docstring), computed once."""
        if self._factor is None:
            k_y = matern52_ky(self.X_train_, self.theta_, self.ard)
            k_y[np.diag_indices_from(k_y)] += JITTER
            try:
                factor = cholesky(k_y, lower=True, check_finite=False)
            except np.linalg.LinAlgError:
                raise InputError("fit_gpr", "covariance matrix not positive definite at the "
                                 "optimum", "remove duplicated drivers or raise the noise "
                                 "bound") from None
            object.__setattr__(self, "_factor", factor)  # frozen: set once, here
        return self._factor

    def _fitted_on(self, y_std: np.ndarray) -> bool:
        """True if ``y_std`` are the standardised outputs this model was fitted on."""
        return self._y_std is not None and np.array_equal(y_std, self._y_std)

    def standardize(self, x) -> np.ndarray:
        """Inputs in original units, (n_new, d) or (n_new,) for d = 1, in the standardised
        units of ``X_train_`` (training mean and standard deviation of each column)."""
        return (as_matrix(x, self.x_mean.size, "GPRModel: x") - self.x_mean) / self.x_scale

    def _mean_and_v(self, x_std: np.ndarray, with_v: bool = True
                    ) -> tuple[np.ndarray, np.ndarray | None]:
        """Eq. (21)'s mean [units of y] and ``L^-1 K(X, x)`` at standardised x."""
        k_star = self.kernel.k1(x_std, self.X_train_)
        mean_std = basis_matrix(x_std, self.basis) @ self.beta_standardized + k_star @ self.alpha_
        mean = self.y_mean + self.y_scale * mean_std  # Eq. (21)
        v = (solve_triangular(self.L_, k_star.T, lower=True, check_finite=False) if with_v
             else None)
        return mean, v

    def predict(self, x, return_std: bool = False, return_cov: bool = False):
        """Eq. (21): ``h(x)^T beta + K(x, X) (K + sigma^2 I)^-1 (Y - H beta)``.

        Parameters
        ----------
        x : array_like, shape (n_new, d) or (n_new,) for d = 1
            Inputs in original units, columns as in the fit.
        return_std : bool
            Also return the latent standard deviation (beta known, noise excluded) [L].
        return_cov : bool
            Also return the latent covariance of the points (beta known, noise excluded)
            [L^2]. At most one of ``return_std`` and ``return_cov`` (as scikit-learn).

        Returns
        -------
        mean : ndarray, shape (n_new,) [L]
        std : ndarray, shape (n_new,) [L]
            Only if ``return_std``.
        cov : ndarray, shape (n_new, n_new) [L^2]
            Only if ``return_cov``.
        """
        if return_std and return_cov:
            raise InputError("GPRModel.predict", "return_std and return_cov both set",
                             "ask for one (the std is the square root of the cov's diagonal)")
        x_std = self.standardize(x)
        mean, v = self._mean_and_v(x_std, with_v=return_std or return_cov)
        if return_std:
            var_std = self.kernel.k1.diag(x_std) - np.einsum("ij,ij->j", v, v)
            return mean, self.y_scale * np.sqrt(np.clip(var_std, 0.0, None))
        if return_cov:
            return mean, self.y_scale ** 2 * (self.kernel.k1(x_std) - v.T @ v)
        return mean

    def predict_paired(self, x, x_other) -> PairedPosterior:
        """The joint posterior of the latent g at paired rows ``(x_k, x_other_k)``, without the
        n_new x n_new covariance ``predict(..., return_cov=True)`` would build.

        Parameters
        ----------
        x : array_like, shape (n_new, d) or (n_new,) for d = 1
            Inputs in original units.
        x_other : array_like, shape (n_new, d) or (1, d)
            Their partners; one row is paired with every row of ``x``.

        Returns
        -------
        PairedPosterior
        """
        xs, rs = self.standardize(x), self.standardize(x_other)
        m_x, v_x = self._mean_and_v(xs)
        m_r, v_r = self._mean_and_v(rs)
        if rs.shape[0] == 1:
            v_r, m_r, rs = (np.repeat(v_r, xs.shape[0], axis=1), np.repeat(m_r, xs.shape[0]),
                            np.repeat(rs, xs.shape[0], axis=0))
        elif rs.shape != xs.shape:
            raise InputError("GPRModel.predict_paired: x_other", f"shape {rs.shape} for "
                             f"{xs.shape[0]} rows of x", "give one row, or one per row of x")
        k1 = self.kernel.k1
        cross = np.empty(xs.shape[0])  # k1(x_k, x_other_k), in blocks (a 6561-point grid's
        for s in range(0, xs.shape[0], 512):  # full matrix is big)
            cross[s:s + 512] = np.diag(k1(xs[s:s + 512], rs[s:s + 512]))
        return PairedPosterior(
            mean=m_x, mean_other=m_r,
            var=np.clip(k1.diag(xs) - np.einsum("ij,ij->j", v_x, v_x), 0.0, None),
            var_other=np.clip(k1.diag(rs) - np.einsum("ij,ij->j", v_r, v_r), 0.0, None),
            cov=cross - np.einsum("ij,ij->j", v_x, v_r))


@dataclass(frozen=True, eq=False)
class PairedPosterior:
    """:meth:`GPRModel.predict_paired`: the latent g (noise excluded, beta known) at paired rows.

    ``mean`` and ``mean_other`` are in the units of y. ``var``, ``var_other`` and ``cov`` are
    the variances of g(x_k), g(x_other_k) and their covariance in standardised units, as
    ``L_`` and ``alpha_`` (times ``y_scale**2`` for [units of y]^2): a caller that adds the
    noise ``(sigma_noise / y_scale)**2`` or weights them takes one square root at the end.
    """

    mean: np.ndarray
    mean_other: np.ndarray
    var: np.ndarray
    var_other: np.ndarray
    cov: np.ndarray


def fit_gpr(x, y, *, basis: str = "linear", ard: bool = False, n_restarts: int = 0,
            seed: int = 0, feature_names: Sequence[str] = (),
            blas_threads: int | None = 1, theta0: np.ndarray | None = None,
            optimize: bool = True, hessian: np.ndarray | None = None,
            pilot: int | None = None) -> GPRModel:
    """Fit Eqs. (11)-(19) by maximum (profiled) marginal likelihood.

    Parameters
    ----------
    x : array_like, shape (n, d) or (n,)
        Inputs (the driving-preference parameters with p < 0.05, see ``select_features``).
    y : array_like, shape (n,) [L]
        Trip fuel.
    basis : {"none", "constant", "linear"}
        h(x) of Eq. (11). The paper does not say which; "linear" is our default (MATLAB
        ``fitrgp``'s default is "constant").
    ard : bool
        One length scale per input instead of the isotropic Eq. (16).
    n_restarts : int
        Extra L-BFGS-B starts from log-uniform random hyperparameters within the bounds. The
        first start is always sigma_f^2 = 1, l = 1, sigma^2 = 0.1 in standardised units; the
        default of no extra start is MATLAB ``fitrgp``'s single optimisation.
    seed : int
        Seed of the restart points.
    feature_names : sequence of str
        Optional names of the input columns (kept on the model).
    theta0 : ndarray, optional
        First start of the optimisation, log-hyperparameters in standardised units in
        scikit-learn's layout (``model.kernel.theta`` of an earlier fit on similar data, e.g.
        the full data set before its cross-validation folds). It only changes where L-BFGS-B
        starts, so a fold converges in fewer evaluations; default: the fixed start below.
    optimize : bool
        False: no optimisation, the hyperparameters are ``theta0`` as given (which is then
        required) and only beta (GLS) and the posterior are computed on (x, y): one Cholesky
        factorisation instead of one per likelihood evaluation (``gpr_cv.cross_validate_gpr``
        can refit folds so; Table 5 does not: it is optimistic, docs/statistics.md).
    hessian : ndarray, optional
        With ``theta0``: the Hessian of -Eq. (19) per driver at ``theta0`` on similar data
        (:func:`fold_hessian` of the full data set's fit, for its cross-validation folds).
        L-BFGS-B then runs in coordinates this Hessian (times n) makes round
        (:func:`_preconditioned_lbfgsb`): 5-12 likelihood evaluations instead of 15-40, the
        same maximum of the same likelihood to the optimiser's tolerance.
    pilot : int, optional
        Without ``theta0``: first fit ``pilot`` evenly spaced drivers (O(pilot^3) per
        evaluation: at 250 of 1,000, 1/64 of the cost), on two such subsets (disjoint but
        for the last driver), then start the full fit at the pilot optimum with the higher
        Eq. (19) on all the drivers, with that pilot's Hessian (as ``hessian``): 11-21
        full-size evaluations (the screen's included) instead of 17-31 on paper.toml. A pilot
        optimum on a bound, or where Ky is not positive definite, is not used (with neither
        usable, the fit starts as without). The same likelihood and bounds, the same maximum to the
        optimiser's tolerance (docs/statistics.md, issue 22); one subset alone could choose
        the basin (:func:`_screened_pilot`).
    blas_threads : int or None
        BLAS threads during the fit (``threadpoolctl``). One thread is the default because the
        n x n factorisations at n <= a few thousand are faster single-threaded on a shared
        machine (n = 1,000: 1.1-1.3 s with 1 thread vs 2.0-2.3 s with 2 on our 2-core box) and
        because Monte Carlo workers run in parallel; None leaves the BLAS setting alone.

    Returns
    -------
    GPRModel
    """
    return GPRFuelRegressor(basis=basis, ard=ard, n_restarts=n_restarts, random_state=seed,
                            blas_threads=blas_threads, theta0=theta0, optimize=optimize,
                            hessian=hessian, pilot=pilot,
                            feature_names=tuple(feature_names)).fit(x, y).model_


def _fit_gpr(x, y, *, basis: str, ard: bool, n_restarts: int, seed: int,
             feature_names: Sequence[str], theta0: np.ndarray | None = None,
             optimize: bool = True, hessian: np.ndarray | None = None,
             pilot: int | None = None) -> GPRModel:
    t0 = time.perf_counter()
    x_arr = as_matrix(x, None, "fit_gpr: x")
    y_arr = np.asarray(y, dtype=float)
    if y_arr.shape != (x_arr.shape[0],) or not np.all(np.isfinite(y_arr)):
        raise InputError("fit_gpr: y", f"shape {y_arr.shape} for {x_arr.shape[0]} inputs, or "
                         "non-finite values", "give one finite trip fuel per driver")
    if basis not in BASES:
        raise InputError("fit_gpr: basis", f"unknown basis {basis!r}", f"use one of {BASES}")
    n, d = x_arr.shape
    m = basis_matrix(x_arr[:1], basis).shape[1]
    if n < m + 2:
        raise InputError("fit_gpr", f"{n} samples for a basis of {m} functions",
                         "give more drivers")
    if pilot is not None and not (isinstance(pilot, (int, np.integer)) and pilot >= m + 2):
        raise InputError("fit_gpr: pilot", f"{pilot!r} drivers: a pilot fit of basis {basis!r} "
                         f"needs a whole number of at least {m + 2}",
                         "give e.g. 250 (the study's), or None for no pilot")
    x_mean, x_scale = x_arr.mean(axis=0), x_arr.std(axis=0)
    if np.any(x_scale == 0):
        raise InputError("fit_gpr: x", f"constant input column(s) {np.flatnonzero(x_scale == 0)}",
                         "drop inputs that do not vary")
    y_mean, y_scale = float(y_arr.mean()), float(y_arr.std())
    if y_scale == 0:
        raise InputError("fit_gpr: y", "all fuel values are equal", "nothing to regress")
    x_std = (x_arr - x_mean) / x_scale  # standardised inputs
    y_std = (y_arr - y_mean) / y_scale
    h = basis_matrix(x_std, basis)
    kernel0 = make_kernel(d, ard=ard)
    bounds = kernel0.bounds

    if not optimize and theta0 is None:
        raise InputError("fit_gpr: optimize", "False without theta0",
                         "pass the hyperparameters to use (model.kernel.theta of a fit)")
    rng = np.random.default_rng(seed)
    first = kernel0.theta if theta0 is None else np.clip(np.asarray(theta0, float),
                                                           bounds[:, 0], bounds[:, 1])
    if first.shape != kernel0.theta.shape:
        raise InputError("fit_gpr: theta0", f"shape {first.shape}, the kernel has "
                         f"{kernel0.theta.shape}", "pass model.kernel.theta of a fit with the "
                         "same inputs and kernel")
    objective = FastObjective(x_std, y_std, h, ard) if optimize else None
    from_pilot = False  # a fit from its pilot's optimum runs to scipy's tolerance, folds do not
    if optimize and pilot is not None and theta0 is None and hessian is None and n > 2 * pilot:
        pilot_fit, take = _screened_pilot(objective, x_arr, y_arr, int(pilot), bounds,
                                          basis=basis, ard=ard, seed=seed,
                                          feature_names=feature_names)
        if pilot_fit is not None:  # else (no usable pilot optimum) as without a pilot
            theta0 = first = pilot_fit.kernel.theta
            hessian = likelihood_hessian(pilot_fit, y_arr[take])
            from_pilot = True
    if optimize:
        starts = [first] + [rng.uniform(bounds[:, 0], bounds[:, 1])
                            for _ in range(int(n_restarts))]
        best = None
        for i, start in enumerate(starts):
            if i == 0 and hessian is not None and theta0 is not None:
                res = _preconditioned_lbfgsb(objective, start,
                                             n * np.asarray(hessian, float), bounds,
                                             tolerance=None if from_pilot else LML_TOLERANCE)
            else:
                res = _lbfgsb(objective, start, bounds=bounds)  # Eq. (18)
            if best is None or res.fun < best.fun:
                best = res
        theta = best.x
        found = objective.at(theta)  # L-BFGS-B returns a point it evaluated
        secant = (_secant_hessian(objective.history, n * np.asarray(hessian, float), theta,
                                  bounds) if from_pilot and not n_restarts else None)  # one path
        secant = None if secant is None else secant / n  # per driver, as likelihood_hessian
        del objective  # its n x n buffers, before the posterior's
    else:
        theta, found, secant = first, None, None
    kernel = kernel0.clone_with_theta(theta)
    if found is not None:  # Eq. (19), beta_hat and alpha as evaluated there; L_ on demand
        post = Posterior(lml=found.lml, chol=None, beta=found.beta, alpha=found.alpha)
    else:
        post = posterior(matern52_ky(x_std, theta, ard), y_std, h)
    if post is None:
        raise InputError("fit_gpr", "covariance matrix not positive definite at the optimum",
                         "remove duplicated drivers or raise the noise bound")

    beta_std = post.beta
    if basis == "linear":
        slopes = y_scale * beta_std[1:] / x_scale
        intercept = y_mean + y_scale * beta_std[0] - slopes @ x_mean
        beta = np.concatenate([[intercept], slopes])
    elif basis == "constant":
        beta = np.array([y_mean + y_scale * beta_std[0]])
    else:
        beta = np.empty(0)
    return GPRModel(
        basis=basis,
        ard=ard,
        kernel=kernel,
        sigma_f=float(y_scale * np.sqrt(kernel.k1.k1.constant_value)),
        length_scale=np.atleast_1d(np.asarray(kernel.k1.k2.length_scale, dtype=float)),
        sigma_noise=float(y_scale * np.sqrt(kernel.k2.noise_level)),
        beta=beta,
        beta_standardized=beta_std,
        log_marginal_likelihood=post.lml - n * np.log(y_scale),  # change of variables y -> y_std
        x_mean=x_mean,
        x_scale=x_scale,
        y_mean=y_mean,
        y_scale=y_scale,
        fit_time_s=time.perf_counter() - t0,
        feature_names=tuple(feature_names),
        X_train_=x_std,
        alpha_=post.alpha,
        theta_=np.array(theta, dtype=float),
        gradient_=None if found is None else found.gradient,
        secant_hessian_=secant,
        _factor=post.chol,
        _y_std=y_std,
    )


def _inside(theta: np.ndarray, bounds: np.ndarray) -> bool:
    """Every log-hyperparameter more than 1e-6 inside its bounds (the tolerance to which
    L-BFGS-B and ``_preconditioned_lbfgsb`` hold one on a bound)."""
    return bool(np.all((theta > bounds[:, 0] + 1e-6) & (theta < bounds[:, 1] - 1e-6)))


#: The pilot fits' subsets: evenly spaced drivers from the first, and from half a spacing on
#: (its last spot, past the last driver, clipped to it: with more than twice as many drivers
#: as the pilot has, the two share that driver only).
PILOT_SHIFTS = (0.0, 0.5)


def _screened_pilot(objective, x_arr: np.ndarray, y_arr: np.ndarray, pilot: int,
                    bounds: np.ndarray, **fit_kw):
    """The pilot fit a fit of all ``n`` drivers starts from, and its drivers.

    One pilot fit per subset of ``PILOT_SHIFTS`` (``pilot`` evenly spaced drivers each, fitted
    as without a pilot, from the fixed start); of those whose optimum lies inside the bounds
    (on sigma_f^2's bound the optimum is a ridge to infinity), the one whose optimum has the
    higher Eq. (19) on all ``n`` drivers (``objective``; a tie: the first). A single subset can
    choose the likelihood's basin: on paper.toml local/f150's isotropic fit has a second one of
    near-zero noise (log sigma^2 ~ -16), 115-119 below the optimum in Eq. (19), and one of the
    two 250-driver subsets (one of the two 400-driver ones) has its optimum there; on all the
    drivers that start is the worse one in each case, and the fit from the other reaches the
    optimum of the fit without a pilot (docs/statistics.md, eighth round). The screen costs a
    second pilot fit (n = 250: each of its evaluations 1/64 of a full-size one) and one
    full-size evaluation; the chosen start's evaluation is the fit's first. (None, None) when
    no optimum is inside the bounds with Ky positive definite there on all the drivers (the
    fit then starts as without a pilot).
    """
    n = y_arr.size
    candidates = []
    for shift in PILOT_SHIFTS:
        spots = np.linspace(0, n - 1, pilot) + shift * (n - 1) / (pilot - 1)
        take = np.unique(spots.clip(0, n - 1).round().astype(int))
        fit = _fit_gpr(x_arr[take], y_arr[take], n_restarts=0, **fit_kw)
        theta = fit.kernel.theta
        if _inside(theta, bounds):
            value = objective(theta)[0]
            if objective.at(theta) is not None:  # Ky positive definite there on all drivers
                candidates.append((value, len(candidates), fit, take))
    if not candidates:
        return None, None
    _, _, fit, take = min(candidates, key=lambda c: c[:2])
    objective.history.clear()  # the screen's points are no steps of the fit (its secant pairs)
    return fit, take


class _LastCall:
    """``objective`` remembering its last evaluation (L-BFGS-B's first call repeats a point
    already evaluated for its tolerance)."""

    def __init__(self, objective) -> None:
        self.objective, self.key, self.value = objective, None, None

    def __call__(self, theta: np.ndarray):
        key = np.asarray(theta, float).tobytes()
        if key != self.key:
            self.key, self.value = key, self.objective(theta)
        return self.value


class _LeftBounds(Exception):
    """A preconditioned run heading far past a bound (``_preconditioned_lbfgsb``)."""


#: A likelihood evaluation within this of the run's best point (max over the coordinates L-BFGS-B
#: steps in: log-hyperparameters, or the whitened z of ``_preconditioned_lbfgsb``) that does not
#: improve on it by more than Eq. (19)'s rounding is a stall; STALL_CALLS of them in a row end
#: the run at its best point (:func:`_lbfgsb`).
STALL_STEP = 1e-6
STALL_CALLS = 3


class _Stalled(Exception):
    """An L-BFGS-B run probing below the resolution of Eq. (19) (:func:`_lbfgsb`)."""


def _lbfgsb(fun, x0: np.ndarray, **kwargs):
    """``scipy.optimize.minimize(fun, x0, jac=True, method="L-BFGS-B", **kwargs)``, ended at its
    best point once its line search only probes the rounding of Eq. (19).

    Near an optimum on a bound, or where the likelihood's curvature is large, the last
    predicted gain of an iteration (~1e-7 in Eq. (19) at n = 1,000) is as small as the rounding
    of Eq. (19) itself; scipy's relative tolerance (2.2e-9 of |Eq. (19)|, ~1e-6) then cannot be
    met by an accepted step, and its line search went on probing steps of 1e-11 to 1e-14 around
    the same point until it failed: 46 of a fit's 59 evaluations on paper.toml (issue 22).
    Here STALL_CALLS evaluations in a row within STALL_STEP of the best point, none better by
    more than 1e-9 of |Eq. (19)|, end the run there as converged: the point it would have
    returned, to 1e-6 in x. Runs that do not stall are untouched.
    """
    best = {"f": np.inf, "x": None, "g": None, "stalls": 0, "calls": 0}

    def watched(x):
        f, g = fun(x)
        best["calls"] += 1
        near = best["x"] is not None and np.max(np.abs(x - best["x"])) <= STALL_STEP
        gain = best["f"] - f
        best["stalls"] = best["stalls"] + 1 if near and gain <= 1e-9 * max(1.0, abs(f)) else 0
        if f < best["f"]:
            best.update(f=f, x=np.array(x, dtype=float), g=np.array(g, dtype=float))
        if best["stalls"] >= STALL_CALLS:
            raise _Stalled
        return f, g

    try:
        return minimize(watched, x0, jac=True, method="L-BFGS-B", **kwargs)
    except _Stalled:
        return OptimizeResult(x=best["x"], fun=best["f"], jac=best["g"], nfev=best["calls"],
                              nit=0, success=True, status=0,
                              message="stalled at the resolution of Eq. (19)")


#: Where the cross-validation folds' preconditioned L-BFGS-B runs (:func:`_preconditioned_lbfgsb`
#: with ``tolerance``; a fit from its pilot runs to scipy's defaults) stop: when an iteration raises Eq. (19) by less than this
#: [log-likelihood units] (``ftol`` = this / |-Eq. (19)| at the start) or the gradient in the
#: whitened coordinates, where -Eq. (19) rises by about |g|^2 / 2, is below sqrt(2 x this).
#: scipy's defaults (ftol 2.2e-9 relative, gtol 1e-5) ask for ~1e-6 and ~1e-10 here: far below
#: what the data resolve (hyperparameters one standard error apart differ by ~0.5 in Eq. (19)).
#: On paper.toml this halves the folds' evaluations (339 -> 177) and moves Table 5's CV R^2 and
#: RMSE by at most 0.1 % of their 95 % interval widths (docs/statistics.md, issue 22). Not for
#: the full fits: along an ARD length scale the data leave open, a stop 1e-3 short of the optimum
#: moved the quick study's test-set KL by 3.7 % of its interval width.
LML_TOLERANCE = 1e-3


def _preconditioned_lbfgsb(objective, theta0: np.ndarray, hess: np.ndarray,
                           bounds: np.ndarray, attempts: int = 4,
                           tolerance: float | None = None):
    """Minimise ``objective`` (-Eq. (19) and its gradient) from a nearby optimum ``theta0``.

    L-BFGS-B on z with theta = start + C z, C = U diag(w)^-1/2 from the eigenvectors U and
    eigenvalues w of ``hess`` (a Hessian of the same likelihood on similar data, scaled to this
    n): in z the likelihood's long, curved ridge along (sigma_f, l) is about round, which
    L-BFGS-B's first, identity Hessian assumes, so it converges in 5-12 evaluations (3-8 to a
    ``tolerance`` of 1e-3 in Eq. (19), e.g. ``LML_TOLERANCE``) instead of 15-40. The bounds are
    box bounds on theta, not on z, so they are kept by an active set:
    hyperparameters at a bound (sigma_f^2 = 1e4 happens) are held there and the others
    optimised; one the optimum crosses is held at that bound next, one whose gradient no longer
    presses against its bound (Karush-Kuhn-Tucker) is released, and the run is repeated from
    there; one a run heads more than 1 (in log units) past is held at that bound, the others
    taken from the best point inside the bounds so far. After ``attempts`` such runs, after a
    run that fails (30 evaluations at most), or with a Hessian that is not positive definite on
    the free hyperparameters, L-BFGS-B runs on theta with its bounds from the best point inside
    them. The same local maximum of the same likelihood, to ``tolerance`` in
    Eq. (19) if given (else, and in the hand-over run, to scipy's default tolerance).
    """
    lo, hi = bounds[:, 0], bounds[:, 1]
    objective = _LastCall(objective)
    theta = np.clip(np.asarray(theta0, float), lo, hi)
    held_lo, held_hi = theta <= lo + 1e-6, theta >= hi - 1e-6
    theta = np.where(held_lo, lo, np.where(held_hi, hi, theta))
    spent = 0
    best = {"f": np.inf, "theta": theta}  # the lowest point inside the bounds evaluated
    for _ in range(attempts):
        free = ~(held_lo | held_hi)
        if not free.any():
            break
        w, u = np.linalg.eigh(hess[np.ix_(free, free)])
        if w.min() <= 0:
            break
        c = u / np.sqrt(w)
        start, last = theta.copy(), {}

        def in_z(z, start=start, c=c, free=free, last=last):
            t = start.copy()
            t[free] += c @ z
            if np.any(t < lo - 1.0) or np.any(t > hi + 1.0):  # far past a bound (e^1):
                raise _LeftBounds(t)  # the optimum is on it: held there next
            last["n"] = last.get("n", 0) + 1
            f, g = objective(t)
            last["g"] = g
            if f < best["f"] and np.all(t >= lo) and np.all(t <= hi):
                best["f"], best["theta"] = f, t
            return f, c.T @ g[free]

        options = {"maxfun": 30}
        if tolerance is not None:
            f_start = abs(objective(start)[0])  # remembered: L-BFGS-B's first call
            options.update(ftol=tolerance / max(1.0, f_start), gtol=np.sqrt(2.0 * tolerance))
        try:
            res = _lbfgsb(in_z, np.zeros(int(free.sum())), options=options)
        except _LeftBounds as away:
            # hold the hyperparameters it headed past at their bounds, the others from the
            # best point inside the bounds so far (on local traffic's isotropic fit: up the
            # ridge to sigma_f^2's bound), and run again
            spent += last.get("n", 0)
            t = away.args[0]
            held_lo, held_hi = held_lo | (t < lo - 1.0), held_hi | (t > hi + 1.0)
            theta = np.where(held_lo, lo, np.where(held_hi, hi, best["theta"]))
            continue
        spent += int(res.nfev)
        if not res.success:  # e.g. off along the ridge to sigma_f, l -> inf: bounds needed
            break
        new = start.copy()
        new[free] += c @ res.x
        g = last["g"]
        out_lo, out_hi = new < lo, new > hi
        release = (held_lo & (g < 0)) | (held_hi & (g > 0))
        if res.success and not (out_lo.any() or out_hi.any() or release.any()):
            res.x, res.nfev = new, spent
            return res
        theta = np.clip(new, lo, hi)
        held_lo, held_hi = (held_lo | out_lo) & ~release, (held_hi | out_hi) & ~release
        theta = np.where(held_lo, lo, np.where(held_hi, hi, theta))
    if np.isfinite(best["f"]):  # from the best point inside the bounds evaluated so far
        theta = best["theta"]
    res = _lbfgsb(objective, theta, bounds=bounds)
    res.nfev += spent
    return res


#: :func:`_secant_hessian` is trusted when every eigenvalue of it against the pilot's (times n)
#: lies within this factor of 1. On paper.toml the forward differences at the full optimum are
#: 0.06-4.6 times the pilot's in the six fits inside their bounds (0.017-14 on a bound); the
#: secant estimate where the run held a bound had an eigenvalue of 1e4.
SECANT_TRUST = 100.0


def _secant_hessian(history, h0: np.ndarray, theta: np.ndarray, bounds: np.ndarray
                    ) -> np.ndarray | None:
    """The Hessian of -Eq. (19) at a fit's optimum ``theta`` from the fit's own evaluations:
    BFGS updates of ``h0`` (the pilot's Hessian times n) by each pair of consecutive
    evaluations (s = theta step, y = gradient change; pairs with s.y <= 0 skipped), the
    curvature the run measured on its way. None (use forward differences) with an optimum on a
    bound (the run then moved in fewer dimensions than the Hessian has), with fewer pairs
    than hyperparameters, or with a result not positive definite or off ``h0`` by more than
    SECANT_TRUST in any direction."""
    if not _inside(theta, bounds):
        return None
    h, used = h0.copy(), 0
    for e0, e1 in zip(history, history[1:]):
        s, y = e1.theta - e0.theta, e1.gradient - e0.gradient
        sy = float(s @ y)
        if sy <= 1e-10 * np.linalg.norm(s) * np.linalg.norm(y):
            continue
        hs = h @ s
        h = h - np.outer(hs, hs) / float(s @ hs) + np.outer(y, y) / sy
        used += 1
    if used < theta.size:
        return None
    w0, u0 = np.linalg.eigh(h0)
    if w0.min() <= 0:
        return None
    c = u0 / np.sqrt(w0)  # h0^-1/2: the eigenvalues of c^T h c are h's against h0's
    ratio = np.linalg.eigvalsh(c.T @ h @ c)
    if ratio.min() < 1.0 / SECANT_TRUST or ratio.max() > SECANT_TRUST:
        return None
    return 0.5 * (h + h.T)


def fold_hessian(model: "GPRModel", y) -> np.ndarray:
    """The Hessian of -Eq. (19) per driver that a fit's cross-validation folds are
    preconditioned with (:func:`fit_gpr`'s ``hessian``): the fit's own secant estimate
    (``secant_hessian_``) when it has a trusted one and was fitted on these ``y``, else
    :func:`likelihood_hessian` (one full-size evaluation per hyperparameter). Either only
    chooses the folds' coordinates: the same likelihood, bounds and optimum.

    On paper.toml the secant estimate's eigenvalues are within 18 % of the forward differences'
    for the six fits strictly inside their bounds, and the folds take as many evaluations with
    it (177 -> 178); the 26 full-size evaluations of those six Hessians are not made (issue 22).
    """
    y_std = (np.asarray(y, dtype=float) - model.y_mean) / model.y_scale
    if model.secant_hessian_ is not None and model._fitted_on(y_std):
        return model.secant_hessian_
    return likelihood_hessian(model, y)


def likelihood_hessian(model: "GPRModel", y, eps: float = 1e-4) -> np.ndarray:
    """Hessian of -Eq. (19) per driver at a fit's hyperparameters, standardised units.

    ``y`` are the outputs the model was fitted on, in their order [units of y].

    Forward differences of the analytic gradient (one likelihood evaluation per
    hyperparameter, at the fit's n); what :func:`fit_gpr`'s ``hessian`` expects for folds of
    the same data (it multiplies by the fold's n).
    """
    theta = model.theta_
    h = basis_matrix(model.X_train_, model.basis)
    y_std = (np.asarray(y, dtype=float) - model.y_mean) / model.y_scale
    with threadpool_limits(limits=1, user_api="blas"):
        objective = FastObjective(model.X_train_, y_std, h, model.ard)
        # the fit's own gradient at its optimum if it was fitted on these y (one evaluation of
        # the n x n likelihood fewer)
        g0 = (model.gradient_ if model.gradient_ is not None and model._fitted_on(y_std)
              else objective(theta)[1])
        hess = np.empty((theta.size, theta.size))
        for k in range(theta.size):
            step = np.zeros_like(theta)
            step[k] = eps
            hess[:, k] = (objective(theta + step)[1] - g0) / eps
    return 0.5 * (hess + hess.T) / y_std.size


class GPRFuelRegressor(RegressorMixin, BaseEstimator):
    """Eqs. (11)-(21) as a scikit-learn estimator: ``fit`` returns self, fitted state ends in ``_``.

    So cross-validation, pipelines and ``clone`` come from scikit-learn instead of being written
    by hand (``sklearn.model_selection.cross_validate(GPRFuelRegressor(), X, y, cv=5)``).

    Parameters
    ----------
    basis, ard, n_restarts, blas_threads, theta0, optimize, hessian, pilot
        As for :func:`fit_gpr`.
    random_state : int
        Seed of the restart points (``fit_gpr``'s ``seed``).
    feature_names : tuple of str
        Optional names of the input columns.

    Attributes
    ----------
    model_ : GPRModel
        The fitted model (hyperparameters in the units of y and x).
    kernel_ : sklearn Kernel
        Fitted kernel in standardised units.
    length_scale_ : ndarray, shape (1,) or (d,)
    sigma_f_, sigma_noise_ : float [units of y]
    log_marginal_likelihood_ : float
    n_features_in_ : int
    X_train_, L_, alpha_ : ndarray
        As :class:`GPRModel` (standardised units).
    """

    def __init__(self, basis: str = "linear", ard: bool = False, n_restarts: int = 0,
                 random_state: int = 0, blas_threads: int | None = 1,
                 theta0: np.ndarray | None = None, feature_names: tuple[str, ...] = (),
                 optimize: bool = True, hessian: np.ndarray | None = None,
                 pilot: int | None = None) -> None:
        self.basis = basis
        self.ard = ard
        self.n_restarts = n_restarts
        self.random_state = random_state
        self.blas_threads = blas_threads
        self.theta0 = theta0
        self.feature_names = feature_names
        self.optimize = optimize
        self.hessian = hessian
        self.pilot = pilot

    def fit(self, X, y) -> "GPRFuelRegressor":
        """Maximise the profiled Eq. (19) on (X, y); returns self."""
        with threadpool_limits(limits=self.blas_threads, user_api="blas"):
            model = _fit_gpr(X, y, basis=self.basis, ard=bool(self.ard),
                             n_restarts=self.n_restarts, seed=self.random_state,
                             feature_names=self.feature_names, theta0=self.theta0,
                             optimize=bool(self.optimize), hessian=self.hessian,
                             pilot=self.pilot)
        self.model_ = model
        self.kernel_ = model.kernel
        self.length_scale_ = model.length_scale
        self.sigma_f_ = model.sigma_f
        self.sigma_noise_ = model.sigma_noise
        self.log_marginal_likelihood_ = model.log_marginal_likelihood
        self.n_features_in_ = int(model.x_mean.size)
        self.X_train_ = model.X_train_
        self.alpha_ = model.alpha_
        return self

    @property
    def L_(self) -> np.ndarray:
        """The fitted model's Cholesky factor (:attr:`GPRModel.L_`, factorised when asked)."""
        return self.model_.L_

    def predict(self, X, return_std: bool = False, return_cov: bool = False):
        """Eq. (21) at X (see :meth:`GPRModel.predict`)."""
        if not hasattr(self, "model_"):
            raise NotFittedError("GPRFuelRegressor is not fitted yet: call fit(X, y) first")
        return self.model_.predict(X, return_std=return_std, return_cov=return_cov)
