#!/usr/bin/python3
"""Campbell diagram of a HyGear case: natural frequencies against input speed with the mesh and
shaft orders, their crossings, and the near resonances at the case's speed.

Usage (from the repository root, Debian's python3 with numpy and matplotlib):
  /usr/bin/python3 postprocess/plot_campbell.py cases/wtg-1.5mw [--hygear build/bin/hygear]
      [--speed-rpm 0:20.375:126] [-o results/wtg-1.5mw-campbell] [--figures DIR]
  /usr/bin/python3 postprocess/plot_campbell.py --from results/wtg-1.5mw-campbell  # redraw only
  ... --dlf-digest doc/figures/results/drivetrain/results.json [--dlf-variant a]

Runs `hygear campbell CASE -o OUT` (or reads OUT = --from: campbell.csv, campbell_crossings.csv,
summary.json) and draws campbell.png (--formats: png, svg, pdf; default all three, PNG only with
--smoke) into --figures (default OUT):
  left    mode lines (horizontal: the model has no gyroscopic terms, so its modes do not depend
          on speed; labelled with frequency and type), order lines through the origin (mesh
          harmonics solid, thinner with the order; shaft rotations dashed), crossings (filled:
          excitable, hollow: ruled out by the planet phasing, Parker 2000), the case speed with a
          +-5 % band; up to --fmax (default the highest order line at the top speed, at most
          --fmax-cap = 5 kHz: FE cases have modes to many kHz)
  right   the same up to --zoom-fmax (default 1.1 x the highest planet-mesh harmonic at the top
          speed): the planet-mesh orders and the rotations, invisible at the full scale; 0 = none
  bottom  the near resonances at the case's speed (summary.json campbell.near_resonances: modes
          within 5 % of a mesh harmonic 1-3), with the speed at which the order crosses the mode
With --dlf-digest (the results.json of postprocess/drivetrain_study.py, which sweeps the input
speed 0.6-1.4 x rated with 1 % steps within +-10 %; variant a is cases/wtg-1.5mw, d the
drivetrain with housing) also campbell_dlf_vs_speed.png: the MSS and HSS dynamic load factors
against speed with this Campbell diagram's crossings of their mesh orders marked, and the band
(min-max) within +-5 % of rated printed and written to campbell_plot.json.
Exit code: 0 ok, 1 a run failed or a figure/table is missing.
"""
import collections
import json
import math
import os
import sys

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cli_runs import (RunError, excitation_orders, finish, read_csv, read_json,  # noqa: E402
                      save_figure)
from cli_runs import add_campbell_source_options, campbell_folder, parse_campbell_args, script_parser  # noqa: E402

DPI = 110
BAND = 0.05          # the +-5 % band around the case speed (and of the near-resonance list)
MODE_COLOURS = {"rotational": "k", "translational": "saddlebrown", "planet": "darkviolet",
                "ring": "teal", "other": "0.6"}
HARMONIC_LW = {1: 1.7, 2: 1.15, 3: 0.8}
MAX_MODE_LABELS = 45    # more modes in a panel (FE cases): unlabelled
MAX_TABLE_ROWS = 14     # near resonances listed in the figure (all in campbell_plot.json)


# ----------------------------------------------------------------------------- data

def load(folder):
    """The campbell tables of one output folder: speeds, modes [(number, type, f(speed))],
    order lines {name: f(speed)}, crossings (rows of campbell_crossings.csv), summary."""
    summ = read_json(os.path.join(folder, "summary.json"))
    rows = read_csv(os.path.join(folder, "campbell.csv"))
    cols = list(rows[0])
    speed = np.array([float(r["input_speed_rpm"]) for r in rows])
    modes, lines = [], collections.OrderedDict()
    for c in cols[1:]:
        v = np.array([float(r[c]) for r in rows])
        head = c[:-3] if c.endswith("_hz") else c
        num, _, typ = head.partition("_")
        if num.startswith("mode") and num[4:].isdigit():
            modes.append((int(num[4:]), typ, v))
        else:
            lines[head] = v
    try:
        cross = read_csv(os.path.join(folder, "campbell_crossings.csv"))
    except RunError:          # no crossing in the speed range
        cross = []
    return speed, modes, lines, cross, summ


def order_styles(summ):
    """{column head: order} for every excitation order of the summary, with its line style."""
    out = {}
    for o in excitation_orders(summ, kinds=("mesh", "rotation"), max_harmonic=10 ** 6):
        h = int(o["harmonic"])
        o["ls"] = "-" if o["kind"] == "mesh" else "--"
        o["lw"] = HARMONIC_LW.get(h, 0.6) if o["kind"] == "mesh" else 0.9
        out[o["name"].replace(" ", "_")] = o
    return out


