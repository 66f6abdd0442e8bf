#!/usr/bin/python3
"""Interference (SAFE, nodal-diameter) diagram of a HyGear case's planet stage: mode groups by
nodal diameter against the planet-mesh harmonics at the case's speed and the nodal diameters
their phasing excites, with the coincidences.

Usage (from the repository root, Debian's python3 with numpy and matplotlib):
  /usr/bin/python3 postprocess/plot_interference.py cases/wtg-1.5mw --set model.ring=fe
      [--hygear build/bin/hygear] [--speed-rpm 0:20.375:126] [-o DIR] [--figures DIR]
  /usr/bin/python3 postprocess/plot_interference.py --from results/wtg-1.5mw-campbell  # redraw
  ... --check      # also recheck the rule and the coincidences from the tables (exit 1 if off)

Runs `hygear campbell CASE -o OUT` (or reads OUT = --from: interference.csv, summary.json key
"interference") and draws interference.png (--formats: png, svg, pdf; default all three, PNG
only with --smoke) into --figures (default OUT):
  x       nodal diameter n: with an FE ring the dominant circumferential harmonic of the ring's
          motion in the mode (o: one class, rotational/translational/planet/ring; +: a mixed
          "other" mode); in a lumped model the residue class r its type implies (squares, at
          r = 0 rotational, 1 translational, 2..N/2 planet); modes of no class (lumped "other")
          in the column "?" left of 0
  y       frequency [Hz], up to --fmax (default 1.6 x the highest harmonic at the top of the
          speed band), --log for a logarithmic axis
  lines   each planet-mesh harmonic l = 1..3 at the case's speed (dotted), diamonds at the
          nodal diameters it excites (l z +- n = 0 mod N), its speed band (the Campbell range)
          as a bar; the zig-zag joins (0, 0) and the excited class r_l in 0..N/2 (shaded) of
          l = 1, 2, 3
  red     the coincidences: a mode within 5 % of a harmonic that the rule does not rule out
--check recomputes from summary.json and interference.csv: every line's nodal diameters by the
literal rule (l z_s and l z_r, both), every row's excitable flags and separations, and the
coincidences; and checks the rule on hand-worked cases (N = 3, 4, 5).
Exit code: 0 ok, 1 a run failed, a check failed or a figure/table is missing.
"""
import collections
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cli_runs import (RunError, add_campbell_source_options, campbell_folder, finish,  # noqa: E402
                      parse_campbell_args, read_csv, read_json, save_figure, script_parser)
from plot_campbell import MODE_COLOURS  # noqa: E402

DPI = 110
LINE_COLOURS = {1: "C3", 2: "C0", 3: "C2"}
MAX_LABELS = 12


# ----------------------------------------------------------------------------- the rule

def literal_rule(l, z, planets, n):
    """Harmonic l of N phased planets (gear of z teeth) excites nodal diameter n iff l z + n or
    l z - n is a multiple of N (Parker 2000; Parker & Wu 2010 for an elastic ring)."""
    return (l * z + n) % planets == 0 or (l * z - n) % planets == 0


def rule_self_test():
    """The rule on hand-worked cases; returns the problems."""
    cases = [  # (z, N, l, nodal diameters 0..9 it excites)
        (21, 3, 1, [0, 3, 6, 9]), (99, 3, 2, [0, 3, 6, 9]),
        (21, 4, 1, [1, 3, 5, 7, 9]), (21, 4, 2, [2, 6]), (79, 4, 3, [1, 3, 5, 7, 9]), (21, 4, 4, [0, 4, 8]),
        (21, 5, 1, [1, 4, 6, 9]), (21, 5, 2, [2, 3, 7, 8]), (79, 5, 3, [2, 3, 7, 8]), (21, 5, 5, [0, 5])]
    out = []
    for z, n_p, l, want in cases:
        got = [n for n in range(10) if literal_rule(l, z, n_p, n)]
        if got != want:
            out.append(f"rule self-test: z {z}, N {n_p}, l {l}: {got} != {want}")
    return out


