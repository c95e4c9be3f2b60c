"""The GPR's public posterior (ecosumo.analysis.gpr, gpr_cv) against independent references.

scikit-learn's GaussianProcessRegressor with the same kernel and hyperparameters (for the basis
"none", where the two models are the same), and the posterior written out in numpy in the test
(for the linear basis, and a brute-force leave-one-out that refits nothing but drops a driver).
"""

from __future__ import annotations

import numpy as np
import pytest
from sklearn.gaussian_process import GaussianProcessRegressor

from ecosumo.analysis import GPRFuelRegressor, fit_gpr, leave_one_out
from ecosumo.analysis.gpr_likelihood import JITTER
from ecosumo.errors import InputError


def _problem(n: int = 40, seed: int = 19) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    x = np.column_stack([rng.uniform(0.2, 2.0, n), rng.uniform(0.8, 2.0, n)])
    y = 0.5 + 0.04 * np.sin(3.0 * x[:, 0]) + 0.02 * x[:, 1] + rng.normal(0.0, 0.004, n)
    return x, y


def _new_points() -> np.ndarray:
    return np.array([[0.5, 1.0], [1.7, 1.9], [1.0, 1.4], [0.25, 0.9], [1.95, 1.2]])


def _sklearn_twin(model, x, y) -> GaussianProcessRegressor:
    """scikit-learn's GPR with our fitted signal kernel, our noise (+ jitter) as its alpha, not
    optimised, on our standardised inputs: the model of basis "none" (prior mean = mean y)."""
    return GaussianProcessRegressor(model.kernel.k1, alpha=model.kernel.k2.noise_level + JITTER,
                                    optimizer=None, normalize_y=True).fit(model.standardize(x), y)


@pytest.mark.parametrize("ard", [False, True])
def test_predict_std_and_cov_match_sklearn_without_basis(ard):
    x, y = _problem()
    model = fit_gpr(x, y, basis="none", ard=ard)
    ref = _sklearn_twin(model, x, y)
    xn = _new_points()
    mean_ref, std_ref = ref.predict(model.standardize(xn), return_std=True)
    _, cov_ref = ref.predict(model.standardize(xn), return_cov=True)
    mean, std = model.predict(xn, return_std=True)
    mean_c, cov = model.predict(xn, return_cov=True)
    # same equations, different factorisations (ours: the fit's factor of Ky): rounding of a
    # 40 x 40 solve (seen: 2e-16 L on means ~0.5 L, 1e-18 L^2 on variances 5e-6 to 7e-5 L^2)
    np.testing.assert_allclose(mean, mean_ref, rtol=0, atol=1e-12)
    np.testing.assert_allclose(mean_c, mean, rtol=0, atol=0)  # one computation, both calls
    np.testing.assert_allclose(std, std_ref, rtol=0, atol=1e-9)  # L; the sds are 2e-3 to 8e-3 L
    np.testing.assert_allclose(cov, cov_ref, rtol=0, atol=1e-14)  # L^2, as above
    assert cov.shape == (5, 5)


def test_predict_cov_matches_handwritten_posterior_with_linear_basis():
    """Eq. (21)'s latent covariance with beta known: k(x*, x*) - k(x*, X) Ky^-1 k(X, x*)."""
    x, y = _problem(seed=20)
    model = fit_gpr(x, y, basis="linear")
    xs, xn = model.standardize(x), model.standardize(_new_points())
    k1 = model.kernel.k1
    k_y = k1(xs) + (model.kernel.k2.noise_level + JITTER) * np.eye(len(y))
    k_star = k1(xn, xs)
    cov_std = k1(xn) - k_star @ np.linalg.solve(k_y, k_star.T)
    _, cov = model.predict(_new_points(), return_cov=True)
    # numpy's dense solve vs the fit's Cholesky factor: rounding, far below the variances
    # (~1e-5 L^2)
    np.testing.assert_allclose(cov, model.y_scale**2 * cov_std, rtol=0, atol=1e-14)
    _, std = model.predict(_new_points(), return_std=True)
    np.testing.assert_allclose(std, np.sqrt(np.diag(cov)), rtol=1e-9)  # sqrt of the same sums


def test_predict_refuses_std_and_cov_together():
    x, y = _problem()
    model = fit_gpr(x, y)
    with pytest.raises(InputError):
        model.predict(x, return_std=True, return_cov=True)


