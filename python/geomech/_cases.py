"""Cases and material blocks as Python objects: JSON text, files, paths inside them."""
import copy
import json
import os

from . import _core
from ._build_paths import BIN_DIR, SOURCE_DIR


def data_path(*parts):
    """A path under the repository's data/ folder, e.g. data_path("elementtest", "case1.json")."""
    return os.path.join(SOURCE_DIR, "data", *parts)


def load_json(file):
    """Reads a JSON file as the executables do (comments allowed)."""
    return _core.load_json(os.fspath(file))


def _default(o):
    # numpy scalars and arrays (numpy.float64 is already a float).
    if hasattr(o, "tolist"):
        return o.tolist()
    raise TypeError(f"{type(o).__name__} is not JSON serialisable")


def to_json_text(obj):
    """JSON text of a case or block; numpy values are accepted, NaN/inf are refused."""
    return json.dumps(obj, default=_default, allow_nan=False)


def load_case(file, inline_material=True):
    """A case file as a dict. With inline_material, a material given as a file name is read
    (relative to the case file) and put inline, so the dict runs from any folder and its
    parameters can be changed with set_value(case, "material/parameters/a", 2.0)."""
    file = os.fspath(file)
    case = load_json(file)
    mat = case.get("material") if isinstance(case, dict) else None
    if inline_material and isinstance(mat, str):
        path = mat if os.path.isabs(mat) else os.path.join(os.path.dirname(file) or ".", mat)
        block = load_json(path)
        block.pop("title", None)
        block.pop("description", None)
        case["material"] = block
    return case


def set_value(obj, path, value):
    """A copy of `obj` with the value at the slash-separated `path` ("material/parameters/a",
    "loading/0/eps_a") replaced; missing object keys are created."""
    out = copy.deepcopy(obj)
    keys = [k for k in path.strip("/").split("/") if k]
    node = out
    for k in keys[:-1]:
        node = node[int(k)] if isinstance(node, list) else node.setdefault(k, {})
    last = keys[-1]
    if isinstance(node, list):
        node[int(last)] = value
    else:
        node[last] = value
    return out


def source_of(case, base_dir, name):
    """(text, file, from_file) for _core: a dict/list -> JSON text named base_dir/name; a str
    starting with '{' -> JSON text; any other str or path -> a file."""
    if isinstance(case, (dict, list)):
        text = to_json_text(case)
    elif isinstance(case, str) and case.lstrip().startswith("{"):
        text = case
    elif isinstance(case, (str, os.PathLike)):
        return "", os.fspath(case), True
    else:
        raise TypeError("a case is a dict, JSON text or a file path, got " + type(case).__name__)
    base = os.fspath(base_dir) if base_dir is not None else os.getcwd()
    return text, os.path.join(base, name), False


def input_error(text):
    """geomech.InputError from an executable's message "file: /json/path: message" (file and
    path split off where the text has that form)."""
    e = _core.InputError(text)
    parts = text.split(": ", 2)
    if len(parts) == 3 and parts[1].startswith("/"):
        e.file, e.path, e.message = parts
    else:
        e.file, e.path, e.message = "", "", text
    return e