def default_fmax(lines, cap):
    top = max((float(v[-1]) for v in lines.values()), default=0.0)
    return min(1.05 * top, cap) if top > 0 else cap


# ----------------------------------------------------------------------------- drawing

def spread_labels(ys, gap, lo, hi):
    """Label positions for the sorted values ys, at least gap apart, kept within [lo, hi]."""
    out = []
    for y in ys:
        out.append(max(y, out[-1] + gap) if out else max(y, lo))
    over = out[-1] - hi if out else 0
    if over > 0:               # pushed beyond the top: shift down, keeping the gaps
        out = [y - over for y in out]
        for i in range(len(out) - 2, -1, -1):
            out[i] = min(out[i], out[i + 1] - gap)
    return out


def draw_campbell(ax, speed, modes, lines, styles, cross, case_rpm, fmax, label_modes=True,
                  label_kinds=("mesh", "rotation"), only=None):
    """One Campbell panel up to fmax; only: the order families to draw (None: all); order lines
    of label_kinds labelled where they leave the panel."""
    x0, x1 = float(speed[0]), float(speed[-1])
    ax.axvspan(case_rpm * (1 - BAND), case_rpm * (1 + BAND), color="0.9", zorder=0)
    ax.axvline(case_rpm, color="0.35", lw=1.0, zorder=1)
    vis = [(n, t, v) for n, t, v in modes if 0 < v.min() <= fmax]
    for n, t, v in vis:
        ax.plot(speed, v, color=MODE_COLOURS.get(t, "0.6"), lw=0.7 if t == "other" else 1.1, zorder=2)
    if label_modes and 0 < len(vis) <= MAX_MODE_LABELS:
        vis.sort(key=lambda m: m[2][-1])
        ys = [float(v[-1]) for _, _, v in vis]
        pos = spread_labels(ys, 0.028 * fmax, 0.0, fmax * 0.99)
        for (n, t, v), y, yl in zip(vis, ys, pos):
            ax.annotate(f"{y:.1f} Hz {t}", xy=(1.0, y), xycoords=("axes fraction", "data"),
                        xytext=(1.012, yl), textcoords=("axes fraction", "data"), fontsize=5.8,
                        va="center", color=MODE_COLOURS.get(t, "0.45") if t != "other" else "0.35",
                        arrowprops=dict(arrowstyle="-", lw=0.4, color="0.6", shrinkA=0, shrinkB=0),
                        annotation_clip=False)
    for head, v in lines.items():
        o = styles.get(head)
        if o is None or (only is not None and o["family"] not in only):
            continue
        ax.plot(speed, v, color=o["colour"], ls=o["ls"], lw=o["lw"], zorder=3)
        if o["kind"] in label_kinds:
            slope = (v[-1] - v[0]) / (x1 - x0) if x1 > x0 else 0
            if slope <= 0:
                continue
            xe, ye = (x1, v[-1]) if v[-1] <= fmax else (x0 + (fmax - v[0]) / slope, fmax)
            if xe < x0 + 0.05 * (x1 - x0):
                continue
            ax.annotate(o["label"], (xe, ye), xytext=(-2, -2), textcoords="offset points", fontsize=6.2,
                        ha="right", va="top", color=o["colour"], rotation=0, zorder=5,
                        bbox=dict(boxstyle="round,pad=0.1", fc="white", ec="none", alpha=0.7))
    by_name = {o["name"]: o for o in styles.values()}
    for c in cross:
        f = float(c["frequency_hz"])
        o = by_name.get(c["order"])
        if f > fmax or o is None or (only is not None and o["family"] not in only):
            continue
        exc = c["excitable"].strip().lower() in ("1", "true")
        ax.plot(float(c["speed_rpm"]), f, "o", ms=4.2, mec=o["colour"], mew=1.0,
                mfc=o["colour"] if exc else "white", zorder=4)
    ax.set_xlim(x0, x1)
    ax.set_ylim(0, fmax)
    ax.set_xlabel("input speed [rpm]")
    ax.set_ylabel("frequency [Hz]")
    ax.grid(True, alpha=0.25)


