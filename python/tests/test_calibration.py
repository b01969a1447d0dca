"""Calibration recovers known SYS Cam-clay parameters from synthetic curves (seconds)."""
import os
import sys
import time

import numpy as np
import pytest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "examples"))
import calibrate_sys  # noqa: E402  (python/examples/calibrate_sys.py)

from geomech.calibration import calibrate  # noqa: E402
from geomech import studies  # noqa: E402


def test_noise_free_curves_give_back_the_parameters():
    truth = calibrate_sys.TRUTH

    def simulate(x):
        q, p = studies.undrained_curves({**truth, **x}, outputs=30)
        return np.concatenate([q, p])

    observed = simulate({})
    t0 = time.perf_counter()
    fit = calibrate(simulate, observed, {"M": (1.15, 0.7, 1.6), "b_r": (2.0, 0.2, 10.0)},
                    sigma=1.0, xtol=1e-12, ftol=1e-12)
    assert time.perf_counter() - t0 < 60
    assert fit.as_dict()["M"] == pytest.approx(truth["M"], rel=1e-4)
    assert fit.as_dict()["b_r"] == pytest.approx(truth["b_r"], rel=1e-3)
    assert fit.rms < 1e-2


def test_noisy_quick_example_recovers_within_its_standard_errors():
    fit = calibrate_sys.run(quick=True, verbose=False, outputs=30)
    truth = calibrate_sys.TRUTH
    for name, value, se in zip(fit.names, fit.values, fit.stderr):
        # Gauss-Newton standard errors: the estimate lies within 4 of them of the truth
        assert abs(value - truth[name]) < 4 * se + 1e-9, (name, value, se)
        assert abs(value - truth[name]) / truth[name] < 0.1, (name, value)
    assert 0.7 < fit.rms < 1.3  # residuals at the noise level: nothing systematic left
