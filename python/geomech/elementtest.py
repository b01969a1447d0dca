"""The element test (elementtest/, docs/interface.md "Element test file") from Python."""
import warnings as _warnings

from . import _core
from ._cases import source_of


class ElementTestResult:
    """One element-test run.

    response   dict column name -> 1D numpy array (the columns of response.csv, same order,
               bit-identical values)
    meta       the meta.json content (dict); meta["status"] is "completed" or "failed"
    completed  False after a numerical breakdown: response then holds the rows computed before
               it, failure says where and why, replay is the replay.json case (a dict)
    timing     seconds in C++: read_s (case), run_s (integration), post_s (table, files),
               convert_s (to Python objects)
    """

    def __init__(self, d):
        self.response = d["response"]
        self._record = d["record"]  # meta.json / replay.json built on first use
        self._meta = self._replay = None
        self.completed = d["completed"]
        self.failure = d["failure"] or None
        self.warnings = d["warnings"]
        self.timing = d["timing"]

    @property
    def meta(self):
        """The meta.json content (a dict, converted from C++ on first access)."""
        if self._meta is None:
            self._meta = self._record.meta()
        return self._meta

    @property
    def replay(self):
        """After a breakdown the replay.json case (a dict), else None."""
        if self._replay is None and not self.completed:
            self._replay = self._record.replay()
        return self._replay

    @property
    def status(self):
        return "completed" if self.completed else "failed"

    @property
    def columns(self):
        return list(self.response)

    def __getitem__(self, column):
        return self.response[column]

    def __len__(self):
        return len(next(iter(self.response.values()))) if self.response else 0

    def dataframe(self):
        """The response as a pandas DataFrame (needs pandas; not a dependency of geomech)."""
        try:
            import pandas
        except ImportError as e:  # pragma: no cover - depends on the machine
            raise ImportError("ElementTestResult.dataframe() needs pandas "
                              "(apt-get install python3-pandas)") from e
        return pandas.DataFrame(self.response)

    def __repr__(self):
        return f"<ElementTestResult {self.status}, {len(self)} rows, {len(self.response)} columns>"


def elementtest(case, base_dir=None, name="<case>", out_dir=None, overwrite=False,
                warn=True):
    """Runs one element-test case and returns an ElementTestResult.

    case      a dict (the case file's content), JSON text, or a case file path. A relative
              material file name in a dict or text is relative to base_dir (default: the
              current folder); in a file, relative to the file.
    name      names a dict/text case in error messages (and gives the default title)
    out_dir   also write response.csv, meta.json (and replay.json) there, as the executable
              does (an existing non-empty folder only with overwrite)

    A bad case raises geomech.InputError whose str() is the executable's exit-1 message
    ("file: /json/path: message"; attributes file, path, message). A breakdown is a result
    (completed False, status "failed"), as the executable's exit 2. The GIL is released while
    the case runs, so threads run cases in parallel.
    """
    text, file, from_file = source_of(case, base_dir, name)
    d = _core.run_element_test(text, file, from_file, "" if out_dir is None else str(out_dir),
                               overwrite)
    if warn:
        for w in d["warnings"]:
            _warnings.warn("elementtest: " + w, stacklevel=2)
    return ElementTestResult(d)
