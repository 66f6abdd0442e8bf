"""Helpers shared by the study scripts of postprocess/: run the hygear CLI (echoing the
command, keeping the tail of its stderr for the error) and read its tables."""
import argparse
import collections
import csv
import json
import os
import time
import subprocess
import sys


REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


class RunError(RuntimeError):
    pass


def script_parser(doc):
    """The command-line parser of a study script: its docstring's first line as the description,
    the text from its third line on as the epilog (kept as written)."""
    lines = doc.splitlines()
    return argparse.ArgumentParser(description=lines[0], epilog="\n".join(lines[2:]),
                                   formatter_class=argparse.RawDescriptionHelpFormatter)


def add_hygear_option(ap):
    ap.add_argument("--hygear", default=os.path.join(REPO, "build", "bin", "hygear"),
                    help="hygear binary (default build/bin/hygear)")


def add_campbell_source_options(ap):
    """The options of a script that draws from `hygear campbell`: CASE (run it) or --from DIR,
    --hygear, --speed-rpm, --set, -o and --figures (read back with campbell_folder)."""
    ap.add_argument("case", nargs="?", help="case file or folder (runs hygear campbell)")
    ap.add_argument("--from", dest="src", help="an existing hygear campbell output folder (no run)")
    add_hygear_option(ap)
    ap.add_argument("--speed-rpm", help="START:STOP:COUNT for hygear campbell (default: its own, 0-1.25 x case)")
    ap.add_argument("--set", action="append", default=[], help="a case override for hygear campbell (repeatable)")
    ap.add_argument("-o", "--out", help="hygear campbell output folder (default results/<case>-campbell)")
    ap.add_argument("--figures", help="figure folder (default the output folder)")


def parse_campbell_args(ap, argv):
    """Adds --smoke and --formats to the parser of a campbell-drawing script, parses argv,
    requires CASE or --from (not both) and sets the figure formats (PNG only with --smoke)."""
    ap.add_argument("--smoke", action="store_true", help="PNG only (unless --formats)")
    add_formats_option(ap)
    a = ap.parse_args(argv)
    if bool(a.case) == bool(a.src):
        ap.error("give a CASE or --from DIR")
    set_figure_formats(a.formats, quick=a.smoke)
    return a


def campbell_folder(a, extra=()):
    """The hygear campbell output folder of a script's options (add_campbell_source_options):
    a.src as it is, or a.case run into a.out (default results/<case name>-campbell) with
    --speed-rpm, the --set overrides and the extra arguments. Raises RunError."""
    if a.src:
        return os.path.abspath(a.src)
    if not os.access(a.hygear, os.X_OK):
        raise RunError(f"hygear binary not found or not executable: {a.hygear}")
    base = os.path.basename(a.case.rstrip("/"))
    name = os.path.splitext(base)[0] if base.endswith((".yaml", ".yml")) else base
    out = os.path.abspath(a.out or os.path.join(REPO, "results", name + "-campbell"))
    cmd = [a.hygear, "campbell", a.case, "-o", out, *extra]
    if a.speed_rpm:
        cmd += ["--speed-rpm", a.speed_rpm]
    for s in a.set:
        cmd += ["--set", s]
    run(cmd)
    return out


def quote(s):
    return f"'{s}'" if (" " in s or "{" in s or "[" in s) else s


def run(cmd, allowed=(0,), stream=False):
    """Echo and run cmd; raise RunError with the stderr tail unless its exit code is allowed.
    stream=True forwards stderr (sweep progress) while keeping its tail."""
    print("  $ " + " ".join(quote(c) for c in cmd), flush=True)
    tail = collections.deque(maxlen=25)
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if stream:
        for line in p.stderr:
            tail.append(line.rstrip("\n"))
            print("    " + line.rstrip("\n"), file=sys.stderr, flush=True)
        out = p.stdout.read()
        p.wait()
    else:
        out, err = p.communicate()
        tail.extend(err.splitlines())
    if p.returncode not in allowed:
        raise RunError(f"exit code {p.returncode} from: {' '.join(cmd)}\n"
                       + "\n".join("    " + t for t in tail))
    return p.returncode, out, "\n".join(tail)


def read_json(path):
    with open(path) as f:
        return json.load(f)


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise RunError(f"{path}: no rows")
    return rows


def fmt(v):
    return f"{v:.6g}"


def ready_to_run(a):
    """a.hygear is an executable, a.out and a.figures exist (created); prints why not."""
    if not os.access(a.hygear, os.X_OK):
        print(f"error: hygear binary not found or not executable: {a.hygear}", file=sys.stderr)
        return False
    os.makedirs(a.out, exist_ok=True)
    os.makedirs(a.figures, exist_ok=True)
    return True


def run_studies(studies, c, failures, times, errors=(RunError, KeyError, OSError, ValueError)):
    """Runs every (name, fn) of studies on the context c, printing and timing each into times;
    a study that raises one of errors is recorded in failures, and if it is the first one (the
    others build on it) the rest are skipped."""
    for k, (name, fn) in enumerate(studies):
        print(f"\n== {name}: {fn.__doc__.splitlines()[0]}", flush=True)
        t0 = time.time()
        try:
            fn(c)
        except errors as e:
            failures.append(f"{name}: {type(e).__name__}: {e}")
            print(f"  FAILED {name}: {e}", file=sys.stderr, flush=True)
            if k == 0:
                break
        times[name] = time.time() - t0
        print(f"  {name} took {times[name]:.1f} s", flush=True)


