"""Least-squares calibration of model parameters to element-test curves (scipy.optimize).

    fit = calibrate(simulate, observed, {"M": (1.2, 0.8, 1.6), "a": (1.0, 0.1, 5.0)}, sigma=0.5)
    print(fit.report())

simulate(params) returns the predicted curve values (one 1D array, the same length and order as
observed) for a dict of the calibrated parameters. The fit minimises
sum(((simulate(x) - observed) / sigma)^2) with scipy.optimize.least_squares (trust-region
reflective, bounds) in scaled variables u = x / x0. The Jacobian is taken by forward
differences; its columns run in threads (the element test releases the GIL).

Sensitivities and identifiability (reported by CalibrationResult):
  - s_j = ||d r / d ln x_j|| with r = (simulate - observed)/sigma: how many noise standard
    deviations (summed in quadrature over the curve) a 100 % change of x_j moves the
    prediction, to first order;
  - the covariance of the estimate, C = s2 (J^T J)^-1 (J in the parameters, s2 the residual
    variance of the fit), gives standard errors and correlations (Gauss-Newton linearisation,
    e.g. Seber & Wild, Nonlinear Regression, 1989, sec. 2.1);
  - the singular values of the scaled Jacobian J_j * x_j: a near-zero one means a combination
    of parameters that the chosen curves cannot identify (its right singular vector is printed).
"""
from concurrent.futures import ThreadPoolExecutor
import time

import numpy as np
from scipy.optimize import least_squares


class CalibrationResult:
    """values, initial, bounds, names; stderr, correlation; sensitivity (s_j above);
    singular_values and their right singular vectors (rows of null_directions); cost,
    rms (residual root mean square in units of sigma), nfev, njev, wall_s, scipy (the
    scipy.optimize.OptimizeResult)."""

    def __repr__(self):
        return "<CalibrationResult " + ", ".join(
            f"{n}={v:.6g}" for n, v in zip(self.names, self.values)) + ">"

    def as_dict(self):
        return dict(zip(self.names, self.values))

    def report(self, truth=None):
        """A plain-text table: fitted value, standard error, bounds, sensitivity and (when
        `truth` gives the known values) the relative error."""
        lines = [f"{'param':>8} {'initial':>10} {'fitted':>12} {'std.err':>10} "
                 f"{'bounds':>19} {'sens.':>9}" + (f" {'true':>10} {'rel.err':>9}" if truth
                                                   else "")]
        for i, n in enumerate(self.names):
            lo, hi = self.bounds[i]
            s = (f"{n:>8} {self.initial[i]:10.5g} {self.values[i]:12.6g} {self.stderr[i]:10.3g} "
                 f"[{lo:8.3g},{hi:8.3g}] {self.sensitivity[i]:9.3g}")
            if truth:
                t = truth[n]
                s += f" {t:10.5g} {abs(self.values[i] - t) / abs(t):9.2e}"
            lines.append(s)
        lines.append(f"rms residual {self.rms:.3g} sigma, {self.nfev} curve evaluations ({self.njev} "
                     f"Jacobians), {self.wall_s:.2f} s")
        lines.append("singular values of the scaled Jacobian: " +
                     " ".join(f"{v:.3g}" for v in self.singular_values))
        lines.append("correlations:")
        for i, n in enumerate(self.names):
            lines.append(f"{n:>8} " + " ".join(f"{c:6.2f}" for c in self.correlation[i]))
        return "\n".join(lines)


def _jacobian(f, u, f0, step, pool):
    """Forward differences of f at u (columns in parallel), relative step."""
    def column(j):
        du = step * max(1.0, abs(u[j]))
        v = u.copy()
        v[j] += du
        return (f(v) - f0) / du
    cols = list(pool.map(column, range(len(u)))) if pool else [column(j) for j in range(len(u))]
    return np.column_stack(cols)


def sensitivities(simulate, params, sigma=1.0, step=-1e-4, threads=2):
    """Scaled sensitivities s_j = ||d r / d ln x_j|| (r = simulate / sigma) at `params`
    (dict) by one-sided differences of relative size |step| (backward by default: parameters
    often sit at an upper bound, e.g. c_s = 1), and the singular values of that Jacobian."""
    names = list(params)
    x0 = np.array([params[n] for n in names], dtype=float)
    f = lambda u: np.asarray(simulate(dict(zip(names, u * x0))), dtype=float) / sigma
    with ThreadPoolExecutor(threads) as pool:
        J = _jacobian(f, np.ones(len(x0)), f(np.ones(len(x0))), step, pool)
    return dict(zip(names, np.linalg.norm(J, axis=0))), np.linalg.svd(J, compute_uv=False)


