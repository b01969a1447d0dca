"""Shared fixtures of the geomech tests (run by ctest: python_<file>)."""
import os
import subprocess

import pytest

import geomech


@pytest.fixture(scope="session")
def bin_dir():
    return geomech.BIN_DIR


def run_executable(bin_dir, case_file, out_dir):
    """Runs <bin>/elementtest CASE -o OUT -q and returns the CompletedProcess."""
    return subprocess.run([os.path.join(bin_dir, "elementtest"), os.fspath(case_file), "-o",
                           os.fspath(out_dir), "--overwrite", "-q"],
                          capture_output=True, text=True)