def near_table(ax, near, styles, case_rpm):
    ax.axis("off")
    if not near:
        ax.text(0.5, 0.5, f"no mode within {100 * BAND:g} % of a mesh harmonic 1-3 at {case_rpm:g} rpm",
                ha="center", va="center", fontsize=9)
        return
    slope = {o["name"]: o["hz_per_input_rpm"] for o in styles.values()}
    head = ["mode [Hz]", "type", "mode no.", "excitation", "excitation [Hz]", "separation [%]",
            "crossing at [rpm]", "× case speed", "excitable"]
    cells = []
    rows = sorted(near, key=lambda r: abs(r["separation_percent"]))
    for r in rows[:MAX_TABLE_ROWS]:
        s = slope.get(r["excitation"])
        rpm = r["frequency_hz"] / s if s else float("nan")
        cells.append([f"{r['frequency_hz']:.2f}", r["type"], ",".join(str(m) for m in r["mode_numbers"]),
                      r["excitation"], f"{r['excitation_hz']:.2f}", f"{r['separation_percent']:+.2f}",
                      f"{rpm:.3f}", f"{rpm / case_rpm:.4f}", "yes" if r["excitable"] else "no (phasing)"])
    t = ax.table(cellText=cells, colLabels=head, loc="upper center", cellLoc="center")
    t.auto_set_font_size(False)
    t.set_fontsize(7.5)
    t.scale(1.0, 1.15)
    for (i, _), cell in t.get_celld().items():
        cell.set_linewidth(0.3)
        if i == 0:
            cell.set_facecolor("0.9")
    more = (f"; the {MAX_TABLE_ROWS} closest of {len(rows)}, all in campbell_plot.json"
            if len(rows) > MAX_TABLE_ROWS else "")
    ax.set_title(f"near resonances at the case speed {case_rpm:g} rpm: modes within {100 * BAND:g} % of a "
                 f"mesh harmonic 1-3 (separation = mode / excitation - 1{more})", fontsize=9)


def legend_handles(styles, modes):
    h = []
    fams = collections.OrderedDict()
    for o in styles.values():
        fams.setdefault(o["family"], o)
    for fam, o in fams.items():
        h.append(Line2D([], [], color=o["colour"], ls=o["ls"], lw=1.4, label=fam))
    for t in dict.fromkeys(t for _, t, _ in modes):
        h.append(Line2D([], [], color=MODE_COLOURS.get(t, "0.6"), lw=1.1, label=f"mode: {t}"))
    h.append(Line2D([], [], ls="", marker="o", mfc="k", mec="k", label="crossing, excitable"))
    h.append(Line2D([], [], ls="", marker="o", mfc="white", mec="k", label="crossing, ruled out by phasing"))
    return h


def campbell_figure(data, a, fig_dir, saved):
    speed, modes, lines, cross, summ = data
    cb = summ["campbell"]
    case_rpm = float(cb["case_speed_rpm"])
    styles = order_styles(summ)
    fmax = a.fmax or default_fmax(lines, a.fmax_cap)
    planet = [o for o in styles.values() if o["kind"] == "mesh" and o["family"].endswith("planet mesh")]
    zoom = a.zoom_fmax
    if zoom is None:
        zoom = 1.1 * max((lines[n][-1] for n, o in styles.items() if o in planet and n in lines), default=0.0)
    near = cb.get("near_resonances", [])
    nrow_table = max(min(len(near), MAX_TABLE_ROWS), 1)
    fig = plt.figure(figsize=(13.5, 7.2 + 0.24 * nrow_table))
    gs = fig.add_gridspec(2, 2 if zoom > 0 else 1, width_ratios=[2.4, 1] if zoom > 0 else None,
                          height_ratios=[6.0, 0.9 + 0.26 * nrow_table], hspace=0.18, wspace=0.42)
    ax = fig.add_subplot(gs[0, 0])
    draw_campbell(ax, speed, modes, lines, styles, cross, case_rpm, fmax,
                  label_kinds=("mesh",) if zoom > 0 else ("mesh", "rotation"))
    ax.set_title(f"0-{fmax:.0f} Hz", fontsize=9, loc="left")
    if zoom > 0:
        az = fig.add_subplot(gs[0, 1])
        fams = {o["family"] for o in planet} | {o["family"] for o in styles.values() if o["kind"] == "rotation"}
        draw_campbell(az, speed, modes, lines, styles, cross, case_rpm, zoom, only=fams)
        az.set_title(f"0-{zoom:.0f} Hz: planet-mesh orders and rotations", fontsize=9, loc="left")
    ax.legend(handles=legend_handles(styles, modes), fontsize=6.5, loc="upper left", ncol=2, framealpha=0.9)
    near_table(fig.add_subplot(gs[1, :]), near, styles, case_rpm)
    sup = "excitable" if not any(c["excitable"].strip() in ("0", "false") for c in cross) else ""
    fig.suptitle(f"{summ.get('case', '')}: Campbell diagram ({len(modes)} mode groups, speed-independent: no "
                 f"gyroscopic terms; case speed {case_rpm:g} rpm ± {100 * BAND:g} % grey; "
                 f"{len(cross)} crossings{', all ' + sup if sup else ''})", fontsize=10)
    fig.subplots_adjust(left=0.06, right=0.92, top=0.93, bottom=0.03)
    save_figure(fig, fig_dir, "campbell", DPI, saved)
    return fmax, zoom


