"""Statistics layer (ecosumo.analysis): Eqs. (8)-(23) of Ma & Wang on problems with a known answer.

These are estimator checks, so the data are draws from known distributions and known functions
(the truth must be known to test an estimator); no simulation output is involved.
"""

from __future__ import annotations

import dcor
import numpy as np
import pytest
from scipy.optimize import minimize
from sklearn.gaussian_process import GaussianProcessRegressor

from ecosumo.analysis import (
    bias_corrected_dcor_sqr,
    cross_validate_gpr,
    dcor_convergence,
    dcor_permutation_pvalue,
    dcor_table,
    feature_matrix,
    fit_gpr,
    fit_quintic,
    fuel_spread_pct,
    histogram_pmfs,
    kl_divergence,
    make_kernel,
    profiled_log_marginal_likelihood,
    select_features,
)
from ecosumo.analysis import _gpr_kernel
from ecosumo.analysis.kl import kl_divergence_rows
from ecosumo.analysis.gpr_likelihood import (JITTER, FastObjective, basis_matrix, matern52_ky,
                                             posterior)
from ecosumo.errors import InputError

# Ma & Wang, Table 1 ("Driving preference parameters", Sec. III A): realistic ranges.
TABLE1_RANGES = {"accel_m_s2": (0.2, 2.0), "decel_m_s2": (1.0, 3.0), "headway_s": (0.8, 2.0),
                 "jam_m": (1.0, 3.0)}


# --- distance correlation ----------------------------------------------------------------------

def test_dcor_independent_samples_near_zero_with_large_p():
    rng = np.random.default_rng(11)
    x, y = rng.normal(size=500), rng.normal(size=500)
    r_xy, (_, p_value) = bias_corrected_dcor_sqr(x, y), dcor_permutation_pvalue(
        x, y, num_resamples=199, rng=0)
    # Under independence R*_n is centred on 0 with spread O(1/n) (~0.005 at n = 500); 0.02 is
    # four times that.
    assert abs(r_xy) < 0.02
    # Seeded: under H0 p ~ U(0, 1); this fixed draw is far from the 0.05 threshold.
    assert p_value > 0.2


def test_dcor_detects_symmetric_nonlinear_dependence_pearson_misses():
    rng = np.random.default_rng(12)
    x = rng.uniform(-1.0, 1.0, 500)
    y = x**2
    pearson = np.corrcoef(x, y)[0, 1]
    # Pearson of x and x^2 on symmetric x is 0 in expectation; sampling sd ~ 1/sqrt(n) = 0.045.
    assert abs(pearson) < 0.15
    r_xy = bias_corrected_dcor_sqr(x, y)
    # dCor^2(x, x^2) for U(-1, 1) is about 0.25; 0.15 leaves room for sampling error.
    assert r_xy > 0.15
    _, p_value = dcor_permutation_pvalue(x, y, num_resamples=199, rng=0)
    assert p_value == pytest.approx(1 / 200)  # no permutation beats the observed statistic


def test_bias_corrected_estimator_can_be_negative_but_v_statistic_cannot():
    rng = np.random.default_rng(13)
    pairs = [(rng.normal(size=100), rng.normal(size=100)) for _ in range(20)]
    corrected = np.array([bias_corrected_dcor_sqr(x, y) for x, y in pairs])
    v_stat = np.array([dcor.distance_correlation_sqr(x, y) for x, y in pairs])
    # Table 3's negative entries: the U-centred estimator is ~symmetric about 0 under H0, so
    # some of 20 independent draws are negative (P(none) ~ 1e-6); the V-statistic never is.
    assert np.any(corrected < 0)
    assert np.all(v_stat >= 0)
    # It is exactly dcor's bias-corrected estimator, not the V-statistic.
    x, y = pairs[0]
    assert corrected[0] == pytest.approx(dcor.u_distance_correlation_sqr(x, y, method="naive"),
                                         abs=1e-12)  # fast vs naive algorithm: rounding only