ALL_FORMATS = ("png", "svg", "pdf")
FIGURE_FORMATS = ["png"]   # what save_figure writes unless told otherwise (set_figure_formats)
VECTOR_DPI = 300           # SVG/PDF: vector, any raster part (images, hatches) at print resolution


def add_formats_option(ap):
    """The --formats option of a plotting script (read back with set_figure_formats)."""
    ap.add_argument("--formats", help="figure formats, comma list of " + ", ".join(ALL_FORMATS)
                    + " (default all three; PNG only in a smoke/quick run)")


def set_figure_formats(spec, quick=False):
    """Sets the formats save_figure writes from a --formats value (comma list of png, svg, pdf);
    None: all three, or PNG only when quick (smoke runs keep CI fast). Returns the tuple."""
    if spec is None:
        fmts = ["png"] if quick else list(ALL_FORMATS)
    else:
        fmts = [f.strip().lower().lstrip(".") for f in spec.split(",") if f.strip()]
        bad = [f for f in fmts if f not in ALL_FORMATS]
        if bad or not fmts:
            raise ValueError(f"--formats {spec!r}: use a comma list of {', '.join(ALL_FORMATS)}")
    FIGURE_FORMATS[:] = list(dict.fromkeys(fmts))
    return tuple(FIGURE_FORMATS)


def save_figure(fig, folder, stem, dpi, saved, formats=None):
    """fig as folder/stem.<format> for each of formats (default FIGURE_FORMATS: PNG unless a
    script's --formats asked for more), PNG at dpi, SVG and PDF as vector graphics (rasterised
    parts at VECTOR_DPI, no timestamps, so re-runs give the same files); closed. The first
    format's path (the PNG's when PNG is asked for) is appended to the list saved, so digests
    and figure counts do not change with the formats; returns every path written."""
    import matplotlib.pyplot as plt
    fmts = list(formats or FIGURE_FORMATS)
    if "png" in fmts:   # the primary file first
        fmts.insert(0, fmts.pop(fmts.index("png")))
    os.makedirs(folder, exist_ok=True)
    paths = []
    for f in fmts:
        path = os.path.join(folder, f"{stem}.{f}")
        if f == "png":
            fig.savefig(path, dpi=dpi)
        elif f == "svg":
            fig.savefig(path, dpi=VECTOR_DPI, metadata={"Date": None})
        else:
            fig.savefig(path, dpi=VECTOR_DPI, metadata={"CreationDate": None, "ModDate": None})
        paths.append(path)
    plt.close(fig)
    saved.append(paths[0])
    print("  figure " + os.path.relpath(paths[0])
          + (f" (+ {', '.join(fmts[1:])})" if len(fmts) > 1 else ""))
    return paths


def write_digest(path, digest, partial):
    """Writes results.json; a partial run (--only) merges its results and figures into the
    digest already there when that one was made with the same settings."""
    if partial and os.path.isfile(path):
        with open(path) as f:
            old = json.load(f)
        if old.get("settings") == digest["settings"]:
            merged = collections.OrderedDict(old.get("results", {}))
            merged.update(digest["results"])
            digest["results"] = merged
            digest["figures"] = sorted(set(old.get("figures", [])) | set(digest["figures"]))
    with open(path, "w") as f:
        json.dump(digest, f, indent=1)


def finish(problems, done_message):
    """Exit code of a study script: 1 with the problems listed on stderr, else 0."""
    if problems:
        print("\nFAILED:\n  " + "\n  ".join(problems), file=sys.stderr)
        return 1
    print(done_message)
    return 0


# ----------------------------------------------------------------------------- excitation orders

ORDER_COLOURS = ("C3", "C0", "C2", "C1", "C4", "C5", "C6", "C8", "C9")


def excitation_orders(summary, kinds=("mesh",), max_harmonic=3):
    """The excitation order lines of a summary.json (model.excitation_orders: the planet-mesh
    harmonics of each stage, each parallel mesh's, the shaft rotations), those of the given kinds
    up to max_harmonic, each with 'family' (the name without ' xN', e.g. 'ps planet mesh'),
    'label' (short: 'ps x1', 'h1-h2 x2', 'carrier rot x1') and 'colour' (one per family, in
    order of appearance, the same in every script)."""
    orders = summary["model"].get("excitation_orders") or []
    fams = []
    out = []
    for o in orders:
        fam = o["name"].rsplit(" x", 1)[0]
        if fam not in fams:
            fams.append(fam)
        if o["kind"] not in kinds or int(o["harmonic"]) > max_harmonic:
            continue
        short = fam.replace(" planet mesh", "").replace(" mesh", "").replace(" rotation", " rot")
        out.append(dict(o, family=fam, label=f"{short} x{o['harmonic']}",
                        colour=ORDER_COLOURS[fams.index(fam) % len(ORDER_COLOURS)]))
    return out
