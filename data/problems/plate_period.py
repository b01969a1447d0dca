#!/usr/bin/env python3
"""Period and amplitude of an oscillating_plate run (docs/problems.md §2).

usage: plate_period.py OUT_DIR [L H E nu rho kL]
Reads OUT_DIR/history.csv (columns t, tip_y) and OUT_DIR/meta.json. The tip displacement is
u(t) = tip_y(t) - tip_y(0). Its zero crossings after t = 0 (linear interpolation between
history rows) are half periods apart; T = 2 (t_last - t_first) / (n - 1) over the n crossings.
The amplitude of each half cycle is max |u| between consecutive crossings. Thin-plate theory
(plane strain): omega^2 = E H^2 k^4 / (12 rho (1 - nu^2)), k = kL / L. Timoshenko beam
(plane strain, the reference of data/problems/README.md): bending stiffness E' I with
E' = E / (1 - nu^2), I = H^3 / 12, shear stiffness kappa G H with kappa = 5/6 and
G = E / (2 (1 + nu)), rotary inertia rho I; the clamped-free equations
  E' I psi'' + kappa G H (w' - psi) + rho I omega^2 psi = 0,
  kappa G H (w'' - psi') + rho H omega^2 w = 0,
w = psi = 0 at x = 0, psi' = 0 and w' = psi at x = L, solved for the lowest omega by
shooting (RK4, 4000 steps) and bisection: T = 0.25647 s for the plate (thin plate 0.25406 s;
Cowper's kappa = 10 (1 + nu) / (12 + 11 nu) gives 0.25642 s).
Prints JSON: status, time reached, periods completed, T, T_theory, T / T_theory - 1,
T_timoshenko, T / T_timoshenko - 1, the first and last half-cycle amplitudes, the
kinetic-energy maximum of the first and last half cycles, and, where history.csv has
strain_energy, the total energy E = kinetic_energy + strain_energy: E(0), and the largest
|E - E(0)| / E(0) over the run (energy_drift_max) and over the last period (energy_last).
"""
import csv, json, math, sys

out = sys.argv[1]
L, H, E, nu, rho, kL = (float(v) for v in (sys.argv[2:8] if len(sys.argv) > 7
                                             else (0.2, 0.02, 2e6, 0.3975, 1000, 1.875)))
k = kL / L
T_th = 2 * math.pi / math.sqrt(E * H * H * k ** 4 / (12 * rho * (1 - nu * nu)))


def timoshenko_period(L, H, E, nu, rho, kappa=5.0 / 6.0, n=4000):
    G, I, Ep = E / (2 * (1 + nu)), H ** 3 / 12, E / (1 - nu * nu)

    def shoot(om, y):
        def f(y):
            w, wp, ps, psp = y
            return [wp, psp - rho * H * om * om * w / (kappa * G * H), psp,
                    (-kappa * G * H * (wp - ps) - rho * I * om * om * ps) / (Ep * I)]
        dx = L / n
        for _ in range(n):
            k1 = f(y)
            k2 = f([a + dx / 2 * b for a, b in zip(y, k1)])
            k3 = f([a + dx / 2 * b for a, b in zip(y, k2)])
            k4 = f([a + dx * b for a, b in zip(y, k3)])
            y = [a + dx / 6 * (b + 2 * c + 2 * d + e) for a, b, c, d, e in zip(y, k1, k2, k3, k4)]
        return y

    def resid(om):  # det of the tip conditions (psi', w' - psi) of the two clamped solutions
        a, b = shoot(om, [0, 1, 0, 0]), shoot(om, [0, 0, 0, 1])
        return a[3] * (b[1] - b[2]) - b[3] * (a[1] - a[2])

    om_thin = 2 * math.pi / T_th
    lo, hi = 0.8 * om_thin, 1.0001 * om_thin  # shear and rotary inertia lower omega
    r_lo = resid(lo)
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        r = resid(mid)
        if (r > 0) == (r_lo > 0):
            lo, r_lo = mid, r
        else:
            hi = mid
    return 2 * math.pi / (0.5 * (lo + hi))


T_tim = timoshenko_period(L, H, E, nu, rho)
rows = list(csv.DictReader(open(f"{out}/history.csv")))
t = [float(r["t"]) for r in rows]
u = [float(r["tip_y"]) - float(rows[0]["tip_y"]) for r in rows]
ke = [float(r["kinetic_energy"]) for r in rows]
has_w = "strain_energy" in rows[0]
etot = [k + float(r["strain_energy"]) for k, r in zip(ke, rows)] if has_w else []
cross = []  # zero crossings of u after the start
for i in range(1, len(t) - 1):
    if u[i] != 0 and u[i + 1] != 0 and (u[i] > 0) != (u[i + 1] > 0):
        cross.append(t[i] + (t[i + 1] - t[i]) * u[i] / (u[i] - u[i + 1]))
    elif u[i + 1] == 0 and i + 2 < len(t) and (u[i] > 0) != (u[i + 2] > 0):
        cross.append(t[i + 1])
amps, kes = [], []
edges = [0.0] + cross
for a, b in zip(edges[:-1], edges[1:]):
    sel = [i for i in range(len(t)) if a <= t[i] <= b]
    amps.append(max(abs(u[i]) for i in sel))
    kes.append(max(ke[i] for i in sel))
res = {"status": json.load(open(f"{out}/meta.json"))["status"], "t_reached": t[-1],
       "T_theory": T_th, "T_timoshenko": T_tim, "zero_crossings": len(cross)}
if has_w:
    e0 = etot[0]
    res.update({"energy_0": e0, "energy_drift_max": max(abs(e - e0) for e in etot) / e0})
if len(cross) >= 2:
    T = 2 * (cross[-1] - cross[0]) / (len(cross) - 1)
    if has_w:
        last = [e for ti, e in zip(t, etot) if ti >= t[-1] - T]
        res["energy_last"] = [min(last) / etot[0] - 1, max(last) / etot[0] - 1]
    res.update({"periods": cross[-1] / T, "T": T, "T/T_theory-1": T / T_th - 1,
                "T/T_timoshenko-1": T / T_tim - 1,
                "amplitude_first": amps[0], "amplitude_last": amps[-1],
                "amplitude_last/first": amps[-1] / amps[0],
                "ke_max_first": kes[0], "ke_max_last": kes[-1]})
print(json.dumps(res, indent=1))
