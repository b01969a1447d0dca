"""A constitutive model made from a material block (models/model.hpp)."""
import os

import numpy as np

from . import _core
from ._cases import to_json_text


class Model:
    """A model from a material block: a dict {"model", "parameters", "initial_state"}, JSON text
    or a material file name. A relative file name inside a dict is relative to base_dir (default
    the current folder). Errors raise geomech.InputError naming the JSON path (paths of an
    inline block start at /material).

    State is geomech.State (stress 3x3 tension positive, internal vector in the order of
    internal_variables). D and L are 3x3 [1/time]; every method returns new states.
    """

    def __init__(self, material, base_dir=None, name="<material>"):
        if isinstance(material, (str, os.PathLike)) and not str(material).lstrip().startswith("{"):
            text, file = to_json_text(os.fspath(material)), os.path.join(os.getcwd(), "<material>")
        else:
            text = material if isinstance(material, str) else to_json_text(material)
            file = os.path.join(os.fspath(base_dir) if base_dir else os.getcwd(), name)
        self._m = _core.Material._from_json(text, file)

    # --- description -------------------------------------------------------------------------
    @property
    def name(self):
        return self._m.name

    @property
    def parameters(self):
        """Resolved parameters and switches (defaults filled in), as in meta.json."""
        return self._m.parameters

    @property
    def internal_variables(self):
        """[(name, unit, doc)] of the stored internal variables, in State.internal order."""
        return self._m.internal_variables

    @property
    def internal_names(self):
        return [v[0] for v in self._m.internal_variables]

    @property
    def output_variables(self):
        return self._m.output_variables

    @property
    def tensor_internals(self):
        return self._m.tensor_internals

    @property
    def resolved(self):
        return self._m.resolved

    @property
    def warnings(self):
        return self._m.warnings

    # --- states ------------------------------------------------------------------------------
    def initial_state(self, initial_state=None):
        """The block's initial state, or the one an "initial_state" dict gives."""
        if initial_state is None:
            return self._m.initial
        state, _warnings = self._m._initial_state(to_json_text(initial_state))
        return state

    def state_dict(self, state):
        """The state as JSON-like dict: stress and every internal variable by name."""
        return self._m.state_dict(state)

    def internal(self, state):
        """The internal variables of `state` as {name: value} (vector internals as arrays)."""
        return dict(zip(self.internal_names, state.internal))

    # --- the two forms of models/model.hpp ----------------------------------------------------
    def rate(self, state, D, branch="automatic", tangent=False):
        """Rate form: dict stress_rate (objective), internal_rate, loading_indicator, plastic,
        status ("ok", "reduce_step", "failed"), message and, with tangent, the 6x6 Mandel-basis
        d(stress_rate)/dD."""
        return self._m.rate(state, np.asarray(D, dtype=float), branch, tangent)

    def tangent(self, state, D, branch="automatic"):
        """The 6x6 tangent d(stress rate)/dD (Mandel basis [xx, yy, zz, sqrt2 xy,
        sqrt2 yz, sqrt2 zx] of models/tensor.hpp) at `state` for the direction D."""
        r = self.rate(state, D, branch, tangent=True)
        if r["status"] != "ok":
            raise RuntimeError("rate failed: " + r["message"])
        return r["tangent"]

    def advance(self, state, D, dt, tolerance=1e-6, max_substeps=100000, min_fraction=1e-9):
        """Incremental form (no spin): (new_state, info) with info status/message/substeps."""
        return self._m.advance(state, np.asarray(D, dtype=float), dt, tolerance, max_substeps,
                               min_fraction)

    def objective_advance(self, state, L, F_n, F_np1, dt, rate="green_naghdi", tolerance=1e-6,
                          max_substeps=100000, min_fraction=1e-9):
        """Objective incremental update of models/objective_rate.hpp over one step with velocity
        gradient L and deformation gradients F_n, F_np1: (new_state, info)."""
        a = lambda x: np.asarray(x, dtype=float)
        return self._m.objective_advance(state, a(L), a(F_n), a(F_np1), dt, rate, tolerance,
                                         max_substeps, min_fraction)

    def outputs(self, state):
        """The model's reported variables (CSV columns after p, q) at `state`."""
        return self._m.outputs(state)

    def correct(self, state):
        return self._m.correct(state)

    def yield_function(self, state):
        return self._m.yield_function(state)

    def wave_speed(self, state, density):
        return self._m.wave_speed(state, density)

    def stress_scale(self, state):
        return self._m.stress_scale(state)

    def __repr__(self):
        return f"geomech.Model({self.name!r})"