@pytest.mark.parametrize("n", [4, 5, 50, 1000, 4000])
def test_kernel_equals_dcor_mergesort_also_under_permutation_and_ties(n):
    from ecosumo.analysis._dcov_kernel import u_dcov, u_dcov_permuted

    rng = np.random.default_rng(n)
    x = rng.uniform(0.2, 2.0, n)
    y = 0.4 + 0.02 * np.sin(3 * x) + rng.normal(0.0, 0.002, n)  # fuel-like: small, offset
    tied = np.round(x, 1), np.round(y, 2)  # many equal values in both variables
    for a, b in [(x, y), tied, (x, x)]:
        ref = dcor.u_distance_covariance_sqr(a, b, method="mergesort")
        # different summation order (Fenwick tree vs merge sort): rounding, ~1e-13 relative
        assert u_dcov(a, b) == pytest.approx(ref, rel=1e-10, abs=1e-18)
        assert bias_corrected_dcor_sqr(a, b) == pytest.approx(
            dcor.u_distance_correlation_sqr(a, b, method="mergesort"), rel=1e-10, abs=1e-14)
    perms = np.stack([rng.permutation(n) for _ in range(20)])
    ref = [dcor.u_distance_covariance_sqr(x, np.ascontiguousarray(y[p]), method="mergesort")
           for p in perms]
    # Permuted data are independent: the statistic (~1e-6) is a difference of terms ~1e3 times
    # larger, so both implementations carry rounding of ~1e-15 absolute. Scale: the product of
    # the marginal covariances (what the correlation divides by); 1e-9 of it is far below the
    # spread of the permutation distribution.
    scale = np.sqrt(u_dcov(x, x) * u_dcov(y, y))
    np.testing.assert_allclose(u_dcov_permuted(x, y, perms), ref, rtol=0, atol=1e-9 * scale)


def test_permutation_pvalue_agrees_with_dcor_matrix_test():
    rng = np.random.default_rng(14)
    x = rng.uniform(size=200)
    y = 0.05 * x + rng.normal(0.0, 0.1, 200)  # weak dependence: p well inside (0, 1)
    _, ours = dcor_permutation_pvalue(x, y, num_resamples=999, rng=1)
    theirs = dcor.independence.distance_covariance_test(x, y, num_resamples=999,
                                                        random_state=1).pvalue
    # Different statistic (U- vs V-centred) and permutations: Monte Carlo sd of each p is
    # sqrt(p(1-p)/999) <= 0.016, so 0.07 is > 3 sd of the difference.
    assert 0.05 < ours < 0.5  # the case is not trivially decided (ours 0.200, dcor's 0.221)
    assert abs(ours - theirs) < 0.07


def _synthetic_drivers(n: int, seed: int) -> tuple[dict[str, np.ndarray], np.ndarray]:
    rng = np.random.default_rng(seed)
    params = {name: rng.uniform(lo, hi, n) for name, (lo, hi) in TABLE1_RANGES.items()}
    fuel_l = (0.5 + 0.05 * np.sin(2.5 * params["accel_m_s2"]) + 0.01 * params["headway_s"]
              + rng.normal(0.0, 0.004, n))
    return params, fuel_l


def test_dcor_table_selects_dependent_parameters_and_is_reproducible():
    params, fuel_l = _synthetic_drivers(400, seed=15)
    rows = dcor_table(params, fuel_l, num_resamples=99, seed=3)
    assert [row["parameter"] for row in rows] == list(TABLE1_RANGES)
    by_name = {row["parameter"]: row for row in rows}
    assert by_name["accel_m_s2"]["dcor"] > by_name["headway_s"]["dcor"] > 0
    # Fuel depends on a and T only: with 99 permutations the smallest p is 0.01.
    assert set(select_features(rows)) >= {"accel_m_s2", "headway_s"}
    assert by_name["accel_m_s2"]["p_value"] == pytest.approx(0.01)
    # Seeded: identical rows on a rerun; a parameter's p-value does not depend on the others.
    assert dcor_table(params, fuel_l, num_resamples=99, seed=3) == rows
    alone = dcor_table({"jam_m": params["jam_m"]}, fuel_l, num_resamples=99, seed=3)
    assert alone[0] == by_name["jam_m"]
    assert dcor_table(params, fuel_l, num_resamples=99, seed=4) != rows


def test_dcor_convergence_ends_at_full_sample_value():
    params, fuel_l = _synthetic_drivers(300, seed=16)
    sizes = [10, 50, 100, 300]
    curves = dcor_convergence(params, fuel_l, sizes)
    assert set(curves) == set(params) and all(c.shape == (4,) for c in curves.values())
    assert curves["accel_m_s2"][-1] == pytest.approx(
        bias_corrected_dcor_sqr(params["accel_m_s2"], fuel_l), abs=1e-14)  # same computation
    with pytest.raises(InputError):
        dcor_convergence(params, fuel_l, [3, 10])