# ----------------------------------------------------------------------------- data

def positions(m, planets):
    """x positions of a mode on the diagram and its marker."""
    if m["nodal_diameter"] is not None:
        return [m["nodal_diameter"]], ("o" if m["residues"] else "P")
    if m["residues"]:
        return list(m["residues"]), "s"
    return [-1], "X"


def check(f, rows):
    """Recomputes the lines, flags, separations and coincidences; returns the problems."""
    problems = rule_self_test()
    n_p, zs, zr = f["planets"], f["sun_teeth"], f["ring_teeth"]
    lines = f["excitation_lines"]
    for line in lines if f["phasing_rule_applies"] else []:
        l = line["harmonic"]
        for z in (zs, zr):
            want = [n for n in range(f["max_nodal_diameter"] + 1) if literal_rule(l, z, n_p, n)]
            if line["nodal_diameters"] != want:
                problems.append(f"{line['order']}: nodal diameters {line['nodal_diameters'][:8]}... "
                                f"!= rule with z = {z}: {want[:8]}...")
    if len(rows) != len(f["modes"]):
        problems.append(f"interference.csv has {len(rows)} rows, summary {len(f['modes'])} modes")
    coincidences = []
    for r, m in zip(rows, f["modes"]):
        if abs(float(r["frequency_hz"]) / m["frequency_hz"] - 1) > 1e-8:
            problems.append(f"mode {m['mode']}: csv {r['frequency_hz']} Hz, summary {m['frequency_hz']}")
        for line in lines:
            x = f"x{line['harmonic']}"
            excitable = (not m["residues"]) or line["residue"] is None or line["residue"] in m["residues"]
            if (r[x + "_excitable"] == "1") != excitable:
                problems.append(f"mode {m['mode']} {x}: excitable {r[x + '_excitable']}, rule says {excitable}")
            sep = m["frequency_hz"] / line["frequency_hz"] - 1
            if abs(float(r[x + "_separation"]) - sep) > 1e-8 * max(1.0, abs(sep)):
                problems.append(f"mode {m['mode']} {x}: separation {r[x + '_separation']} != {sep:.10g}")
            if abs(sep) <= f["tolerance"] and excitable:
                coincidences.append((m["mode"], line["order"]))
    listed = [(c["mode"], c["order"]) for c in f["coincidences"]]
    if sorted(listed) != sorted(coincidences):
        problems.append(f"coincidences {sorted(listed)} != recomputed {sorted(coincidences)}")
    return problems


# ----------------------------------------------------------------------------- drawing

