"""Ready-made element-test studies of SYS Cam-clay (picklable, for geomech.study and the
examples): a base case, parameter overrides, and scalar/curve results.

The base material is the loose sand of the source paper (data/materials/sand_case1.json,
Table 2 case 1, kPa); the tests are undrained and drained triaxial compression from its
initial state (p0 = 294.3 kPa, OCR 1.25, R*0 = 1/73.73).
"""
import numpy as np

from ._cases import data_path, load_json, set_value
from .elementtest import elementtest


def sand_material(**parameters):
    """The case-1 sand block with `parameters` overriding its parameters."""
    block = load_json(data_path("materials", "sand_case1.json"))
    block.pop("title", None)
    for k, v in parameters.items():
        block = set_value(block, "parameters/" + k, float(v))
    return block


def triaxial_case(material, path="triaxial_undrained", eps_a=0.1, outputs=50, rtol=1e-9):
    """A one-stage triaxial compression case (eps_a compression positive)."""
    return {"title": f"{path} to eps_a = {eps_a}",
            "material": material,
            "loading": [{"path": path, "eps_a": eps_a, "outputs": outputs}],
            "integrator": {"rtol": rtol, "atol": 1e-11}}


def undrained_curves(parameters, eps_a=0.1, outputs=50):
    """q and p' of undrained triaxial compression at `outputs` equally spaced eps_a (arrays)."""
    r = elementtest(triaxial_case(sand_material(**parameters), "triaxial_undrained", eps_a,
                                  outputs), warn=False)
    if not r.completed:
        raise RuntimeError(r.failure)
    return r["q"][1:], r["p"][1:]


def drained_curves(parameters, eps_a=0.1, outputs=50):
    """q and eps_v of drained triaxial compression (constant lateral stress)."""
    r = elementtest(triaxial_case(sand_material(**parameters), "triaxial_drained", eps_a,
                                  outputs), warn=False)
    if not r.completed:
        raise RuntimeError(r.failure)
    return r["q"][1:], r["eps_v"][1:]


def peak_q(parameters):
    """Undrained triaxial compression to eps_a = 0.1: {"q_peak", "p_at_peak", "eps_a_at_peak",
    "q_end", "p_end"} for the parameter overrides `parameters` (a dict)."""
    r = elementtest(triaxial_case(sand_material(**parameters), "triaxial_undrained", 0.1, 100),
                    warn=False)
    q, p, e = r["q"], r["p"], r["eps_a"]
    i = int(np.argmax(q))
    return {"q_peak": float(q[i]), "p_at_peak": float(p[i]), "eps_a_at_peak": float(e[i]),
            "q_end": float(q[-1]), "p_end": float(p[-1]), "status": r.status}
