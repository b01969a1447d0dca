"""Element tests in Python threads: the C++ call releases the GIL, so two threads run two
cases at once on two cores.

    PYTHONPATH=build/python /usr/bin/python3 python/examples/threads_parallel.py [N]
"""
import sys
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np

import geomech
from geomech import studies


def main(n=8):
    cases = [studies.triaxial_case(studies.sand_material(M=float(M)), outputs=200)
             for M in np.linspace(0.9, 1.2, n)]
    t0 = time.perf_counter()
    serial = [geomech.elementtest(c, warn=False)["q"].max() for c in cases]
    t1 = time.perf_counter()
    with ThreadPoolExecutor(2) as pool:
        threaded = list(pool.map(lambda c: geomech.elementtest(c, warn=False)["q"].max(), cases))
    t2 = time.perf_counter()
    assert threaded == serial
    print(f"{n} cases: 1 thread {t1 - t0:.2f} s, 2 threads {t2 - t1:.2f} s "
          f"(speed-up {(t1 - t0) / (t2 - t1):.2f}); same results")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 8)
