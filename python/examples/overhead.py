"""Cost of calling the element test from Python against the C++ run, for the SYS case of
500 rows (data/elementtest/case1.json, loose sand, simple shear to gamma = 0.5).

    PYTHONPATH=build/python /usr/bin/python3 python/examples/overhead.py [--repeats 15]

Per repeat (interleaved):
  cpp      read the case and integrate it (timing read_s + run_s, measured inside the C++
           call): the executable's work without building meta.json and writing files;
  python   the wall time of geomech.elementtest(...) seen from Python: JSON text of the dict,
           the same C++ work, the response table as numpy arrays, the result object (meta.json
           is built when first read: r.meta, about 0.1 ms more);
  exe      the elementtest executable as a subprocess (process start, writing the files).
extra = python - cpp of the same call; overhead = extra / cpp, from the minima over the repeats
(the intrinsic cost; on a loaded machine a call can be descheduled anywhere) and the medians.
"""
import argparse
import os
import subprocess
import tempfile
import time

import geomech


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=15)
    a = ap.parse_args()
    file = geomech.data_path("elementtest", "case1.json")
    case = geomech.load_case(file)
    exe = os.path.join(geomech.BIN_DIR, "elementtest")
    out = tempfile.mkdtemp(prefix="geomech_overhead_")
    rows = {"dict": [], "file": []}
    exe_t = []
    for _ in range(a.repeats):
        for kind, src in (("dict", case), ("file", file)):
            t0 = time.perf_counter()
            r = geomech.elementtest(src)
            t = time.perf_counter() - t0
            rows[kind].append((t, r.timing["read_s"] + r.timing["run_s"], r.timing))
        t0 = time.perf_counter()
        subprocess.run([exe, file, "-o", out, "--overwrite", "-q"], check=True)
        exe_t.append(time.perf_counter() - t0)
    print(f"{len(r)} rows, {len(r.response)} columns, {a.repeats} repeats")
    for kind, v in rows.items():
        extra = sorted(x[0] - x[1] for x in v)  # per call: python wall - C++ read+run [s]
        cpp = sorted(x[1] for x in v)
        conv = min(x[2]["post_s"] + x[2]["convert_s"] for x in v)
        med = len(v) // 2
        print(f"{kind:>5} case: C++ read+run min {cpp[0] * 1e3:.2f} ms, median "
              f"{cpp[med] * 1e3:.2f} ms; Python's extra per call min {extra[0] * 1e3:.3f} ms, "
              f"median {extra[med] * 1e3:.3f} ms -> overhead {100 * extra[0] / cpp[0]:.1f} % "
              f"(minima), {100 * extra[med] / cpp[med]:.1f} % (medians); of it table + "
              f"conversion in C++ {conv * 1e3:.3f} ms")
    print(f"executable as a subprocess: {min(exe_t) * 1e3:.2f} ms")


if __name__ == "__main__":
    main()
