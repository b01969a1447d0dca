"""Cost of calling the element test from Python against the C++ run, for the SYS case of
500 rows (data/elementtest/case1.json, loose sand, simple shear to gamma = 0.5).

    PYTHONPATH=build/python /usr/bin/python3 python/examples/overhead.py [--repeats 15]

Per repeat (interleaved, the minimum over the repeats is reported):
  cpp      the C++ work the executable does before writing files: read the case and integrate
           it (timing read_s + run_s measured inside the C++ call);
  python   the wall time of geomech.elementtest(...) seen from Python: JSON text of the dict,
           the same C++ work, meta.json content, the response table as numpy arrays, dicts;
  exe      the elementtest executable as a subprocess (process start, writing the files).
overhead = python / cpp - 1.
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
    print(f"{len(r)} rows, {len(r.response)} columns, {a.repeats} repeats (minimum of each)")
    for kind, v in rows.items():
        py = min(x[0] for x in v)
        cpp = min(x[1] for x in v)
        conv = min(x[2]["post_s"] + x[2]["convert_s"] for x in v)
        print(f"{kind:>5} case: python {py * 1e3:8.2f} ms, C++ read+run {cpp * 1e3:8.2f} ms, "
              f"overhead {100 * (py / cpp - 1):5.1f} % (meta + table + conversion "
              f"{conv * 1e3:.2f} ms)")
    print(f"executable as a subprocess: {min(exe_t) * 1e3:.2f} ms")


if __name__ == "__main__":
    main()