def test_predict_paired_is_the_joint_posteriors_pairs():
    """Paired variances and covariances = entries of the full joint covariance of the points."""
    x, y = _problem(seed=21)
    model = fit_gpr(x, y, ard=True)
    a = _new_points()
    b = a[::-1] + 0.05
    mean, cov = model.predict(np.vstack([a, b]), return_cov=True)
    cov_std = cov / model.y_scale**2  # predict_paired's variances are in standardised units
    post = model.predict_paired(a, b)
    n = len(a)
    # the same sums in another order: rounding of variances 2e-3 to 8e-3 (standardised units)
    np.testing.assert_allclose(post.mean, mean[:n], rtol=0, atol=1e-12)
    np.testing.assert_allclose(post.mean_other, mean[n:], rtol=0, atol=1e-12)
    np.testing.assert_allclose(post.var, np.diag(cov_std)[:n], rtol=0, atol=1e-12)
    np.testing.assert_allclose(post.var_other, np.diag(cov_std)[n:], rtol=0, atol=1e-12)
    np.testing.assert_allclose(post.cov, np.diag(cov_std[:n, n:]), rtol=0, atol=1e-12)
    # one partner row is paired with every row
    one = model.predict_paired(a, b[:1])
    np.testing.assert_allclose(one.cov, cov_std[:n, n], rtol=0, atol=1e-12)  # as above
    assert one.var_other.shape == (n,) and np.all(one.var_other == one.var_other[0])
    with pytest.raises(InputError):
        model.predict_paired(a, b[:2])


@pytest.mark.parametrize("basis", ["none", "linear"])
def test_leave_one_out_equals_dropping_each_driver(basis):
    """Brute force: for each i, the posterior of the other n - 1 drivers (same kernel, noise
    and beta) predicts y_i; its miss over the predictive sd with noise is z_i."""
    x, y = _problem(n=30, seed=22)
    model = fit_gpr(x, y, basis=basis)
    cv = leave_one_out(model, y)
    xs = model.standardize(x)
    ys = (y - model.y_mean) / model.y_scale
    k1 = model.kernel.k1
    k_y = k1(xs) + (model.kernel.k2.noise_level + JITTER) * np.eye(len(y))
    h = np.column_stack([np.ones(len(y)), xs]) if basis == "linear" else np.zeros((len(y), 0))
    prior = h @ model.beta_standardized
    pred, z = np.empty(len(y)), np.empty(len(y))
    for i in range(len(y)):
        keep = np.arange(len(y)) != i
        w = np.linalg.solve(k_y[np.ix_(keep, keep)], k_y[keep, i])
        mu = prior[i] + w @ (ys[keep] - prior[keep])
        var = k_y[i, i] - k_y[i, keep] @ w  # noise included
        pred[i] = model.y_mean + model.y_scale * mu
        z[i] = (ys[i] - mu) / np.sqrt(var)
    # dense solves of 29 x 29 vs one inverse of the factor: rounding, at ~1e-12 of y (~0.5 L)
    np.testing.assert_allclose(cv.predictions, pred, rtol=0, atol=1e-11)
    np.testing.assert_allclose(cv.z, z, rtol=0, atol=1e-8)  # |z| up to 2.2: rounding only
    np.testing.assert_allclose(cv.precision, np.linalg.inv(k_y), rtol=1e-8)  # cond(Ky) ~ 80
    with pytest.raises(InputError):
        leave_one_out(model, y[:-1])


def test_estimator_exposes_the_fitted_state():
    x, y = _problem()
    est = GPRFuelRegressor().fit(x, y)
    model = est.model_
    assert est.L_ is model.L_ and est.alpha_ is model.alpha_ and est.X_train_ is model.X_train_
    # L_ is the lower factor of Ky at the fitted hyperparameters (jitter included)
    k_y = model.kernel(model.X_train_) + JITTER * np.eye(len(y))
    np.testing.assert_allclose(est.L_ @ est.L_.T, k_y, rtol=0, atol=1e-12)  # rounding of LL^T
    assert np.all(np.triu(est.L_, 1) == 0)
    np.testing.assert_allclose(est.X_train_, (x - x.mean(axis=0)) / x.std(axis=0), rtol=0,
                               atol=1e-15)  # the same standardisation, rounding only
    mean, cov = est.predict(x[:3], return_cov=True)
    assert mean.shape == (3,) and cov.shape == (3, 3)


