#!/usr/bin/env python3
"""Errors of a gravity_column run against the closed form (docs/problems.md §1).

usage: column_errors.py OUT_DIR [H rho g G nu]
Reads OUT_DIR/final_particles.csv and OUT_DIR/history.csv and prints, as fractions of
rho g H (stresses) and of max |u_y| (displacement), the largest error over all particles,
over the top row, and over the wall-adjacent columns, plus the base reaction / weight.
"""
import csv, json, math, sys

out = sys.argv[1]
H, rho, g, G, nu = (float(v) for v in (sys.argv[2:7] if len(sys.argv) > 6 else (1.0, 2000, 9.81, 7.5e6, 0.3)))
M = 2 * G * (1 - nu) / (1 - 2 * nu)
rows = list(csv.DictReader(open(f"{out}/final_particles.csv")))
X = [float(r["X"]) for r in rows]
Y = [float(r["Y"]) for r in rows]
xmin, xmax, ymax = min(X), max(X), max(Y)
s = rho * g * H
umax = rho * g * H * H / (2 * M)
res = {"all": [0, 0, 0], "top_row": [0, 0, 0], "wall_columns": [0, 0, 0], "interior": [0, 0, 0]}
for r, Xa, Ya in zip(rows, X, Y):
    syy = -rho * g * (H - Ya)
    sxx = nu / (1 - nu) * syy
    uy = -(rho * g / M) * (H * Ya - Ya * Ya / 2)
    e = [abs(float(r["sig_yy"]) - syy) / s, abs(float(r["sig_xx"]) - sxx) / s,
         abs(float(r["y"]) - Ya - uy) / umax]
    groups = ["all"]
    if abs(Ya - ymax) < 1e-9: groups.append("top_row")
    if abs(Xa - xmin) < 1e-9 or abs(Xa - xmax) < 1e-9: groups.append("wall_columns")
    if len(groups) == 1: groups.append("interior")
    for k in groups:
        res[k] = [max(a, b) for a, b in zip(res[k], e)]
hist = list(csv.DictReader(open(f"{out}/history.csv")))
last = hist[-1]
weight = sum(1 for _ in rows) and None
meta = json.load(open(f"{out}/meta.json"))
W = meta["particles"]["body_mass"] * g
fy = sum(float(last[k]) for k in last if k.endswith("_fy"))
print(json.dumps({"status": meta["status"], "t": float(last["t"]),
                  "max_speed": float(last["max_speed"]),
                  "errors (sig_yy/rho g H, sig_xx/rho g H, u_y/max u_y)": res,
                  "reaction_sum_fy / weight - 1": -fy / W - 1}, indent=1))
