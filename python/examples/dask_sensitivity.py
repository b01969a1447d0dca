"""Sensitivity study on Dask: peak deviator stress of undrained triaxial compression of the
loose sand (data/materials/sand_case1.json) against a, b_r and m_b, one at a time.

    PYTHONPATH=build/python /usr/bin/python3 python/examples/dask_sensitivity.py
        [--scheduler tcp://HOST:8786] [--workers 1 2] [--points 8]

Without --scheduler the study runs on an embedded LocalCluster, once per worker count given,
and on a plain loop for comparison; it prints the wall times (cluster start excluded and
included) and checks that every run returns the same numbers as the loop. With --scheduler it
runs once on that cluster (see python/README.md for `dask scheduler` / `dask worker`).
"""
import argparse
import time

import numpy as np

from geomech import studies
from geomech.study import local_cluster, run_serial, run_study

BASE = {"a": 2.2, "b_r": 3.5, "m_b": 0.7}
RANGES = {"a": (0.5, 5.0), "b_r": (0.5, 10.0), "m_b": (0.3, 0.95)}


def study_points(n):
    pts = []
    for name, (lo, hi) in RANGES.items():
        for v in np.linspace(lo, hi, n):
            pts.append({name: float(v)})
    return pts


def table(points, results):
    lines = [f"{'param':>6} {'value':>8} {'q_peak':>10} {'p_at_peak':>10} {'eps_a_peak':>10}"]
    for p, r in zip(points, results):
        (k, v), = p.items()
        lines.append(f"{k:>6} {v:8.3f} {r['q_peak']:10.3f} {r['p_at_peak']:10.3f} "
                     f"{r['eps_a_at_peak']:10.4f}")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description="peak q against a, b_r, m_b on Dask")
    ap.add_argument("--scheduler", help="address of a running dask scheduler")
    ap.add_argument("--workers", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--points", type=int, default=8, help="values per parameter")
    a = ap.parse_args()
    points = study_points(a.points)
    print(f"{len(points)} element tests (undrained triaxial to eps_a = 0.1, 100 rows)")
    if a.scheduler:
        t0 = time.perf_counter()
        res = run_study(studies.peak_q, points, scheduler=a.scheduler)
        print(f"cluster {a.scheduler}: {time.perf_counter() - t0:.2f} s")
        print(table(points, res))
        return
    from dask.distributed import Client
    t0 = time.perf_counter()
    ref = run_serial(studies.peak_q, points)
    print(f"serial loop in this process: {time.perf_counter() - t0:.2f} s")
    for n in a.workers:
        t0 = time.perf_counter()
        with local_cluster(n_workers=n) as cluster, Client(cluster) as client:
            t1 = time.perf_counter()
            # warm-up: import geomech on every worker (not timed)
            client.run(lambda: __import__("geomech") and None)
            t2 = time.perf_counter()
            res = run_study(studies.peak_q, points, client=client)
            t3 = time.perf_counter()
        assert res == ref, "the Dask study differs from the serial loop"
        print(f"LocalCluster {n} worker(s): study {t3 - t2:.2f} s "
              f"(cluster start {t1 - t0:.2f} s, worker imports {t2 - t1:.2f} s); "
              f"results identical to the loop")
    t0 = time.perf_counter()
    again = run_serial(studies.peak_q, points)
    print(f"serial loop again: {time.perf_counter() - t0:.2f} s")
    assert again == ref
    print(table(points, ref))


if __name__ == "__main__":
    main()