def test_preconditioned_run_past_a_bound_holds_it_and_goes_on_from_its_best_point():
    """A curved valley whose minimum lies far past the upper bound of its first coordinate
    (as local traffic's isotropic likelihood runs up its ridge past sigma_f^2's bound): the
    preconditioned run holds that coordinate at its bound and finds the others' minimum there
    (by hand: theta_r = c_r - A_rr^-1 A_r0 (hi_0 - c_0)) from the best point it reached."""
    from scipy.optimize import minimize

    from ecosumo.analysis.gpr import _preconditioned_lbfgsb

    a = np.array([[1.0, 0.9, 0.2], [0.9, 1.0, 0.1], [0.2, 0.1, 2.0]]) * 50.0
    bounds = np.array([[-9.0, 9.0], [-5.0, 7.0], [-18.0, 2.0]])
    c = np.array([25.0, -13.3, -4.9])  # 16 past the first bound; at it, the others inside
    calls = []

    def f(theta):
        calls.append(np.array(theta))
        d = np.asarray(theta) - c
        return 0.5 * d @ a @ d, a @ d

    start = np.array([0.5, 0.2, -5.0])
    res = _preconditioned_lbfgsb(f, start, a, bounds)
    rest = c[1:] - np.linalg.solve(a[1:, 1:], a[1:, 0] * (bounds[0, 1] - c[0]))
    assert res.x[0] == bounds[0, 1]
    np.testing.assert_allclose(res.x[1:], rest, atol=1e-5)
    assert all(np.all(t <= bounds[:, 1] + 1.0) for t in calls)  # never evaluated far past it
    # it went on from where it was, never back to the start (which an earlier version's
    # hand-over did, climbing the whole way again)
    assert sum(np.array_equal(t, start) for t in calls) == 1
    plain = minimize(f, start, jac=True, method="L-BFGS-B", bounds=bounds)
    np.testing.assert_allclose(plain.x, res.x, atol=1e-5)


def test_the_fit_keeps_its_own_evaluation_at_the_optimum():
    """alpha, beta_hat and Eq. (19) come from the fit's evaluation at its optimum (not computed
    again): equal to rounding to the posterior computed afresh there (numpy's Ky, scipy's
    Cholesky); the factor, made only when asked, is that posterior's bit for bit; the Hessian
    from the fit's own gradient is the one from a fresh evaluation, bit for bit."""
    import dataclasses

    from ecosumo.analysis.gpr import likelihood_hessian
    from ecosumo.analysis.gpr_likelihood import basis_matrix, matern52_ky, posterior

    x, y = _problem()
    for ard in (False, True):
        model = fit_gpr(x, y, ard=ard)
        assert model.gradient_ is not None and model._factor is None  # nothing made twice
        y_std = (y - model.y_mean) / model.y_scale
        post = posterior(matern52_ky(model.X_train_, model.theta_, ard), y_std,
                         basis_matrix(model.X_train_, model.basis))
        np.testing.assert_allclose(model.alpha_, post.alpha, rtol=1e-9, atol=1e-9)
        np.testing.assert_allclose(model.beta_standardized, post.beta, rtol=1e-9, atol=1e-12)
        assert model.log_marginal_likelihood == pytest.approx(
            post.lml - y.size * np.log(model.y_scale), rel=1e-12)
        np.testing.assert_array_equal(model.L_, post.chol)
        fresh = dataclasses.replace(model, gradient_=None)
        np.testing.assert_array_equal(likelihood_hessian(model, y),
                                      likelihood_hessian(fresh, y))
        other = y[::-1].copy()  # other outputs: the fit's gradient does not apply to them
        np.testing.assert_array_equal(likelihood_hessian(model, other),
                                      likelihood_hessian(fresh, other))


def _noisy_valley(noise: float):
    """A quadratic of large curvature (as Eq. (19)'s near an optimum) plus a rounding-like error
    in f only, deterministic and uncorrelated from point to point (a hash of x's bytes); the
    exact gradient. Near the minimum the gain a step can make falls below that error."""
    import hashlib

    h, c = np.diag([480.0, 30.0]), np.array([0.3, -0.2])
    calls = []

    def f(x):
        x = np.array(x, dtype=float)
        calls.append(x)
        u = int.from_bytes(hashlib.blake2b(x.tobytes(), digest_size=8).digest(), "little")
        d = x - c
        return 0.5 * d @ h @ d + noise * u / 2.0 ** 64, h @ d

    return f, c, calls