def test_select_features_threshold():
    rows = [{"parameter": "a", "p_value": 0.001}, {"parameter": "b", "p_value": 0.05},
            {"parameter": "T", "p_value": 0.049}]
    assert select_features(rows) == ["a", "T"]  # strict p < 0.05, as "p < 0.05" in Table 3
    assert select_features(rows, alpha=0.01) == ["a"]


def test_dcor_rejects_mismatched_input():
    with pytest.raises(InputError):
        dcor_table({"a": np.ones(10)}, np.ones(9))
    with pytest.raises(InputError):
        bias_corrected_dcor_sqr([1.0, 2.0, np.nan, 4.0, 5.0], [1.0, 2.0, 3.0, 4.0, 5.0])


# --- quintic, Eq. (10) ---------------------------------------------------------------------------

# A quintic with an interior peak (a = 0.91) and its bottom at the end a = 2 of [0.2, 2].
Z_TRUE = np.array([-0.03, 0.2, -0.45, 0.35, -0.02, 0.6])  # z1..z6, highest power first


def test_quintic_recovers_known_coefficients_exactly():
    a = np.linspace(0.2, 2.0, 200)
    fit = fit_quintic(a, np.polyval(Z_TRUE, a))
    # Exact data: only rounding remains (condition number of the scaled fit is small).
    np.testing.assert_allclose(fit.coefficients, Z_TRUE, rtol=0, atol=1e-10)
    assert fit.r2 == pytest.approx(1.0, abs=1e-12)
    assert fit.rmse < 1e-12
    np.testing.assert_allclose(fit.predict([0.5, 1.5]), np.polyval(Z_TRUE, [0.5, 1.5]),
                               rtol=1e-12)


def test_quintic_on_noisy_data_reports_noise_level():
    rng = np.random.default_rng(17)
    a = rng.uniform(0.2, 2.0, 1000)
    fit = fit_quintic(a, np.polyval(Z_TRUE, a) + rng.normal(0.0, 0.005, a.size))
    # RMSE estimates the noise sd 0.005; with n = 1000 its sampling error is ~2 %, so 5 %.
    assert fit.rmse == pytest.approx(0.005, rel=0.05)
    assert fit.rmse_dof > fit.rmse
    assert 0.0 < fit.r2 < 1.0


def test_fuel_spread_of_known_curve():
    a = np.linspace(0.2, 2.0, 181)
    fuel_l = np.polyval(Z_TRUE, a)
    dense = np.linspace(0.2, 2.0, 2_000_001)
    values = np.polyval(Z_TRUE, dense)
    expected = (values.max() - values.min()) / values.min() * 100.0
    # Reference from a dense grid (step 9e-7): its extremum error is O(step^2), far below 1e-8.
    assert fuel_spread_pct(a, fuel_l) == pytest.approx(expected, rel=1e-8)
    ext = fit_quintic(a, fuel_l).extrema()
    assert ext["x_peak"] == pytest.approx(dense[values.argmax()], abs=1e-5)  # grid step 9e-7
    assert 0.2 < ext["x_peak"] < 2.0  # an interior peak, found from the derivative's roots


def test_fuel_spread_of_a_line_is_end_to_end():
    a = np.linspace(1.0, 3.0, 50)
    # fuel = a: bottom 1 at a = 1, peak 3 at a = 3 -> (3 - 1) / 1 = 200 %.
    assert fuel_spread_pct(a, a) == pytest.approx(200.0, rel=1e-9)  # rounding only


def test_quintic_needs_six_distinct_points():
    with pytest.raises(InputError):
        fit_quintic([1.0, 2.0, 3.0, 4.0, 5.0, 5.0], [1.0, 2.0, 3.0, 4.0, 5.0, 6.0])


# --- GPR, Eqs. (11)-(21) ---------------------------------------------------------------------------