def identifiability(simulate, params, sigma=1.0, step=-1e-4, threads=2, count=3):
    """The `count` least identifiable combinations of ln(parameters) at `params`: [(singular
    value, {name: component})], smallest first, from the SVD of the scaled Jacobian
    d r / d ln x (r = simulate / sigma). A singular value well below 1 means that moving the
    parameters along that direction by 100 % changes the curves by less than the noise: the
    tests cannot identify that combination."""
    names = list(params)
    x0 = np.array([params[n] for n in names], dtype=float)
    f = lambda u: np.asarray(simulate(dict(zip(names, u * x0))), dtype=float) / sigma
    with ThreadPoolExecutor(threads) as pool:
        J = _jacobian(f, np.ones(len(x0)), f(np.ones(len(x0))), step, pool)
    _, sv, Vt = np.linalg.svd(J, full_matrices=False)
    out = []
    for k in range(1, min(count, len(sv)) + 1):
        v = Vt[-k] * np.sign(Vt[-k][np.argmax(np.abs(Vt[-k]))])
        out.append((float(sv[-k]), {n: float(c) for n, c in zip(names, v)}))
    return out


def calibrate(simulate, observed, params, sigma=1.0, step=1e-4, threads=2, **kwargs):
    """Fits the parameters `params` = {name: (initial, lower, upper)} so that simulate(dict)
    matches `observed` (1D array) in the least-squares sense with weights 1/sigma (a number or
    an array like observed). kwargs go to scipy.optimize.least_squares (e.g. xtol, max_nfev).
    Returns a CalibrationResult."""
    t0 = time.perf_counter()
    names = list(params)
    x0 = np.array([params[n][0] for n in names], dtype=float)
    lo = np.array([params[n][1] for n in names], dtype=float)
    hi = np.array([params[n][2] for n in names], dtype=float)
    if np.any(x0 == 0):
        raise ValueError("initial values must be non-zero (the fit is scaled by them)")
    if np.any(lo >= hi) or np.any(x0 < lo) or np.any(x0 > hi):
        raise ValueError("need lower < upper and lower <= initial <= upper for every parameter")
    observed = np.asarray(observed, dtype=float)
    sigma = np.broadcast_to(np.asarray(sigma, dtype=float), observed.shape)
    counts = {"f": 0, "j": 0}

    def residual(u):
        counts["f"] += 1
        pred = np.asarray(simulate(dict(zip(names, u * x0))), dtype=float)
        if pred.shape != observed.shape:
            raise ValueError(f"simulate returned shape {pred.shape}, observed is "
                             f"{observed.shape}")
        return (pred - observed) / sigma

    ulo, uhi = np.minimum(lo / x0, hi / x0), np.maximum(lo / x0, hi / x0)
    with ThreadPoolExecutor(threads) as pool:
        def jac(u):
            counts["j"] += 1
            return _jacobian(residual, u, residual(u), step, pool)
        kwargs.setdefault("x_scale", "jac")
        sol = least_squares(residual, np.ones(len(x0)), jac=jac, bounds=(ulo, uhi),
                            method="trf", **kwargs)
        J_u = jac(sol.x)
    x = sol.x * x0
    J = J_u / x0  # d r / d x
    m, n = J.shape
    s2 = float(sol.fun @ sol.fun) / max(m - n, 1)
    Js = J * x  # d r / d ln x
    U, sv, Vt = np.linalg.svd(Js, full_matrices=False)
    try:
        cov = s2 * np.linalg.inv(J.T @ J)
        stderr = np.sqrt(np.maximum(np.diag(cov), 0.0))
        corr = cov / np.outer(stderr, stderr)
    except np.linalg.LinAlgError:
        stderr = np.full(n, np.inf)
        corr = np.full((n, n), np.nan)
    r = CalibrationResult()
    r.names, r.values, r.initial = names, x, x0
    r.bounds = list(zip(lo, hi))
    r.stderr, r.correlation = stderr, corr
    r.sensitivity = np.linalg.norm(Js, axis=0)
    r.singular_values, r.null_directions = sv, Vt
    r.cost, r.rms = sol.cost, float(np.sqrt(np.mean(sol.fun ** 2)))
    r.nfev, r.njev = counts["f"], counts["j"]
    r.wall_s = time.perf_counter() - t0
    r.scipy = sol
    return r
