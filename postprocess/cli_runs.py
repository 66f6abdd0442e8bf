"""Helpers shared by the study scripts of postprocess/: run the hygear CLI (echoing the
command, keeping the tail of its stderr for the error) and read its tables."""
import collections
import csv
import json
import os
import time
import subprocess
import sys


class RunError(RuntimeError):
    pass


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


def save_figure(fig, folder, stem, dpi, saved):
    """fig as folder/stem.png at dpi, closed and appended to the list saved."""
    import matplotlib.pyplot as plt
    path = os.path.join(folder, stem + ".png")
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    saved.append(path)
    print(f"  figure {os.path.relpath(path)}")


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