@pytest.mark.parametrize("ard", [False, True])
def test_matern_matrices_match_sklearn_kernel(ard):
    """Ky of the fitted state (numpy) and of the optimisation (numba) = scikit-learn's kernel."""
    rng = np.random.default_rng(18)
    x = rng.normal(size=(25, 3))
    kernel = make_kernel(3, ard=ard)
    theta = kernel.theta + rng.normal(0.0, 0.5, kernel.theta.size)
    k_ref = kernel.clone_with_theta(theta)(x)
    np.testing.assert_allclose(matern52_ky(x, theta, ard), k_ref, rtol=0,
                               atol=1e-12)  # same formula, rounding only
    k_numba = np.zeros((25, 25))
    inv_length = np.ascontiguousarray(1.0 / np.broadcast_to(np.exp(theta[1:-1]), (3,)))
    _gpr_kernel.matern52_lower(x, inv_length, np.exp(theta[0]), np.exp(theta[-1]), k_numba,
                               np.empty((25, 25)), np.empty((25, 25)))
    np.testing.assert_allclose(np.tril(k_numba), np.tril(k_ref), rtol=0,
                               atol=1e-12)  # the lower triangle it fills; rounding only


def _reference_likelihood(kernel, x, y, h):
    """Profiled Eq. (19) and its gradient written out from scikit-learn's kernel matrix and its
    gradient matrices dKy/dtheta_k (numpy inverse, GLS beta, 0.5 (a^T G a - tr(Ky^-1 G)))."""
    k_y, grads = kernel(x, eval_gradient=True)
    k_y = k_y + JITTER * np.eye(len(y))
    k_inv = np.linalg.inv(k_y)
    beta = (np.linalg.solve(h.T @ k_inv @ h, h.T @ k_inv @ y) if h.shape[1]
            else np.empty(0))
    alpha = k_inv @ (y - h @ beta)
    lml = (-0.5 * (y - h @ beta) @ alpha - 0.5 * np.linalg.slogdet(k_y)[1]
           - 0.5 * len(y) * np.log(2.0 * np.pi))
    grad = np.array([0.5 * (alpha @ grads[:, :, k] @ alpha - np.trace(k_inv @ grads[:, :, k]))
                     for k in range(grads.shape[2])])
    return lml, grad


@pytest.mark.parametrize("ard", [False, True])
@pytest.mark.parametrize("basis", ["none", "constant", "linear"])
def test_fast_objective_equals_the_reference_likelihood_and_gradient(ard, basis):
    """The numba/LAPACK objective L-BFGS-B sees = Eq. (19) and its gradient written out from
    scikit-learn's kernel, and = the fitted state's likelihood (numpy Ky), to rounding."""
    rng = np.random.default_rng(21)
    x = rng.normal(size=(120, 3))
    y = np.sin(x[:, 0]) + 0.3 * x[:, 1] + 0.1 * rng.normal(size=120)
    h = basis_matrix(x, basis)
    kernel = make_kernel(3, ard=ard)
    theta = kernel.theta + rng.normal(0.0, 0.4, 3 + 2 * ard)
    lml_ref, grad_ref = _reference_likelihood(kernel.clone_with_theta(theta), x, y, h)
    post = posterior(matern52_ky(x, theta, ard), y, h)
    objective = FastObjective(x, y, h, ard)
    for _ in range(2):  # buffers are reused between calls
        value, grad = objective(theta)
        # different summation order (one pass over the lower triangle vs dense matrices)
        assert value == pytest.approx(-post.lml, rel=1e-12)
        # and a dense inverse instead of a Cholesky factor: rounding of ~1e3 sums, Ky's
        # condition number at most ~1e3 here (noise variance >= 0.03, signal ~1)
        assert value == pytest.approx(-lml_ref, rel=1e-10)
        np.testing.assert_allclose(grad, -grad_ref, rtol=1e-9, atol=1e-9)


def _matern52(x1: np.ndarray, x2: np.ndarray, sigma_f: float, sigma_l: float) -> np.ndarray:
    """Eq. (16) written out directly."""
    r = np.sqrt(((x1[:, None, :] - x2[None, :, :]) ** 2).sum(axis=-1))
    s = np.sqrt(5.0) * r / sigma_l
    return sigma_f**2 * (1.0 + s + s**2 / 3.0) * np.exp(-s)


def _small_problem(n: int = 40, seed: int = 19) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    x = np.column_stack([rng.uniform(0.2, 2.0, n), rng.uniform(0.8, 2.0, n)])
    y = 0.5 + 0.04 * np.sin(3.0 * x[:, 0]) + 0.02 * x[:, 1] + rng.normal(0.0, 0.004, n)
    return x, y