def test_a_run_probing_below_its_objectives_rounding_ends_at_its_best_point():
    """scipy's L-BFGS-B, asked for 2.2e-9 in f, cannot get it from an objective rounded at
    1e-7: its line search probes ever smaller steps around the minimum. ``_lbfgsb`` ends
    there, at the best point evaluated, as good as scipy's end to the rounding and as close
    to the minimum as the rounding resolves; a run that does not stall is scipy's, unchanged."""
    from scipy.optimize import minimize

    from ecosumo.analysis.gpr import STALL_CALLS, STALL_STEP, _lbfgsb

    f, c, calls = _noisy_valley(1e-7)
    x0 = np.array([2.0, 1.5])
    plain = minimize(f, x0, jac=True, method="L-BFGS-B")
    plain_calls = len(calls)
    assert plain_calls >= 30  # the premise: scipy spends its line searches on the rounding
    calls.clear()
    res = _lbfgsb(f, x0)
    assert res.success and res.message == "stalled at the resolution of Eq. (19)"
    assert res.nfev == len(calls) <= plain_calls - 10
    values = [f(t)[0] for t in calls[:res.nfev]]
    assert res.fun == min(values) and np.array_equal(res.x, calls[int(np.argmin(values))])
    last = calls[res.nfev - STALL_CALLS:res.nfev]
    assert all(np.max(np.abs(t - res.x)) <= STALL_STEP for t in last)  # probed around it
    assert res.fun <= plain.fun + 1e-7  # as good as scipy's end, to the rounding
    np.testing.assert_allclose(res.x, c, atol=np.sqrt(2 * 1e-7 / 30.0))  # what 1e-7 resolves
    clean, _, _ = _noisy_valley(0.0)
    a, b = minimize(clean, x0, jac=True, method="L-BFGS-B"), _lbfgsb(clean, x0)
    assert np.array_equal(a.x, b.x) and a.nfev == b.nfev and a.message == b.message


def test_the_secant_hessian_is_the_curvature_its_run_measured():
    """BFGS updates along an L-BFGS-B run on a quadratic recover its Hessian from a start
    off by 3x or 1/3x (to 4-11 %, the pairs of 9 evaluations in 3 dimensions); no estimate at
    an optimum on a bound, from fewer pairs than dimensions, or one off its start beyond
    SECANT_TRUST (then the folds take forward differences)."""
    from scipy.optimize import minimize

    from ecosumo.analysis.gpr import SECANT_TRUST, _secant_hessian
    from ecosumo.analysis.gpr_likelihood import Evaluation

    a = np.array([[4.0, 1.2, 0.3], [1.2, 2.0, 0.1], [0.3, 0.1, 0.5]])
    c = np.array([0.4, -0.3, 0.2])
    bounds = np.array([[-9.0, 9.0]] * 3)
    history = []

    def f(x):
        d = x - c
        history.append(Evaluation(np.array(x), -0.5 * d @ a @ d, np.empty(0), np.empty(0),
                                  a @ d))  # as FastObjective records its evaluations
        return 0.5 * d @ a @ d, a @ d

    minimize(f, np.array([2.0, 1.0, -1.5]), jac=True, method="L-BFGS-B")
    for off in (3.0, 1.0 / 3.0):
        h = _secant_hessian(history, off * a, c, bounds)
        assert np.linalg.norm(h - a) <= 0.15 * np.linalg.norm(a)  # h0 was 0.67-2.0 off
        np.testing.assert_array_equal(h, h.T)
    on_bound = c.copy()
    on_bound[1] = bounds[1, 1]
    assert _secant_hessian(history, a, on_bound, bounds) is None
    assert _secant_hessian(history[:3], a, c, bounds) is None  # 2 pairs for 3 dimensions
    assert _secant_hessian(history, a / (10 * SECANT_TRUST), c, bounds) is None