def draw(f, a, fig_dir, saved, title):
    n_p = f["planets"]
    lines = f["excitation_lines"]
    top_band = max(line["band_hz"][1] for line in lines)
    fmax = a.fmax or 1.6 * max(top_band, max(line["frequency_hz"] for line in lines))
    modes = [m for m in f["modes"] if m["frequency_hz"] <= fmax]
    nd_shown = [m["nodal_diameter"] for m in modes if m["nodal_diameter"] is not None]
    nd_max = a.nd_max if a.nd_max is not None else max([n_p] + nd_shown)
    fig, ax = plt.subplots(figsize=(8.6, 5.6))
    ax.axvspan(-0.4, n_p / 2 + 0.4, color="0.93", zorder=0)   # the fundamental classes 0..N/2
    # Excitation: levels, excited nodal diameters with the speed band, the zig-zag.
    zig = [] if a.log else [(0.0, 0.0)]   # the zig-zag starts at l = 0 (not on a log axis)
    for line in lines:
        l, fl = line["harmonic"], line["frequency_hz"]
        c = LINE_COLOURS.get(l, "C4")
        lo, hi = line["band_hz"]
        ax.axhline(fl, color=c, ls=":", lw=0.9, zorder=1)
        nds = [n for n in (line["nodal_diameters"] or []) if n <= nd_max]
        dx = 0.09 * (l - 2)     # the harmonics' bars side by side
        ax.errorbar([n + dx for n in nds], [fl] * len(nds), yerr=[[fl - lo] * len(nds), [hi - fl] * len(nds)],
                    fmt="none", ecolor=c, elinewidth=2.2, alpha=0.45, capsize=0, zorder=2)
        ax.plot(nds, [fl] * len(nds), "D", ms=5.5, mfc="white", mec=c, mew=1.3, zorder=3,
                label=f"{line['order']}: {fl:.2f} Hz, n ≡ ±{line['residue']} (mod {n_p})")
        if line["residue"] is not None:
            zig.append((line["residue"], fl))
    if len(zig) > 1:
        ax.plot(*zip(*zig), color="0.25", lw=1.1, zorder=2, label="zig-zag (excited class 0..N/2)")
    # Modes.
    for m in modes:
        xs, marker = positions(m, n_p)
        xs = [x for x in xs if x <= nd_max]
        col = MODE_COLOURS.get(m["type"], "0.5")
        ax.scatter(xs, [m["frequency_hz"]] * len(xs), marker=marker, s=36 if marker != "X" else 30,
                   c=col, edgecolors="k" if marker == "o" else "none", linewidths=0.4, zorder=4)
    # Coincidences.
    labels = 0
    for cnd in f["coincidences"]:
        m = next(x for x in f["modes"] if x["mode"] == cnd["mode"])
        if m["frequency_hz"] > fmax:
            continue
        xs, _ = positions(m, n_p)
        ax.scatter(xs, [m["frequency_hz"]] * len(xs), s=190, facecolors="none", edgecolors="red",
                   linewidths=1.6, zorder=5)
        if labels < MAX_LABELS:
            ax.annotate(f"{m['frequency_hz']:.1f} Hz  {cnd['order'].replace(' planet mesh', '')} "
                        f"{cnd['separation_percent']:+.1f} %", (xs[0], m["frequency_hz"]),
                        xytext=(10, 4 + 9 * (labels % 2)), textcoords="offset points", fontsize=7,
                        color="red", zorder=6)
            labels += 1
    # Legend entries of the mode markers.
    for t in ("rotational", "translational", "planet", "ring", "other"):
        if any(m["type"] == t for m in modes):
            ax.scatter([], [], marker="o", c=MODE_COLOURS[t], edgecolors="k", linewidths=0.4, label=t)
    ax.scatter([], [], marker="P", c="0.5", label="mixed mode: the ring's dominant n")
    ax.scatter([], [], marker="s", c="0.5", label="lumped: residue class of the type")
    ax.scatter([], [], marker="X", c="0.5", label="no class (lumped 'other')")
    ax.scatter([], [], s=150, facecolors="none", edgecolors="red", linewidths=1.6,
               label="coincidence (±5 %, not ruled out)")
    ax.set_xlim(-1.6, nd_max + 0.6)
    if a.log:
        low = min([line["frequency_hz"] for line in lines] + [m["frequency_hz"] for m in modes])
        ax.set_yscale("log")
        ax.set_ylim(0.5 * low, fmax)
    else:
        ax.set_ylim(0, fmax)
    ticks = list(range(0, nd_max + 1, max(1, (nd_max + 1) // 16)))
    ax.set_xticks([-1] + ticks)
    ax.set_xticklabels(["?"] + [str(t) for t in ticks])
    ax.set_xlabel(f"nodal diameter n (FE ring harmonic; lumped: residue class mod N = {n_p})")
    ax.set_ylabel("frequency [Hz]")
    band = f["speed_band_rpm"]
    ax.set_title(f"{title}: interference diagram, stage {f['stage']} (N = {n_p}, z_s = {f['sun_teeth']}, "
                 f"z_r = {f['ring_teeth']}) at {f['case_speed_rpm']:g} rpm;\nbars: {band[0]:g}–{band[1]:g} rpm, "
                 "grey: classes 0..N/2", fontsize=9)
    ax.legend(fontsize=6.5, loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)
    ax.grid(alpha=0.25)
    fig.tight_layout()
    save_figure(fig, fig_dir, a.stem, DPI, saved)
    return fmax, nd_max


# ----------------------------------------------------------------------------- main

def parse_args(argv):
    ap = script_parser(__doc__)
    add_campbell_source_options(ap)   # --speed-rpm: the speed band; --set e.g. model.ring=fe
    ap.add_argument("--stem", default="interference", help="figure file name without extension")
    ap.add_argument("--fmax", type=float, help="frequency axis limit [Hz]")
    ap.add_argument("--log", action="store_true", help="logarithmic frequency axis (FE rings: modes to kHz)")
    ap.add_argument("--nd-max", type=int, help="largest nodal diameter shown (default the largest below --fmax)")
    ap.add_argument("--check", action="store_true", help="recheck the rule and the coincidences (exit 1 if off)")
    return parse_campbell_args(ap, argv)


def main(argv=None):
    a = parse_args(argv if argv is not None else sys.argv[1:])
    problems, saved = [], []
    try:
        out = campbell_folder(a, extra=["--quiet"])
        fig_dir = os.path.abspath(a.figures or out)
        summ = read_json(os.path.join(out, "summary.json"))
        if "interference" not in summ:
            raise RunError(f"{out}/summary.json has no 'interference' (no planetary stage?)")
        f = summ["interference"]
        if f["case_speed_rpm"] is None:
            raise RunError("the case gives no input speed (loads.input.speed_rpm): no harmonic to draw")
        rows = read_csv(os.path.join(out, "interference.csv"))
        if a.check:
            p = check(f, rows)
            problems += p
            print(f"  check: {'ok' if not p else str(len(p)) + ' problem(s)'} (rule, {len(rows)} rows, "
                  f"{len(f['coincidences'])} coincidences)")
        fmax, nd_max = draw(f, a, fig_dir, saved, summ.get("case", ""))
        print(f"  stage {f['stage']}: N = {f['planets']}, z_s = {f['sun_teeth']}, z_r = {f['ring_teeth']}, "
              f"{len(f['modes'])} mode groups; lines:")
        for line in f["excitation_lines"]:
            print(f"    {line['order']:22s} {line['frequency_hz']:9.2f} Hz  residue {line['residue']}  "
                  f"n = {(line['nodal_diameters'] or [])[:6]}...")
        print(f"  coincidences ({len(f['coincidences'])}; {len(f['ruled_out'])} near but ruled out):")
        for c in f["coincidences"]:
            nd = "-" if c["nodal_diameter"] is None else c["nodal_diameter"]
            share = c.get("ring_class_share")
            print(f"    {c['frequency_hz']:9.2f} Hz {c['type']:13s} n {nd!s:>3}  {c['order']:22s} "
                  f"{c['separation_percent']:+6.2f} %" + ("" if share is None else f"  ring class share {share:.3g}"))
        digest = collections.OrderedDict(
            case=summ.get("case"), source=os.path.relpath(out), fmax_hz=fmax, nd_max=nd_max,
            **{k: f[k] for k in ("stage", "planets", "sun_teeth", "ring_teeth", "case_speed_rpm",
                                 "speed_band_rpm", "fe_ring", "excitation_lines", "coincidences",
                                 "ruled_out")})
        for line in digest["excitation_lines"]:   # keep the digest small
            line["nodal_diameters"] = [n for n in (line["nodal_diameters"] or []) if n <= nd_max]
        path = os.path.join(fig_dir, a.stem + "_plot.json")
        with open(path, "w") as fh:
            json.dump(digest, fh, indent=1)
        saved.append(path)
    except (RunError, OSError, ValueError, KeyError) as e:
        problems.append(f"{type(e).__name__}: {e}")
    problems += [f"missing: {p}" for p in saved if not os.path.isfile(p)]
    if not any(os.path.basename(p).startswith(a.stem + ".") for p in saved):
        problems.append("the interference figure was not written")
    return finish(problems, "interference done")


if __name__ == "__main__":
    sys.exit(main())