def test_gpr_linear_basis_matches_direct_equations_19_and_21():
    x, y = _small_problem()
    model = fit_gpr(x, y, basis="linear")
    # Direct computation in original units: standardised distances (as the model), Eq. (16)
    # with the fitted sigma_f [L] and l, Ky = K + sigma^2 I, basis h(x) = (1, x) in raw units.
    xs = (x - model.x_mean) / model.x_scale
    k_y = _matern52(xs, xs, model.sigma_f, model.length_scale[0])
    k_y += (model.sigma_noise**2 + JITTER * model.y_scale**2) * np.eye(len(y))
    k_inv = np.linalg.inv(k_y)
    h = np.column_stack([np.ones(len(y)), x])
    beta = np.linalg.solve(h.T @ k_inv @ h, h.T @ k_inv @ y)  # GLS = argmax_beta Eq. (19)
    # The same linear space in standardised or raw x: same fitted basis coefficients.
    np.testing.assert_allclose(model.beta, beta, rtol=1e-7, atol=1e-9)

    def log_lik(b: np.ndarray) -> float:  # Eq. (19)
        resid = y - h @ b
        return float(-0.5 * resid @ k_inv @ resid - 0.5 * len(y) * np.log(2 * np.pi)
                     - 0.5 * np.linalg.slogdet(k_y)[1])

    assert model.log_marginal_likelihood == pytest.approx(log_lik(beta), abs=1e-7)
    # beta_hat really maximises Eq. (19) over beta: a numerical search from 0 finds it.
    scale = np.array([1.0, 0.1, 0.1])
    found = minimize(lambda u: -log_lik(u * scale), np.zeros(3), method="BFGS").x * scale
    np.testing.assert_allclose(found, beta, rtol=0, atol=1e-4)  # BFGS gtol, in L per unit

    x_new = np.array([[0.5, 1.0], [1.7, 1.9], [1.0, 1.4]])
    xs_new = (x_new - model.x_mean) / model.x_scale
    h_new = np.column_stack([np.ones(3), x_new])
    expected = h_new @ beta + _matern52(xs_new, xs, model.sigma_f, model.length_scale[0]) @ (
        k_inv @ (y - h @ beta))  # Eq. (21)
    np.testing.assert_allclose(model.predict(x_new), expected, rtol=0, atol=1e-9)  # L, rounding


@pytest.mark.parametrize("basis", ["none", "constant", "linear"])
def test_gpr_hyperparameters_maximise_profiled_likelihood(basis):
    x, y = _small_problem(seed=20)
    model = fit_gpr(x, y, basis=basis)
    xs = (x - model.x_mean) / model.x_scale
    ys = (y - model.y_mean) / model.y_scale
    lml0, beta0 = profiled_log_marginal_likelihood(model.kernel, xs, ys, basis)
    # Reported likelihood is the standardised one plus the Jacobian of y -> y_std.
    assert model.log_marginal_likelihood == pytest.approx(lml0 - len(y) * np.log(model.y_scale),
                                                          abs=1e-8)
    np.testing.assert_allclose(beta0, model.beta_standardized, rtol=0, atol=1e-10)
    lo, hi = model.kernel.bounds.T
    for j in range(model.kernel.theta.size):
        for step in (-0.05, 0.05):
            theta = model.kernel.theta.copy()
            theta[j] = np.clip(theta[j] + step, lo[j], hi[j])
            lml, _ = profiled_log_marginal_likelihood(model.kernel.clone_with_theta(theta), xs,
                                                      ys, basis)
            # A (local) maximum: no nearby theta is better beyond the optimiser's tolerance.
            assert lml <= lml0 + 1e-6


def test_gpr_without_basis_matches_sklearn_likelihood():
    x, y = _small_problem(seed=21)
    model = fit_gpr(x, y, basis="none")
    xs = (x - model.x_mean) / model.x_scale
    ys = (y - model.y_mean) / model.y_scale
    reference = GaussianProcessRegressor(make_kernel(2), alpha=JITTER, normalize_y=False,
                                         random_state=0).fit(xs, ys)
    ours, _ = profiled_log_marginal_likelihood(model.kernel, xs, ys, "none")
    # With h = () Eq. (19) is scikit-learn's likelihood: equal at any theta ...
    assert ours == pytest.approx(reference.log_marginal_likelihood(model.kernel.theta), abs=1e-8)
    # ... and both optimisers (same start, L-BFGS-B) reach the same optimum, to their tolerance.
    assert ours == pytest.approx(reference.log_marginal_likelihood_value_, abs=1e-4)
    np.testing.assert_allclose(model.predict(x), model.y_mean + model.y_scale * reference.predict(
        xs), rtol=0, atol=1e-5)  # L; hyperparameters agree to the optimisers' tolerance