def test_folds_take_the_fits_secant_hessian_on_its_own_outputs_only():
    """A fit from its pilot (n = 600 > 2 x 250) keeps its secant Hessian; the folds get it
    for the fit's own y (near the forward differences': its eigenvalues within 2x), and the
    forward differences for any other y."""
    from ecosumo.analysis.gpr import fold_hessian, likelihood_hessian

    rng = np.random.default_rng(5)
    x = rng.uniform(0.0, 1.0, (600, 2))
    y = np.sin(3.0 * x[:, 0]) + 0.5 * x[:, 1] ** 2 + rng.normal(0.0, 0.05, 600)
    model = fit_gpr(x, y, pilot=250)
    assert model.secant_hessian_ is not None
    secant, fd = fold_hessian(model, y), likelihood_hessian(model, y)
    assert secant is model.secant_hessian_
    w, u = np.linalg.eigh(fd)
    c = u / np.sqrt(w)
    ratio = np.linalg.eigvalsh(c.T @ secant @ c)
    assert 0.5 <= ratio.min() and ratio.max() <= 2.0
    other = y[::-1].copy()
    np.testing.assert_array_equal(fold_hessian(model, other), likelihood_hessian(model, other))


@pytest.mark.slow
def test_a_fit_from_its_pilot_is_not_led_into_a_basin_the_fit_without_one_avoids():
    """paper.toml's local traffic, 1,000 Table 1 drivers in the F-150 (the fast engine, which is
    SUMO step for step): the isotropic likelihood on (a, b, T) has a second basin of near-zero
    noise, and one of the two 250-driver pilot subsets has its optimum there; a fit started
    from that pilot stays there, far below the fit without a pilot (the default start, as
    MATLAB's fitrgp). fit_gpr screens both pilots on all the drivers and reaches the fit without
    a pilot's optimum, at 250 and at 400 pilot drivers (400 alone led the fit into the basin
    before the screen)."""
    from ecosumo import load_scenario
    from ecosumo.analysis.gpr import PILOT_SHIFTS, likelihood_hessian
    from ecosumo.drivers import PARAMETERS, draw_uniform_drivers
    from ecosumo.study.simulate import simulate_settings

    sc = load_scenario("paper").with_overrides(engine="fast")
    drivers = draw_uniform_drivers(sc.ranges, np.arange(1000), sc.seed)
    rows = simulate_settings(sc, "local", np.column_stack([getattr(drivers, p)
                                                           for p in PARAMETERS]))
    rows = rows[(rows["vehicle"] == "f150_table2") & rows["kept"]].sort_values("driver")
    x, y = rows[["a_m_s2", "b_m_s2", "T_s"]].to_numpy(), rows["fuel_l"].to_numpy()
    assert len(y) == 1000
    reference = fit_gpr(x, y)
    assert reference.theta_[-1] > -6.0  # the optimum: noise well above the basin's

    n, p = len(y), 250
    take = np.unique((np.linspace(0, n - 1, p) + PILOT_SHIFTS[1] * (n - 1) / (p - 1))
                     .clip(0, n - 1).round().astype(int))
    trapped = fit_gpr(x[take], y[take])
    assert trapped.theta_[-1] < -10.0  # this subset's optimum: interpolation, sigma^2 ~ 0
    led = fit_gpr(x, y, theta0=trapped.kernel.theta,
                  hessian=likelihood_hessian(trapped, y[take]))
    assert led.log_marginal_likelihood < reference.log_marginal_likelihood - 50.0
    for pilot in (250, 400):
        model = fit_gpr(x, y, pilot=pilot)
        assert model.log_marginal_likelihood == pytest.approx(
            reference.log_marginal_likelihood, abs=1e-3), pilot
        np.testing.assert_allclose(model.theta_, reference.theta_, atol=1e-3)


