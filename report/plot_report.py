#!/usr/bin/env python3
"""Draws the figures of an accuracy report from the plot plan written by `report`.

usage: plot_report.py PLOT_PLAN.json

The plan (plot_plan.json, written by report/figures.cpp) lists each figure: its kind, the
output PNG and the CSV files to draw (paths relative to the plan's folder). Figures are
readable in black and white: theory as lines (solid / dashed), runs as markers of different
shapes, the F11 maps with a luminance-monotonic colour map. Every figure is drawn even when
another one fails; the exit code is 1 when any failed.
"""
import csv
import json
import math
import os
import sys
import textwrap
import traceback

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker as ticker  # noqa: E402
import numpy as np  # noqa: E402

GAMMA_LABEL = "shear strain γ (-)"
COLOURS = ["#1f4e99", "#b2182b", "#1b7837", "#762a83", "#e08214", "#35978f", "#555555"]


def read_csv(path):
    """CSV with a header row -> dict of numpy arrays (non-numbers become NaN)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        return {}
    names = [n.strip() for n in rows[0]]
    data = {n: [] for n in names}
    for r in rows[1:]:
        if len(r) != len(names):
            continue
        for n, v in zip(names, r):
            try:
                data[n].append(float(v))
            except ValueError:
                data[n].append(math.nan)
    return {n: np.asarray(v, dtype=float) for n, v in data.items()}


def markevery(gamma, n=22):
    return max(1, int(len(gamma) / n)) if len(gamma) else 1


def series_style(k, marker):
    return dict(linestyle="none", marker=marker, markersize=5, markerfacecolor="none",
                markeredgewidth=1.1, color=COLOURS[k % len(COLOURS)])


def finish(fig, path, dpi, title):
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    print("wrote", path)


def shear_curves(fig_spec, dpi):
    quantities = list(fig_spec["quantities"])
    gmax = fig_spec.get("gamma_max", 2.5)
    zoom = fig_spec.get("zoom_gamma") or 0.0
    panels = [(q, gmax) for q in quantities]
    if zoom > 0:  # the first quantity again, over gamma <= zoom, every station marked
        panels.append((quantities[0], zoom))
    fig, axes = plt.subplots(1, len(panels), figsize=(5.2 * len(panels), 4.2), squeeze=False)
    for ax, (q, gmax) in zip(axes[0], panels):
        col = q["column"]
        is_zoom = gmax < fig_spec.get("gamma_max", 2.5)
        for line in fig_spec["lines"]:
            d = read_csv(line["csv"])
            if col not in d:
                continue
            mask = d["gamma"] <= gmax + 1e-9
            if line.get("style") == "thin":
                ax.plot(d["gamma"][mask], d[col][mask], color="0.35", lw=0.9, ls="--", label=line["label"])
            else:
                ax.plot(d["gamma"][mask], d[col][mask], color="black", lw=1.8, label=line["label"])
        for k, s in enumerate(fig_spec["series"]):
            if not s.get("csv"):
                ax.plot([], [], label=s["label"], **series_style(k, s["marker"]))
                continue
            d = read_csv(s["csv"])
            if col not in d:
                continue
            mask = d["gamma"] <= gmax + 1e-9
            g, v = d["gamma"][mask], d[col][mask]
            me = 1 if is_zoom else (k % 3, markevery(g))
            ax.plot(g, v, markevery=me, label=s["label"], **series_style(k, s["marker"]))
        ax.set_xlim(0, gmax)
        if is_zoom:
            ax.set_title("zoom: γ ≤ %g" % gmax, fontsize=9)
            ys = []
            for line in fig_spec["lines"]:
                d = read_csv(line["csv"])
                if col in d:
                    ys.extend(d[col][d["gamma"] <= gmax + 1e-9])
            if ys:
                lo, hi = np.nanmin(ys), np.nanmax(ys)
                pad = 0.25 * (hi - lo if hi > lo else 1.0)
                ax.set_ylim(lo - pad, hi + pad)
        ax.set_xlabel(GAMMA_LABEL)
        ax.set_ylabel(q["label"])
        ax.grid(True, lw=0.3, color="0.8")
        ax.legend(fontsize=8)
    return fig


def f11_maps(fig_spec, dpi):
    rows = fig_spec["rows"]
    gammas = fig_spec["gammas"]
    vmin, vmax = fig_spec["vmin"], fig_spec["vmax"]
    # Columns as wide as the sheared specimen (width 1 + gamma for a unit square), so that every
    # panel keeps the true aspect ratio at the same height.
    ratios = [1.2 + g for g in gammas]
    fig, axes = plt.subplots(len(rows), len(gammas), figsize=(1.55 * sum(ratios) + 1.4, 2.0 * len(rows) + 0.8),
                             squeeze=False, constrained_layout=True,
                             gridspec_kw={"width_ratios": ratios})
    mappable = None
    for i, row in enumerate(rows):
        for j, panel in enumerate(row["panels"]):
            ax = axes[i][j]
            ax.set_title("%s, γ = %g" % (row["label"], panel["gamma"]), fontsize=9)
            if not panel.get("csv"):
                ax.text(0.5, 0.5, textwrap.fill(panel.get("note") or "no snapshot", 26), ha="center",
                        va="center", fontsize=8, transform=ax.transAxes)
                ax.set_axis_off()
                continue
            d = read_csv(panel["csv"])
            free = d["free"] > 0.5
            ax.scatter(d["x"][~free], d["y"][~free], s=5, c="0.75", marker="s", linewidths=0)
            mappable = ax.scatter(d["x"][free], d["y"][free], s=11, c=d["F11"][free], cmap="cividis",
                                  vmin=vmin, vmax=vmax, marker="o", linewidths=0)
            ax.set_aspect("equal")
            ax.set_xlabel("x (m)", fontsize=8)
            ax.set_ylabel("y (m)", fontsize=8)
            ax.tick_params(labelsize=7)
    if mappable is not None:
        cb = fig.colorbar(mappable, ax=axes.ravel().tolist(), shrink=0.85, extend="both")
        cb.set_label("F11 (-) (exact 1)")
        if fig_spec.get("title"):
            fig.suptitle(fig_spec["title"])
        fig.savefig(fig_spec["file"], dpi=dpi)
        plt.close(fig)
        print("wrote", fig_spec["file"])
        return None
    return fig


def sys_panels(fig_spec, dpi):
    rows = fig_spec["rows"]
    unit = fig_spec.get("stress_unit", "kPa")
    gmax = fig_spec.get("gamma_max", 2.5)
    fig, axes = plt.subplots(len(rows), 5, figsize=(19, 3.5 * len(rows)), squeeze=False)
    titles = ["(a) τ_xy and q", "(b) stress path", "(c) overconsolidation", "(d) structure",
              "(e) anisotropy"]
    for i, row in enumerate(rows):
        ax = axes[i]
        ref = read_csv(row["reference"]["csv"]) if row.get("reference") else None
        ref_label = row["reference"]["label"] if row.get("reference") else None
        if ref is not None:
            m = ref["gamma"] <= gmax + 1e-9
            ax[0].plot(ref["gamma"][m], ref["q"][m], color="black", lw=1.6, label=ref_label + ": q")
            ax[0].plot(ref["gamma"][m], ref["sig_xy"][m], color="black", lw=1.2, ls="--",
                       label=ref_label + ": τ_xy")
            ax[1].plot(ref["p"][m], ref["q"][m], color="black", lw=1.6, label=ref_label)
            for a, col in zip(ax[2:], ["ocr", "structure", "zeta"]):
                if col in ref:
                    a.plot(ref["gamma"][m], ref[col][m], color="black", lw=1.6, label=ref_label)
        for k, s in enumerate(row["series"]):
            st = series_style(k, s["marker"])
            if not s.get("csv"):
                ax[0].plot([], [], label=s["label"], **st)
                continue
            d = read_csv(s["csv"])
            m = d["gamma"] <= gmax + 1e-9
            g = d["gamma"][m]
            me = (k % 3, markevery(g))
            ax[0].plot(g, d["q"][m], markevery=me, label=s["label"] + ": q", **st)
            st_filled = dict(st)
            st_filled["markerfacecolor"] = st["color"]
            st_filled["markersize"] = 3.5
            ax[0].plot(g, d["sig_xy"][m], markevery=me, label=s["label"] + ": τ_xy", **st_filled)
            ax[1].plot(d["p"][m], d["q"][m], markevery=me, label=s["label"], **st)
            for a, col in zip(ax[2:], ["ocr", "structure", "zeta"]):
                if col in d:
                    a.plot(g, d[col][m], markevery=me, label=s["label"], **st)
        ax[0].set_ylabel("τ_xy, q (%s)" % unit)
        ax[1].set_xlabel("mean effective stress p' (%s)" % unit)
        ax[1].set_ylabel("deviator stress q (%s)" % unit)
        ax[2].set_ylabel("overconsolidation ratio 1/R (-)")
        ax[3].set_ylabel("degree of structure 1/R* (-)")
        ax[4].set_ylabel("anisotropy ζ (-)")
        for j, a in enumerate(ax):
            if j != 1:
                a.set_xlabel(GAMMA_LABEL)
                a.set_xlim(0, gmax)
            a.set_title("%s — %s" % (row["label"], titles[j]), fontsize=9)
            a.grid(True, lw=0.3, color="0.8")
        ax[3].set_yscale("log")
        ax[3].yaxis.set_major_formatter(ticker.ScalarFormatter())
        ax[3].yaxis.set_minor_formatter(ticker.NullFormatter())
        ax[0].legend(fontsize=6.5)
        ax[1].legend(fontsize=7)
    return fig


def loading_rate_study(fig_spec):
    """gamma reached (breakdown or completion) and first departure of tau against Pi."""
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for k, s in enumerate(fig_spec["series"]):
        x = np.asarray(s["x"], dtype=float)
        g = np.asarray([v if v is not None else np.nan for v in s["reached"]], dtype=float)
        dep = np.asarray([v if v is not None else np.nan for v in s["departure"]], dtype=float)
        done = np.asarray(s["completed"], dtype=bool)
        colour = COLOURS[k % len(COLOURS)]
        ax.plot(x, g, color=colour, lw=1.0, ls=["-", "--", ":", "-."][k % 4])
        ax.plot(x[done], g[done], ls="none", marker=s["marker"], color=colour, markersize=6,
                label=s["label"] if done.any() else None)
        ax.plot(x[~done], g[~done], ls="none", marker=s["marker"], color=colour,
                markerfacecolor="white", markersize=6,
                label=None if done.any() else s["label"])
        ax.plot(x, dep, color=colour, lw=0.6, ls=":", marker="_", markersize=7)
    ax.set_xscale("log")
    ax.set_xlabel(fig_spec["xlabel"])
    ax.set_ylabel("γ reached (markers), first τ departure (dotted, −) (-)")
    ax.grid(True, which="both", lw=0.3, color="0.85")
    ax.legend(fontsize=7)
    return fig


def study(fig_spec, dpi):
    if fig_spec["study_kind"] == "loading_rate":
        return loading_rate_study(fig_spec)
    quantities = fig_spec["quantities"]
    resolution = fig_spec["study_kind"] == "resolution"
    fig, axes = plt.subplots(1, len(quantities), figsize=(5.0 * len(quantities), 4.0), squeeze=False)
    for qi, (ax, q) in enumerate(zip(axes[0], quantities)):
        for k, s in enumerate(fig_spec["series"]):
            x = np.asarray(s["x"], dtype=float)
            y = np.asarray([e[qi] if e[qi] is not None else np.nan for e in s["errors"]], dtype=float)
            complete = np.asarray([c[qi] for c in s["complete"]], dtype=bool)
            order = s["order"][qi] if s["order"] else None
            label = s["label"]
            if resolution and order is not None:
                label += " (order %.2f)" % order
            colour = COLOURS[k % len(COLOURS)]
            ax.plot(x, y, color=colour, lw=0.9, ls=["-", "--", ":", "-."][k % 4])
            if complete.any():
                ax.plot(x[complete], y[complete], ls="none", marker=s["marker"], color=colour,
                        markerfacecolor=colour, markersize=6, label=label)
            if (~complete).any():
                ax.plot(x[~complete], y[~complete], ls="none", marker=s["marker"], color=colour,
                        markerfacecolor="white", markersize=6, label=s["label"] + " (stopped early)")
                reached = s.get("reached") or [None] * len(x)
                for xi, yi, ci, gi in zip(x, y, complete, reached):
                    if not ci and gi is not None and np.isfinite(yi):
                        ax.annotate("γ %.2g" % gi, (xi, yi), textcoords="offset points", xytext=(4, 3),
                                    fontsize=6.5, color=colour)
        if resolution:
            ax.set_xscale("log")
        elif all(float(v).is_integer() for s in fig_spec["series"] for v in s["x"]):
            ax.xaxis.set_major_locator(ticker.MaxNLocator(integer=True))
        ax.set_yscale("log")
        ax.set_xlabel(fig_spec["xlabel"])
        names = fig_spec.get("quantity_labels") or quantities
        ax.set_ylabel("relative error of %s, γ ≤ %g (-)" % (names[qi], fig_spec["gamma"]))
        ax.grid(True, which="both", lw=0.3, color="0.85")
        ax.legend(fontsize=8)
    return fig


def liquefaction_curves(fig_spec, dpi):
    """CSR against cycles to the criterion, one curve per series; one panel per test type."""
    tests = []
    for s in fig_spec["series"]:
        for t in s["test"]:
            if t and t not in tests:
                tests.append(t)
    fig, axes = plt.subplots(1, max(1, len(tests)), figsize=(5.5 * max(1, len(tests)), 4.2),
                             squeeze=False)
    names = {"triaxial": "cyclic triaxial (DA ε_a)", "simple_shear": "cyclic simple shear (DA γ)"}
    for ax, test in zip(axes[0], tests):
        for k, s in enumerate(fig_spec["series"]):
            colour = COLOURS[k % len(COLOURS)]
            pts = [(n, c, r) for n, c, r, t in zip(s["n"], s["csr"], s["reached"], s["test"])
                   if t == test]
            reached = sorted((n, c) for n, c, r in pts if r)
            missed = [(n, c) for n, c, r in pts if not r]
            if reached:
                ax.plot([p[0] for p in reached], [p[1] for p in reached], color=colour,
                        marker=s["marker"], markerfacecolor=colour, label=s["label"])
            if missed:
                ax.plot([p[0] for p in missed], [p[1] for p in missed], ls="none",
                        marker=s["marker"], color=colour, markerfacecolor="white",
                        label=s["label"] + " (not reached)")
        ax.set_xscale("log")
        ax.set_xlabel("number of cycles N (-)")
        ax.set_ylabel("cyclic stress ratio CSR (-)")
        ax.set_title(names.get(test, test), fontsize=9)
        ax.grid(True, which="both", lw=0.3, color="0.85")
        ax.legend(fontsize=7)
    return fig


def cyclic_loops(fig_spec, dpi):
    series = fig_spec["series"]
    fig, axes = plt.subplots(len(series), 2, figsize=(10, 3.6 * len(series)), squeeze=False)
    for i, s in enumerate(series):
        ax = axes[i]
        if not s.get("csv"):
            ax[0].set_title(s["label"] + ": no output", fontsize=9)
            continue
        d = read_csv(s["csv"])
        m = d["stage"] >= 0
        if s.get("shear"):
            y, ylabel = d["sig_xy"], "shear stress τ_xy (kPa)"
            x, xlabel = d["gamma"], GAMMA_LABEL
        else:
            # signed deviator q_s = (sig_xx + sig_zz)/2 - sig_yy (compression positive)
            y, ylabel = 0.5 * (d["sig_xx"] + d["sig_zz"]) - d["sig_yy"], "deviator q (kPa)"
            x, xlabel = d["eps_a"], "axial strain ε_a (-)"
        ax[0].plot(d["p"][m], y[m], color="black", lw=0.7)
        ax[0].set_xlabel("mean effective stress p' (kPa)")
        ax[0].set_ylabel(ylabel)
        ax[0].set_title(s["label"] + " — (a) effective stress path", fontsize=9)
        ax[1].plot(x[m], y[m], color="black", lw=0.7)
        ax[1].set_xlabel(xlabel)
        ax[1].set_ylabel(ylabel)
        ax[1].set_title(s["label"] + " — (b) stress-strain loops", fontsize=9)
        for a in ax:
            a.grid(True, lw=0.3, color="0.85")
    return fig


def lab_overlay(fig_spec, dpi):
    series = [s for s in fig_spec["series"] if s.get("lab_data")]
    panels = []
    for s in series:
        lab = read_csv(s["lab_data"])
        names = list(lab.keys())
        for q in names[1:]:
            panels.append((s, lab, names[0], q))
    fig, axes = plt.subplots(1, max(1, len(panels)), figsize=(5.0 * max(1, len(panels)), 4.0),
                             squeeze=False)
    for ax, (s, lab, xname, q) in zip(axes[0], panels):
        d = read_csv(s["csv"])
        m = (d["stage"] == s["stage"]) | (np.arange(len(d["stage"])) == 0)
        ax.plot(d[xname][m], d[q][m], color="black", lw=1.3, label=s["label"])
        ax.plot(lab[xname], lab[q], ls="none", marker="o", markerfacecolor="none",
                color=COLOURS[1], label=os.path.basename(s["lab_data"]))
        ax.set_xlabel(xname)
        ax.set_ylabel(q)
        ax.grid(True, lw=0.3, color="0.85")
        ax.legend(fontsize=7)
    return fig


# --- boundary-value benchmarks (report/benchmarks.cpp) -----------------------------------

def bench_strip_footing(fig_spec, dpi):
    """q/s_u against settlement/B per run, one panel per series, the Prandtl line dashed."""
    series = fig_spec["series"]
    fig, axes = plt.subplots(1, len(series), figsize=(5.2 * len(series), 4.0), squeeze=False)
    ref = fig_spec["params"]["reference"]
    w0, w1 = fig_spec["params"]["window"]
    for ax, s in zip(axes[0], series):
        for k, c in enumerate(s["curves"]):
            d = read_csv(c["csv"])
            ax.plot(d["t"] * c["scale_t"], np.abs(d[c["column"]]) * c["scale_f"],
                    color=COLOURS[k % len(COLOURS)], lw=1.0, label=c["label"])
        ax.axhline(ref, color="black", ls="--", lw=1.0, label="Prandtl 2 + π")
        ax.axvspan(w0, w1, color="0.92", zorder=0)
        ax.set_xlabel("settlement / B (-)")
        ax.set_ylabel("q / s_u (-)")
        ax.set_title(s["label"], fontsize=9)
        ax.set_ylim(0, 1.3 * ref)
        ax.grid(True, lw=0.3, color="0.85")
        ax.legend(fontsize=7, loc="lower right")
    return fig


def bench_gravity_column(fig_spec, dpi):
    """Errors against the closed form at every particle, against depth: sigma_yy and sigma_xx
    as % of rho g H, u_y as % of max |u_y| (problems.md §1; the measures of benchmarks.cpp).
    The values themselves lie on the closed form to the width of a line, so the errors are what
    a reader can compare; dashed: the aims."""
    runs = [c for s in fig_spec["series"] for c in s["profiles"]]
    fig, axes = plt.subplots(1, 3, figsize=(12, 4.4), squeeze=False, sharey=True)
    markers = "osd^v<>"
    p = fig_spec.get("params", {})
    for k, c in enumerate(runs):
        d = read_csv(c["csv"])
        y = d["Y"] - c["y0"]
        H, rg = c["H"], c["rho_g"]
        depth = H - y
        s_yy = -rg * (H - y)
        u_y = -(rg / c["M"]) * (H * y - 0.5 * y * y)
        u_scale = rg * H * H / (2.0 * c["M"])
        err = [100 * (d["sig_yy"] - s_yy) / (rg * H),
               100 * (d["sig_xx"] - c["k0"] * s_yy) / (rg * H),
               100 * ((d["y"] - d["Y"]) - u_y) / u_scale]
        for ax, e in zip(axes[0], err):
            ax.plot(e, depth, **series_style(k, markers[k % len(markers)]), label=c["label"])
    names = ["σ_yy error (% of ρgH)", "σ_xx error (% of ρgH)", "u_y error (% of max |u_y|)"]
    aims = [p.get("aim_sig_yy"), p.get("aim_sig_xx"), p.get("aim_u_y")]
    for ax, name, aim in zip(axes[0], names, aims):
        ax.set_xlabel(name)
        ax.axvline(0.0, color="black", lw=0.8)
        if aim:
            for sgn in (-1, 1):
                ax.axvline(100 * sgn * aim, color="0.4", lw=0.8, ls="--")
        ax.grid(True, lw=0.3, color="0.85")
    axes[0][0].set_ylabel("depth H − Y (m)")
    axes[0][0].invert_yaxis()
    axes[0][0].legend(fontsize=7)
    return fig


def bench_oscillating_plate(fig_spec, dpi):
    """Tip deflection against time, one panel per series, with the theory's sine.

    The theory curve is u(t) = (u'(0) / omega) sin(omega t), omega = 2 pi / T_theory: the
    plate starts straight with the first mode's velocity, so the mode's exact tip motion is a
    sine from zero whose amplitude is the initial tip speed over omega; u'(0) is the run's
    own, from its first two history rows (relative error ~ (omega dt_row)^2 / 6)."""
    series = fig_spec["series"]
    fig, axes = plt.subplots(len(series), 1, figsize=(8, 2.8 * len(series)), squeeze=False)
    for ax, s in zip(axes[:, 0], series):
        for k, c in enumerate(s["curves"]):
            d = read_csv(c["csv"])
            t = d["t"]
            u = (d[c["column"]] - d[c["column"]][0]) * 1e3
            ax.plot(t, u, color=COLOURS[k % len(COLOURS)], lw=1.0, label=c["label"])
            T = c["period_theory"]
            if T and len(t) >= 2 and t[1] > t[0]:
                omega = 2.0 * np.pi / T
                amp = (u[1] - u[0]) / (t[1] - t[0]) / omega
                ts = np.linspace(t[0], np.nanmax(t), 2000)
                ax.plot(ts, amp * np.sin(omega * (ts - t[0])), color="black", ls="--", lw=0.8,
                        label="theory, T = %.4g s" % T if k == 0 else None)
        ax.set_xlabel("time t (s)")
        ax.set_ylabel("tip deflection (mm)")
        ax.set_title(s["label"], fontsize=9)
        ax.grid(True, lw=0.3, color="0.85")
        ax.legend(fontsize=7, loc="upper right")
    return fig


def deposit_colour(d):
    """Accumulated plastic strain where the model has one, else |displacement| [m]."""
    if "eps_p" in d and np.nanmax(np.abs(d["eps_p"])) > 0:
        return d["eps_p"], "accumulated plastic strain ε_p (-)"
    return np.hypot(d["x"] - d["X"], d["y"] - d["Y"]) * 1e3, "displacement |x − X| (mm)"


def bench_column(fig_spec, dpi):
    """Final deposits over the experiment's surface and failure line: one panel per run,
    stacked at a true aspect ratio (equal x and y scales, the same extent in every panel),
    particles coloured by accumulated plastic strain (or displacement), with a zoom on the
    toe (the farthest particle on the floor)."""
    from mpl_toolkits.axes_grid1.inset_locator import inset_axes  # noqa: E402

    runs = [(s, c) for s in fig_spec["series"] for c in s["deposits"]]
    if not runs:  # every run broke down: no final deposit to draw (the table says so)
        print("not drawn:", fig_spec["file"], "(no run with a final deposit)", file=sys.stderr)
        return None
    exp = None
    for s in fig_spec["series"]:
        exp = s.get("experiment") or exp
    data = [read_csv(c["csv"]) for _, c in runs]
    xs = [np.nanmax(d["x"]) for d in data if len(d.get("x", []))]
    ys = [np.nanmax(d["y"]) for d in data if len(d.get("y", []))]
    e = read_csv(exp["surface"]) if exp else None
    f = read_csv(exp["failure_line"]) if exp else None
    if e:
        xs.append(np.nanmax(e["x_m"]))
        ys.append(np.nanmax(e["h_m"]))
    x1 = 1.05 * max(xs) if xs else 1.0
    y1 = 1.15 * max(ys) if ys else 1.0
    width = 11.0
    panel_h = max(1.6, width * 0.8 * y1 / x1 + 0.7)
    fig, axes = plt.subplots(len(runs), 1, figsize=(width, panel_h * len(runs)),
                             squeeze=False)
    for ax, (s, c), d in zip(axes[:, 0], runs, data):
        colour, cname = deposit_colour(d)
        # a disc of diameter dx at the panel's scale (0.8 width for x1 metres), in points^2
        dot = max(0.2, (c.get("dx", 0.002) * 0.8 * width / x1 * 72.0) ** 2)
        # colour limit at the 98th percentile, so that a few toe particles do not set it
        vmax = float(np.nanpercentile(colour, 98)) if colour.size else 1.0
        style = dict(c=colour, cmap="viridis", vmin=0.0, vmax=vmax or 1.0, linewidths=0)
        sc = ax.scatter(d["x"], d["y"], s=dot, **style)
        fig.colorbar(sc, ax=ax, fraction=0.025, pad=0.01, extend="max").set_label(
            cname, fontsize=7)
        if e:
            ax.plot(e["x_m"], e["h_m"], color="black", lw=1.2, label="experiment surface")
            ax.plot(f["x_m"], f["y_m"], color="black", ls="--", lw=1.0,
                    label="experiment failure line")
            ax.legend(fontsize=6, loc="upper center")
        ax.set_xlim(0, x1)
        ax.set_ylim(0, y1)
        ax.set_aspect("equal")
        ax.set_title("%s — %s" % (s["label"], c["label"]), fontsize=8)
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.grid(True, lw=0.3, color="0.85")
        # The toe: the farthest particle within two spacings of the floor.
        dx = c.get("dx", 0.0) or 0.002
        low = d["y"] <= 2.0 * dx + np.nanmin(d["y"])
        if np.any(low):
            xt = np.nanmax(d["x"][low])
            zx0, zx1, zy1 = xt - 20 * dx, xt + 4 * dx, 8 * dx
            ins = inset_axes(ax, width="28%", height="55%", loc="upper right", borderpad=1.2)
            ins.scatter(d["x"], d["y"], s=dot * (x1 / (zx1 - zx0) * 0.28) ** 2, **style)
            if e:
                ins.plot(e["x_m"], e["h_m"], color="black", lw=1.0)
            ins.set_xlim(zx0, zx1)
            ins.set_ylim(0, zy1)
            ins.set_aspect("equal")
            ins.tick_params(labelsize=5)
            ins.set_title("toe, x = %.3f m" % xt, fontsize=6)
            ax.indicate_inset_zoom(ins, edgecolor="0.4")
    return fig


KINDS = {"shear_curves": shear_curves, "f11_maps": f11_maps, "sys_panels": sys_panels, "study": study,
         "liquefaction_curves": liquefaction_curves, "cyclic_loops": cyclic_loops,
         "lab_overlay": lab_overlay, "bench_strip_footing": bench_strip_footing,
         "bench_gravity_column": bench_gravity_column,
         "bench_oscillating_plate": bench_oscillating_plate, "bench_column_collapse": bench_column,
         "bench_column_runout": bench_column}


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    plan_path = os.path.abspath(sys.argv[1])
    with open(plan_path) as f:
        plan = json.load(f)
    os.chdir(os.path.dirname(plan_path))
    dpi = max(150, int(plan.get("dpi", 160)))
    failed = 0
    for fig_spec in plan["figures"]:
        try:
            fig = KINDS[fig_spec["kind"]](fig_spec, dpi)
            if fig is not None:
                finish(fig, fig_spec["file"], dpi, fig_spec.get("title"))
        except Exception:  # keep drawing the other figures
            failed += 1
            print("failed:", fig_spec.get("file"), file=sys.stderr)
            traceback.print_exc()
            plt.close("all")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