def test_gpr_recovers_smooth_function_in_cross_validation():
    rng = np.random.default_rng(22)
    x = rng.uniform(0.0, 2.0 * np.pi, 200)
    y = np.sin(x) + rng.normal(0.0, 0.05, x.size)
    cv = cross_validate_gpr(x, y, folds=5, seed=0)
    # Noise variance 0.0025 vs signal variance ~0.5 caps R^2 near 0.995; 0.95 is the spec.
    assert cv["r2"] > 0.95
    assert min(cv["fold_r2"]) > 0.95
    assert cv["rmse_l"] < 0.07  # noise sd 0.05 plus a small fit error
    assert sum(cv["fold_sizes"]) == 200 and cv["predictions"].shape == (200,)
    # Seeded folds: the same numbers on a rerun.
    again = cross_validate_gpr(x, y, folds=5, seed=0)
    assert again["r2"] == cv["r2"] and again["fold_rmse_l"] == cv["fold_rmse_l"]


def test_gpr_ard_and_linear_trend():
    rng = np.random.default_rng(23)
    params = {"accel_m_s2": rng.uniform(0.2, 2.0, 150), "headway_s": rng.uniform(0.8, 2.0, 150)}
    x = feature_matrix(params, ["accel_m_s2", "headway_s"])
    y = 0.5 + 0.05 * np.sin(2.5 * x[:, 0]) + 0.01 * x[:, 1] + rng.normal(0.0, 0.002, 150)
    model = fit_gpr(x, y, basis="linear", ard=True, feature_names=["accel_m_s2", "headway_s"])
    assert model.length_scale.shape == (2,)
    # Fuel is nonlinear in a, linear in T (absorbed by the basis): a needs the shorter scale.
    assert model.length_scale[0] < model.length_scale[1]
    # Noise sd 0.002 L is recovered within a factor 1.5 (150 points, ML estimate).
    assert 0.002 / 1.5 < model.sigma_noise < 0.002 * 1.5
    mean, std = model.predict(x[:5], return_std=True)
    assert mean.shape == std.shape == (5,) and np.all(std >= 0)
    assert model.feature_names == ("accel_m_s2", "headway_s")


def test_ard_beats_isotropic_when_length_scales_differ():
    """Fuel-like target: strongly non-linear in one input, gently curved in two others. One
    shared length scale must compromise; ARD fits each (the issue-11 finding on real drivers)."""
    rng = np.random.default_rng(31)
    n = 300
    x = np.column_stack([rng.uniform(0.2, 2.0, n), rng.uniform(1.0, 3.0, n),
                         rng.uniform(0.8, 2.0, n)])
    y = (np.sin(4.0 * x[:, 0]) + 0.3 * (x[:, 1] - 2.0) ** 2 + 0.2 * (x[:, 2] - 1.4) ** 2
         + rng.normal(0.0, 0.01, n))
    iso = cross_validate_gpr(x, y, folds=5, seed=0, ard=False)
    ard = cross_validate_gpr(x, y, folds=5, seed=0, ard=True)
    # ARD's held-out error must be clearly lower (noise sd 0.01 sets the floor for both);
    # a factor 1.5 in RMSE is far beyond fold-to-fold noise at n = 300
    assert ard["rmse_l"] < iso["rmse_l"] / 1.5
    assert ard["r2"] > iso["r2"]
    model = fit_gpr(x, y, ard=True)
    # the fast input gets the shortest length scale
    assert np.argmin(model.length_scale) == 0