def dlf_figure(data, a, fig_dir, saved):
    """Dynamic load factors against speed from a drivetrain_study digest, with the crossings."""
    speed, modes, lines, cross, summ = data
    case_rpm = float(summ["campbell"]["case_speed_rpm"])
    dig = read_json(a.dlf_digest)
    sp = dig["results"]["speed"]
    rated = float(sp["rated_rpm"])
    v = sp["variants"][a.dlf_variant]["values"]
    problems = []
    if abs(rated / case_rpm - 1) > 1e-9:
        problems.append(f"the digest's rated speed {rated} rpm is not the case's {case_rpm} rpm")
    s = np.array(v["speed_ratio"])
    rpm = np.array(v["speed_rpm"])
    styles = order_styles(summ)
    mesh_fams = [o for o in styles.values() if o["kind"] == "mesh" and not o["family"].endswith("planet mesh")]
    par = list(dict.fromkeys(o["sources"][0] for o in mesh_fams))
    mss, hss = (par[0], par[-1]) if par else ("MSS", "HSS")
    panels = (("dlf_HSS", f"HSS $K_v$ ({hss})", hss), ("dlf_MSS", f"MSS $K_v$ ({mss})", mss))
    band = np.abs(s - 1.0) <= BAND + 1e-9
    res = collections.OrderedDict(digest=os.path.relpath(a.dlf_digest), variant=a.dlf_variant,
                                  label=dig.get("variants", {}).get(a.dlf_variant, {}).get("label"),
                                  rated_rpm=rated, band=f"+-{100 * BAND:g} %", points_in_band=int(band.sum()))
    fig, axs = plt.subplots(2, 1, figsize=(9, 7.2), sharex=True)
    lo, hi = float(rpm.min()), float(rpm.max())
    by_name = {o["name"]: o for o in styles.values()}
    for ax, (q, ylab, mesh) in zip(axs, panels):
        y = np.array(v[q])
        ax.axvspan(rated * (1 - BAND), rated * (1 + BAND), color="0.9", zorder=0)
        ax.axvline(rated, color="0.4", lw=0.8)
        ax.plot(rpm, y, "o-", color="k", ms=3.5, lw=1.1, label=res["label"] or a.dlf_variant)
        marks = [c for c in cross if lo <= float(c["speed_rpm"]) <= hi
                 and mesh in by_name.get(c["order"], {}).get("sources", [])]
        for c in marks:
            o = by_name[c["order"]]
            x = float(c["speed_rpm"])
            if int(o["harmonic"]) == 1:    # the fundamental's crossings labelled, the others ticked
                ax.axvline(x, color=o["colour"], ls=":", lw=1.1)
                ax.annotate(f"{float(c['frequency_hz']):.1f} Hz = {o['label']}", (x, 0.0),
                            xycoords=("data", "axes fraction"), xytext=(2, 4), textcoords="offset points",
                            rotation=90, fontsize=6.5, va="bottom", color=o["colour"])
            else:
                ax.plot([x], [1.0], marker="v", ms=4 if int(o["harmonic"]) == 2 else 2.5, color=o["colour"],
                        transform=ax.get_xaxis_transform(), clip_on=False)
        if band.any():
            res[q] = dict(rated=float(np.interp(1.0, s, y)), band_min=float(y[band].min()),
                          band_max=float(y[band].max()),
                          band_min_at_rpm=float(rpm[band][np.argmin(y[band])]),
                          band_max_at_rpm=float(rpm[band][np.argmax(y[band])]))
        res[q + "_crossings"] = [dict(order=c["order"], mode_hz=float(c["frequency_hz"]),
                                      speed_rpm=float(c["speed_rpm"]), speed_per_case=float(c["speed_per_case_speed"]))
                                 for c in marks]
        ax.set_ylabel(ylab + " [-]")
        ax.grid(True, alpha=0.3)
    axs[0].legend(fontsize=8, loc="upper left")
    axs[1].set_xlabel(f"input speed [rpm] (rated {rated:g})")
    top = axs[0].secondary_xaxis("top", functions=(lambda x: x / rated, lambda x: x * rated))
    top.set_xlabel("speed / rated [-]")
    fig.suptitle(f"{summ.get('case', '')}: dynamic load factors vs speed ({os.path.basename(os.path.dirname(a.dlf_digest))}"
                 f" study digest, variant {a.dlf_variant}; grey ± {100 * BAND:g} %)\nwith the Campbell crossings of the "
                 "panel's mesh: x1 dotted and labelled, x2 ▼, x3 small ▼ at the top", fontsize=9)
    fig.tight_layout()
    save_figure(fig, fig_dir, "campbell_dlf_vs_speed", DPI, saved)
    for q in ("dlf_HSS", "dlf_MSS"):
        if q in res:
            r = res[q]
            print(f"  {q}: rated {r['rated']:.4f}, within ±{100 * BAND:g} % of rated {r['band_min']:.4f} "
                  f"({r['band_min_at_rpm']:.3f} rpm) - {r['band_max']:.4f} ({r['band_max_at_rpm']:.3f} rpm), "
                  f"{res['points_in_band']} points")
    return res, problems


