"""Calibrating SYS Cam-clay to triaxial curves with scipy.optimize (geomech.calibration).

Synthetic "laboratory" curves are made from the known parameters of the source paper's loose
sand (data/materials/sand_case1.json) plus Gaussian noise: undrained triaxial compression
(q and p' against eps_a) and drained triaxial compression (q and eps_v against eps_a), both to
eps_a = 0.1 from p0 = 294.3 kPa. The fit starts away from the truth, inside bounds, and must
recover it; the report gives the fitted values, standard errors, sensitivities and the
correlations, then the sensitivities of every other parameter at the truth: those the tests
cannot identify have (near-)zero sensitivity.

    PYTHONPATH=build/python /usr/bin/python3 python/examples/calibrate_sys.py [--quick]

--quick fits M, a, b_r from the undrained test only (seconds; the unit test does this).
"""
import argparse
import time

import numpy as np

import geomech
from geomech import studies
from geomech.calibration import calibrate, identifiability, sensitivities

TRUTH = {"lambda": 0.050, "kappa": 0.012, "M": 1.0, "N": 1.98, "nu": 0.3, "m": 0.06,
         "a": 2.2, "b": 1.0, "c": 1.0, "c_s": 1.0, "b_r": 3.5, "m_b": 0.7}
SIGMA_STRESS = 1.0   # kPa, noise of q and p'
SIGMA_STRAIN = 1e-4  # noise of eps_v


def curves(params, quick, outputs):
    """The observed quantities for a parameter dict, one vector."""
    q_u, p_u = studies.undrained_curves(params, outputs=outputs)
    if quick:
        return np.concatenate([q_u, p_u])
    q_d, ev_d = studies.drained_curves(params, outputs=outputs)
    return np.concatenate([q_u, p_u, q_d, ev_d])


def sigmas(n, quick):
    s = [SIGMA_STRESS] * (2 * n)
    if not quick:
        s += [SIGMA_STRESS] * n + [SIGMA_STRAIN] * n
    return np.array(s)


def run(quick=False, seed=2026, outputs=40, verbose=True):
    fitted = {"M": (1.15, 0.7, 1.6), "a": (1.2, 0.2, 6.0), "b_r": (2.0, 0.2, 10.0)}
    if not quick:
        fitted.update({"m": (0.1, 0.005, 1.0), "m_b": (0.5, 0.1, 0.95)})
    sigma = sigmas(outputs, quick)
    rng = np.random.default_rng(seed)
    clean = curves(TRUTH, quick, outputs)
    observed = clean + sigma * rng.standard_normal(clean.shape)

    def simulate(x):
        return curves({**TRUTH, **x}, quick, outputs)

    fit = calibrate(simulate, observed, fitted, sigma=sigma, xtol=1e-10, ftol=1e-10)
    if verbose:
        print("fitted (synthetic data: truth + noise, sigma = "
              f"{SIGMA_STRESS} kPa / {SIGMA_STRAIN:g}; seed {seed}):")
        print(fit.report(truth=TRUTH))
        others = {k: v for k, v in TRUTH.items() if k not in fitted}
        t0 = time.perf_counter()
        sens, sv = sensitivities(simulate, others, sigma=sigma)
        print(f"\nsensitivities at the truth of the parameters not fitted "
              f"(||d r/d ln x||, r in noise units; {time.perf_counter() - t0:.1f} s):")
        for k in sorted(sens, key=sens.get):
            print(f"{k:>8} {sens[k]:10.3g}")
        print("\nleast identifiable combinations of all 12 parameters at the truth (singular "
              "value of d r/d ln x; < 1: below the noise):")
        for sv, direction in identifiability(simulate, TRUTH, sigma=sigma):
            big = sorted(direction, key=lambda n: -abs(direction[n]))[:4]
            print(f"  {sv:9.3g}: " + ", ".join(f"{n} {direction[n]:+.2f}" for n in big))
    return fit


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--seed", type=int, default=2026)
    a = ap.parse_args()
    run(a.quick, a.seed)