def test_gpr_estimator_follows_the_sklearn_contract():
    from sklearn.base import clone
    from sklearn.exceptions import NotFittedError
    from sklearn.model_selection import cross_val_score

    from ecosumo.analysis import GPRFuelRegressor

    rng = np.random.default_rng(24)
    x = rng.uniform(0.0, 2.0 * np.pi, (80, 1))
    y = np.sin(x[:, 0]) + rng.normal(0.0, 0.05, 80)
    est = GPRFuelRegressor(ard=True)
    with pytest.raises(NotFittedError):
        est.predict(x)
    assert est.fit(x, y) is est  # fit returns self
    assert est.n_features_in_ == 1 and est.length_scale_.shape == (1,)
    assert not hasattr(clone(est), "model_")  # fitted state is not a parameter
    # scikit-learn's own cross-validation runs on it; R^2 of a noisy sine (noise var 0.0025 vs
    # signal var 0.5 caps R^2 near 0.995): 0.9 on every fold
    assert cross_val_score(GPRFuelRegressor(), x, y, cv=4).min() > 0.9


def test_gpr_rejects_bad_input():
    with pytest.raises(InputError):
        fit_gpr(np.ones((10, 2)), np.arange(10.0))  # constant columns
    with pytest.raises(InputError):
        fit_gpr(np.arange(10.0), np.arange(10.0), basis="quadratic")
    with pytest.raises(InputError):
        feature_matrix({"a": np.ones(3)}, ["b"])


# --- test drivers (Eq. (22)) and KL divergence (Eq. (23)) ------------------------------------------

def test_kl_identical_samples_is_zero_and_shift_increases_it():
    rng = np.random.default_rng(24)
    p = rng.normal(0.0, 1.0, 5000)
    assert kl_divergence(p, p) == 0.0  # identical histograms, identical pseudo-counts
    same = kl_divergence(p, rng.normal(0.0, 1.0, 5000))
    half = kl_divergence(p, rng.normal(0.5, 1.0, 5000))
    one = kl_divergence(p, rng.normal(1.0, 1.0, 5000))
    # Two samples of one distribution: only the binned sampling noise, ~ (bins - 1) / n ~ 0.01.
    assert same < 0.03
    # KL(N(0,1) || N(mu,1)) = mu^2 / 2: 0.125 and 0.5; binning and tails bias it by ~10-20 %.
    assert half == pytest.approx(0.125, rel=0.3)
    assert one == pytest.approx(0.5, rel=0.3)
    assert same < half < one


def test_kl_rows_are_kl_divergence_row_by_row():
    """kl_divergence_rows (every bootstrap resample at once) gives kl_divergence of each row pair
    bit for bit: values on the bin edges, ties, a row whose pooled range is one value."""
    rng = np.random.default_rng(23)
    p = np.round(rng.normal(3.0, 1.0, (40, 300)), 1)  # many ties and values on edges
    q = p + np.round(rng.normal(0.2, 0.5, p.shape), 1)
    p[0], q[0] = 2.5, 2.5  # one value only: histogram_bin_edges widens the range by 0.5
    p[1, :10], q[1, -10:] = p[1].min() - 1.0, q[1].max() + 1.0  # extremes on the outer edges
    for bins in (1, 7, 23):
        rows = kl_divergence_rows(p, q, bins=bins)
        expected = [kl_divergence(p[r], q[r], bins=bins) for r in range(p.shape[0])]
        assert rows.tolist() == expected
    assert len(set(rows.tolist())) > 30  # the rows differ: not one number repeated


def test_kl_binning_and_smoothing():
    p = np.array([0.1, 0.2, 0.3, 0.4])
    q = np.array([10.1, 10.2, 10.3, 10.4])
    # Disjoint samples: finite with pseudo-counts, infinite without.
    assert np.isfinite(kl_divergence(p, q, bins=4))
    assert kl_divergence(p, q, bins=4, pseudocount=0.0) == np.inf
    edges, pp, qq = histogram_pmfs(p, q, bins=4)
    assert edges[0] == 0.1 and edges[-1] == 10.4  # common bins over the union range
    assert pp.sum() == pytest.approx(1.0) and qq.sum() == pytest.approx(1.0)  # rounding only
    # Hand computation with 2 bins and pseudo-count 0.5: P = (4.5, 0.5)/5, Q = (0.5, 4.5)/5.
    expected = 0.9 * np.log(9.0) + 0.1 * np.log(1.0 / 9.0)
    assert kl_divergence(p, q, bins=2) == pytest.approx(expected, rel=1e-12)
    with pytest.raises(InputError):
        kl_divergence(p, q, bins=np.array([0.0, 1.0]))  # q outside the given edges
