"""geomech: Python interface of ssph-geomech (python/README.md).

    import geomech
    r = geomech.elementtest("data/elementtest/case1.json")
    r.response["q"], r.meta["status"]

Conventions are the project's (docs/interface.md): tension-positive Cauchy stress, p and q
compression positive, kPa in the shipped data. Every C++ call releases the GIL.
"""
from ._core import InputError, IoError, State, build_info, conventions, model_names, model_info
from ._core import models_help, rate_names, rate_spin, incremental_rotation, material_rate
from ._cases import load_json, load_case, set_value, data_path, BIN_DIR, SOURCE_DIR
from .model import Model
from .elementtest import elementtest, ElementTestResult
from .particles import run_particles, ParticleRun, read_vtp, read_csv
from .report import run_report, ReportResult

__all__ = [
    "InputError", "IoError", "State", "Model", "elementtest", "ElementTestResult",
    "run_particles", "ParticleRun", "run_report", "ReportResult", "load_json", "load_case",
    "set_value", "data_path", "read_vtp", "read_csv", "build_info", "conventions",
    "model_names", "model_info", "models_help", "rate_names", "rate_spin",
    "incremental_rotation", "material_rate", "BIN_DIR", "SOURCE_DIR",
]