# ----------------------------------------------------------------------------- main

def parse_args(argv):
    ap = script_parser(__doc__)
    add_campbell_source_options(ap)
    ap.add_argument("--fmax", type=float, help="frequency axis limit [Hz] (default: the highest order line at "
                    "the top speed, at most --fmax-cap)")
    ap.add_argument("--fmax-cap", type=float, default=5000.0, help="upper bound of the default --fmax (5000 Hz)")
    ap.add_argument("--zoom-fmax", type=float, help="limit of the zoom panel [Hz] (default 1.1 x the highest "
                    "planet-mesh harmonic at the top speed; 0 = no zoom panel)")
    ap.add_argument("--dlf-digest", help="drivetrain_study.py results.json: also plot the load factors vs speed")
    ap.add_argument("--dlf-variant", default="a", help="its variant (default a = cases/wtg-1.5mw; d = drivetrain)")
    return parse_campbell_args(ap, argv)


def main(argv=None):
    a = parse_args(argv if argv is not None else sys.argv[1:])
    problems, saved = [], []
    try:
        out = campbell_folder(a)
        fig_dir = os.path.abspath(a.figures or out)
        data = load(out)
        summ = data[4]
        fmax, zoom = campbell_figure(data, a, fig_dir, saved)
        cb = summ["campbell"]
        digest = collections.OrderedDict(
            case=summ.get("case"), source=os.path.relpath(out), case_speed_rpm=cb["case_speed_rpm"],
            speed_rpm=cb["speed_rpm"], modes_depend_on_speed=cb.get("modes_depend_on_speed"),
            mode_groups=len(data[1]), crossings=len(data[3]),
            crossings_ruled_out=sum(1 for c in data[3] if c["excitable"].strip() in ("0", "false")),
            fmax_hz=fmax, zoom_fmax_hz=zoom, near_resonances=cb.get("near_resonances", []))
        print(f"  {len(data[1])} mode groups, {len(data[2])} order lines, {len(data[3])} crossings "
              f"({digest['crossings_ruled_out']} ruled out by phasing); near resonances at "
              f"{cb['case_speed_rpm']:g} rpm:")
        for r in sorted(digest["near_resonances"], key=lambda r: abs(r["separation_percent"])):
            print(f"    {r['frequency_hz']:8.2f} Hz {r['type']:13s} {r['excitation']:22s} {r['excitation_hz']:8.2f} Hz "
                  f"{r['separation_percent']:+6.2f} %{'' if r['excitable'] else '  (ruled out by phasing)'}")
        if a.dlf_digest:
            digest["dlf_vs_speed"], p = dlf_figure(data, a, fig_dir, saved)
            problems += p
        path = os.path.join(fig_dir, "campbell_plot.json")
        with open(path, "w") as fh:
            json.dump(digest, fh, indent=1)
        saved.append(path)
    except (RunError, OSError, ValueError, KeyError) as e:
        problems.append(f"{type(e).__name__}: {e}")
    problems += [f"missing: {p}" for p in saved if not os.path.isfile(p)]
    if not any(p.endswith("campbell.png") or p.endswith("campbell.svg") or p.endswith("campbell.pdf")
               for p in saved):
        problems.append("the Campbell figure was not written")
    return finish(problems, "campbell done")


if __name__ == "__main__":
    sys.exit(main())
