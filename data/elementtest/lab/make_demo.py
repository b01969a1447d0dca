#!/usr/bin/python3
"""Makes the DEMONSTRATION lab-data set demo_case2_undrained.csv (not measured data).

It runs elementtest on case 2's undrained triaxial compression with a DIFFERENT parameter set
(lambda 0.055 instead of 0.05, M 1.05 instead of 1.0, ocr 4.0 instead of the case's value),
samples eps_a, q, p at 25 strains and adds Gaussian noise (standard deviation 2 kPa on q and
p, 2e-5 on eps_a; seed 12). The report then compares the unmodified case 2 with these points.

usage: make_demo.py BUILD_BIN_DIR     (writes next to this script)
"""
import csv
import json
import os
import subprocess
import sys
import tempfile

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.abspath(os.path.join(here, "..", "..", ".."))
material = json.loads(
    "\n".join(l for l in open(os.path.join(root, "data/materials/sand_case2.json"))
              if not l.strip().startswith("//")))
material.pop("title", None)
material["parameters"]["lambda"] = 0.055
material["parameters"]["M"] = 1.05
material["initial_state"]["ocr"] = 4.0
case = {"material": material,
        "loading": [{"path": "triaxial_undrained", "eps_a": 0.1, "outputs": 1000}],
        "integrator": {"rtol": 1e-10, "atol": 1e-12}}
with tempfile.TemporaryDirectory() as tmp:
    f = os.path.join(tmp, "case.json")
    json.dump(case, open(f, "w"))
    subprocess.run([os.path.join(sys.argv[1], "elementtest"), f, "-o", os.path.join(tmp, "out"),
                    "-q"], check=True)
    rows = list(csv.DictReader(open(os.path.join(tmp, "out", "response.csv"))))
eps = np.array([float(r["eps_a"]) for r in rows])
q = np.array([float(r["q"]) for r in rows])
p = np.array([float(r["p"]) for r in rows])
rng = np.random.default_rng(12)
targets = np.linspace(0.002, 0.1, 25)
with open(os.path.join(here, "demo_case2_undrained.csv"), "w") as out:
    out.write("eps_a,q,p\n")
    for e in targets:
        qi, pi = np.interp(e, eps, q), np.interp(e, eps, p)
        out.write("%.6g,%.6g,%.6g\n" % (e + rng.normal(0, 2e-5), qi + rng.normal(0, 2.0),
                                        pi + rng.normal(0, 2.0)))
print("wrote", os.path.join(here, "demo_case2_undrained.csv"))
