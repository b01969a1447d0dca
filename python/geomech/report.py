"""Accuracy reports (report/, docs/interface.md "Report file") from Python.

The report executable runs its element tests and particle runs as subprocesses itself, so
geomech runs it as a subprocess too and reads its documented outputs.
"""
import os
import subprocess

from ._build_paths import BIN_DIR
from .particles import read_csv


class ReportResult:
    """A written report: out_dir, exit_code, metrics (metrics.csv as dict of columns, when the
    report wrote one), markdown (report.md text), log (the report's progress and errors)."""

    def __init__(self, out_dir, proc):
        self.out_dir = out_dir
        self.exit_code = proc.returncode
        self.log = proc.stdout + proc.stderr
        m = os.path.join(out_dir, "metrics.csv")
        self.metrics = _read_text_table(m) if os.path.exists(m) else None
        md = os.path.join(out_dir, "report.md")
        self.markdown = open(md).read() if os.path.exists(md) else None

    def __repr__(self):
        return f"<ReportResult exit {self.exit_code} in {self.out_dir}>"


def _read_text_table(path):
    """metrics.csv has text columns: dict column -> list of str."""
    import csv
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return {h: [r[i] for r in rows[1:] if r] for i, h in enumerate(rows[0])}


def run_report(report_file, out_dir, overwrite=True, jobs=None, rerun=False, quiet=True,
               bin_dir=None):
    """Runs `report REPORT.json -o out_dir` (from the build's bin/ folder) and returns a
    ReportResult. Exit codes as the executable's (0 ok, 1 input, 3 I/O); input errors raise
    geomech.InputError with the executable's message."""
    from ._cases import input_error
    exe = os.path.join(bin_dir or BIN_DIR, "report")
    cmd = [exe, os.fspath(report_file), "-o", os.fspath(out_dir)]
    if overwrite:
        cmd.append("--overwrite")
    if quiet:
        cmd.append("-q")
    if jobs:
        cmd += ["-j", str(jobs)]
    if rerun:
        cmd.append("--rerun")
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode == 1:
        raise input_error(proc.stderr.strip().removeprefix("report: "))
    return ReportResult(os.fspath(out_dir), proc)
