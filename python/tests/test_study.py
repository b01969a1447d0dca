"""A Dask LocalCluster study gives the same numbers as the serial loop."""
import pytest

from geomech import studies
from geomech.study import run_serial, run_study

pytest.importorskip("dask.distributed")


def test_local_cluster_study_equals_serial_loop():
    points = [{"a": a, "b_r": b} for a in (1.5, 2.2) for b in (2.0, 3.5)]
    serial = run_serial(studies.peak_q, points)
    dist = run_study(studies.peak_q, points, n_workers=2, batch=1)
    assert dist == serial  # the same doubles, in the same order
    assert all(r["status"] == "completed" for r in serial)
    assert len({r["q_peak"] for r in serial}) == 4  # the parameters matter