@pytest.mark.parametrize("ard", [False, True])
def test_the_pilot_screen_evaluates_each_start_once_and_keeps_it_out_of_the_fits_path(
        monkeypatch, ard):
    """Both pilots' optima are evaluated on all the drivers; the chosen one (the higher Eq.
    (19)) is the fit's first evaluation, its covariance built once (not again when the fit
    starts there), and the secant pairs start there."""
    from ecosumo.analysis import _gpr_kernel
    from ecosumo.analysis import gpr as gpr_module
    from ecosumo.analysis.gpr_likelihood import FastObjective

    rng = np.random.default_rng(5)
    x = rng.uniform(0.0, 1.0, (600, 2))
    y = np.sin(3.0 * x[:, 0]) + 0.5 * x[:, 1] ** 2 + rng.normal(0.0, 0.05, 600)
    made, computed, current = [], [], {}
    original_init, original_call = FastObjective.__init__, FastObjective.__call__
    original_kernel = _gpr_kernel.matern52_lower

    def init(self, *args, **kwargs):
        original_init(self, *args, **kwargs)
        made.append(self)

    def call(self, theta):
        current["theta"] = np.array(theta, dtype=float)
        return original_call(self, theta)

    def kernel(x_std, *args):  # Ky built: an evaluation really computed
        if x_std.shape[0] == 600:
            computed.append(current["theta"])
        return original_kernel(x_std, *args)

    monkeypatch.setattr(FastObjective, "__init__", init)
    monkeypatch.setattr(FastObjective, "__call__", call)
    monkeypatch.setattr(_gpr_kernel, "matern52_lower", kernel)
    starts = []
    original_run = gpr_module._preconditioned_lbfgsb

    def run(objective, theta0, *args, **kwargs):
        starts.append((np.array(theta0), len(objective.history)))
        return original_run(objective, theta0, *args, **kwargs)

    monkeypatch.setattr(gpr_module, "_preconditioned_lbfgsb", run)
    model = fit_gpr(x, y, ard=ard, pilot=250)
    full = [o for o in made if o.x.shape[0] == 600]
    assert len(full) == 1
    screened = computed[:2]  # the two pilots' optima, before the fit's own evaluations
    assert len(starts) == 1 and starts[0][1] == 0  # the screen left no point on the fit's path
    first = starts[0][0]
    assert any(np.array_equal(first, t) for t in screened)
    assert sum(np.array_equal(first, t) for t in computed) == 1  # computed once
    lml = {t.tobytes(): full[0].at(t).lml for t in screened}
    assert lml[first.tobytes()] == max(lml.values())
    assert np.array_equal(full[0].history[0].theta, first)
    monkeypatch.undo()
    assert model.log_marginal_likelihood == pytest.approx(
        fit_gpr(x, y, ard=ard).log_marginal_likelihood, abs=1e-3)


@pytest.mark.parametrize("pilot", [0, 1, 4, -250, 250.0, True])
def test_a_pilot_too_small_or_not_a_count_is_refused_by_name(pilot):
    x, y = _problem()  # linear basis on 2 inputs: 3 functions, a pilot needs >= 5 drivers
    with pytest.raises(InputError, match="fit_gpr: pilot"):
        fit_gpr(x, y, pilot=pilot)


def test_the_pilot_screen_passes_over_a_start_where_ky_is_not_positive_definite(monkeypatch):
    """A pilot optimum at which all the drivers' Ky cannot be factorised is no start (the
    fit would stop there at once, with no gradient); with neither pilot usable the fit starts
    as without a pilot and reaches its optimum."""
    from ecosumo.analysis.gpr_likelihood import FastObjective

    rng = np.random.default_rng(5)
    x = rng.uniform(0.0, 1.0, (600, 2))
    y = np.sin(3.0 * x[:, 0]) + 0.5 * x[:, 1] ** 2 + rng.normal(0.0, 0.05, 600)
    spots = np.linspace(0, 599, 250)  # the two pilots' drivers, as gpr.PILOT_SHIFTS places them
    subsets = [spots.round().astype(int),
               (spots + 0.5 * 599 / 249).clip(0, 599).round().astype(int)]
    pilots = [fit_gpr(x[t], y[t]).kernel.theta for t in subsets]
    refused = {pilots[0].tobytes()}
    original_call = FastObjective.__call__

    def call(self, theta):  # as LAPACK's potrf failing there
        if self.x.shape[0] == 600 and np.asarray(theta, float).tobytes() in refused:
            return 1e25, np.zeros_like(theta)
        return original_call(self, theta)

    monkeypatch.setattr(FastObjective, "__call__", call)
    reference = fit_gpr(x, y)
    model = fit_gpr(x, y, pilot=250)  # the second pilot's start
    assert model.log_marginal_likelihood == pytest.approx(reference.log_marginal_likelihood,
                                                          abs=1e-3)
    refused.add(pilots[1].tobytes())
    model = fit_gpr(x, y, pilot=250)  # neither: the default start
    assert model.log_marginal_likelihood == pytest.approx(reference.log_marginal_likelihood,
                                                          abs=1e-3)
    assert not np.array_equal(model.theta_, pilots[0]) and not np.array_equal(model.theta_,
                                                                               pilots[1])
