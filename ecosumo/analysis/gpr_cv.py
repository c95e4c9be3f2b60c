"""Cross-validation of the GPR (Table 5, and advise's calibration) and its input matrix.

Two cross-validations, for two questions:

* :func:`cross_validate_gpr`: Table 5's k-fold (scikit-learn's ``cross_validate`` on shuffled
  ``KFold`` splits). Every fold refits the whole GPR, hyperparameters included, or (with
  ``optimize=False`` and ``theta0``) refits beta and the posterior at given hyperparameters:
  one Cholesky per fold instead of an optimisation, but optimistic (the held-out fold chose
  the hyperparameters; Table 5 does not use it, docs/statistics.md, issue 22);
* :func:`leave_one_out`: exact leave-one-out residuals of one fitted GPR, at its hyperparameters
  and beta (Rasmussen & Williams 2006, Sec. 5.4.2): no refit, one matrix inverse, so every
  driver's miss, and a set of drivers' (``ecosumo.personal.models``), at the cost of one fit.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from scipy.linalg import lapack
from sklearn.model_selection import KFold, cross_validate

from ecosumo.analysis.gpr import GPRFuelRegressor, GPRModel
from ecosumo.analysis.gpr_likelihood import as_matrix
from ecosumo.analysis.scores import r_squared, rmse
from ecosumo.errors import EcosumoError, InputError


def cross_validate_gpr(x, y, *, folds: int = 5, seed: int = 0, **fit_kwargs) -> dict:
    """Table 5: k-fold cross-validated R^2 and RMSE of :class:`GPRFuelRegressor`, refitted
    on every fold (hyperparameters included, unless ``optimize=False``).

    A thin wrapper of ``sklearn.model_selection.cross_validate`` on shuffled ``KFold`` splits.

    Parameters
    ----------
    x : array_like, shape (n, d) or (n,)
        Inputs.
    y : array_like, shape (n,) [L]
        Trip fuel.
    folds : int
        Number of folds (5 in the paper).
    seed : int
        Seed of the shuffled fold assignment (``sklearn.model_selection.KFold``); also the
        restart seed unless ``fit_kwargs`` has ``seed``.
    **fit_kwargs
        Passed to :func:`fit_gpr` (basis, ard, n_restarts, theta0, optimize...). With
        ``optimize=False`` every fold keeps the hyperparameters ``theta0`` (e.g. the fit on all
        of x, y) and refits only beta (GLS) and the posterior on its training part: the
        held-out fold then took part in choosing the 2-5 hyperparameters (not beta, not the
        posterior): on paper.toml it raised every CV R^2, by up to 17.5 % of its interval
        width (docs/statistics.md). With ``theta0`` and ``hessian`` (the full fit's
        ``gpr.fold_hessian``) every fold refits its hyperparameters from there in a few
        evaluations (what Table 5 does from 500 drivers on).

    Returns
    -------
    dict
        ``r2`` and ``rmse_l``: over the pooled out-of-fold predictions; ``fold_r2``,
        ``fold_rmse_l``, ``fold_sizes``, ``fold_fit_time_s``: per fold; ``predictions``: the
        out-of-fold prediction of every sample [L]; ``folds`` and ``seed``.
    """
    x_arr = as_matrix(x, None, "cross_validate_gpr: x")
    y_arr = np.asarray(y, dtype=float)
    if y_arr.shape != (x_arr.shape[0],):
        raise InputError("cross_validate_gpr: y", f"shape {y_arr.shape}",
                         "give one trip fuel per row of x")
    if not 2 <= int(folds) <= x_arr.shape[0]:
        raise InputError("cross_validate_gpr: folds", f"got {folds}",
                         "use between 2 and the number of samples")
    kw = dict(fit_kwargs)
    kw["random_state"] = kw.pop("seed", seed)
    estimator = GPRFuelRegressor(**kw)
    res = cross_validate(estimator, x_arr, y_arr, return_estimator=True, return_indices=True,
                         cv=KFold(n_splits=int(folds), shuffle=True, random_state=seed),
                         error_score="raise")
    pred = np.empty_like(y_arr)
    fold_r2, fold_rmse, fold_sizes, fold_time = [], [], [], []
    for est, test in zip(res["estimator"], res["indices"]["test"]):
        pred[test] = est.predict(x_arr[test])
        fold_r2.append(r_squared(y_arr[test], pred[test]))
        fold_rmse.append(rmse(y_arr[test], pred[test]))
        fold_sizes.append(int(test.size))
        fold_time.append(est.model_.fit_time_s)
    return {
        "r2": r_squared(y_arr, pred),
        "rmse_l": rmse(y_arr, pred),
        "fold_r2": fold_r2,
        "fold_rmse_l": fold_rmse,
        "fold_sizes": fold_sizes,
        "fold_fit_time_s": fold_time,
        "predictions": pred,
        "folds": int(folds),
        "seed": int(seed),
    }


@dataclass(frozen=True, eq=False)
class LeaveOneOut:
    """:func:`leave_one_out`.

    Attributes
    ----------
    predictions : ndarray, shape (n,)
        Each training output predicted from all the others [units of y].
    z : ndarray, shape (n,)
        Each miss in units of its predictive sd, noise included:
        ``alpha_i / sqrt([Ky^-1]_ii)`` (Eq. 5.11).
    precision : ndarray, shape (n, n)
        Ky^-1, symmetric, in standardised units. The residuals of predicting a set S of
        outputs from all the others are ``[Ky^-1]_SS^-1 alpha_S``, with covariance
        ``[Ky^-1]_SS^-1`` (standardised units); S = {i} gives ``predictions``.
    """

    predictions: np.ndarray
    z: np.ndarray
    precision: np.ndarray


def leave_one_out(model: GPRModel, y) -> LeaveOneOut:
    """Exact leave-one-out of a fitted GPR at its hyperparameters (Rasmussen & Williams 2006,
    Eqs. 5.10-5.12), with beta held at its full-data value.

    Parameters
    ----------
    model : GPRModel
        A fit on (x, y).
    y : array_like, shape (n,)
        The outputs it was fitted on, in their order [units of y].

    Returns
    -------
    LeaveOneOut
    """
    y = np.asarray(y, dtype=float)
    if y.shape != model.alpha_.shape:
        raise InputError("leave_one_out: y", f"shape {y.shape} for a fit on "
                         f"{model.alpha_.size} outputs", "give the outputs the GPR was fitted on")
    inv, info = lapack.dpotri(model.L_, lower=1)
    if info != 0:
        raise EcosumoError("leave_one_out: the GPR's covariance matrix cannot be inverted")
    inv = np.tril(inv) + np.tril(inv, -1).T  # dpotri fills the lower triangle only
    d, alpha = np.diag(inv), model.alpha_
    return LeaveOneOut(predictions=y - model.y_scale * alpha / d,  # Eq. 5.12
                       z=alpha / np.sqrt(d), precision=inv)


def feature_matrix(params: Mapping[str, np.ndarray], names: Sequence[str]) -> np.ndarray:
    """Stack the named parameter arrays as the columns of a GPR input matrix.

    Parameters
    ----------
    params : mapping of str to array_like, each shape (n,)
        Per-driver parameter values.
    names : sequence of str
        Columns to take, in order (e.g. from ``select_features``).

    Returns
    -------
    ndarray, shape (n, len(names))
    """
    missing = [name for name in names if name not in params]
    if missing or not names:
        raise InputError("feature_matrix: names", f"unknown or no parameters {missing}",
                         f"choose from {sorted(params)}")
    return np.column_stack([np.asarray(params[name], dtype=float) for name in names])
