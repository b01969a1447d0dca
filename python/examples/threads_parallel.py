"""Element tests in Python threads: the C++ call releases the GIL, so two threads run two
cases at once on two cores (when the machine has two free cores: the script also prints the
machine's own 2-process speed-up on pure arithmetic at the time).

    PYTHONPATH=build/python /usr/bin/python3 python/examples/threads_parallel.py [N]
"""
import sys
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np

import geomech
from geomech import studies


def _spin(n=2_000_000):
    x = 0.0
    for _ in range(n):
        x += 1.0


def cpu_check():
    """The machine's own 2-process speed-up on pure arithmetic right now (about 2 on an idle
    2-core machine, less when other jobs run): the most 2 threads can gain."""
    import multiprocessing as mp
    times = []
    for k in (1, 2):
        t0 = time.perf_counter()
        ps = [mp.Process(target=_spin) for _ in range(k)]
        for p in ps:
            p.start()
        for p in ps:
            p.join()
        times.append(time.perf_counter() - t0)
    return 2 * times[0] / times[1]


def main(n=8):
    cases = [studies.triaxial_case(studies.sand_material(M=float(M)), eps_a=0.3, outputs=2000,
                                   rtol=1e-11) for M in np.linspace(0.9, 1.2, n)]
    t0 = time.perf_counter()
    serial = [geomech.elementtest(c, warn=False)["q"].max() for c in cases]
    t1 = time.perf_counter()
    with ThreadPoolExecutor(2) as pool:
        threaded = list(pool.map(lambda c: geomech.elementtest(c, warn=False)["q"].max(), cases))
    t2 = time.perf_counter()
    assert threaded == serial
    print(f"{n} cases: 1 thread {t1 - t0:.2f} s, 2 threads {t2 - t1:.2f} s "
          f"(speed-up {(t1 - t0) / (t2 - t1):.2f}); same results")
    print(f"the machine's 2-process speed-up on pure arithmetic just now: {cpu_check():.2f}")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 8)
