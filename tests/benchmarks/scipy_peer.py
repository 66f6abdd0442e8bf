#!/usr/bin/env python3
"""HyGear against SciPy on the same equations of motion (issue 9, item 5).

`hygear export` writes the transient analysis's time-varying equations (contact loss off),
    M q'' + C(t) q' + K(t) q = f(t),
as time_varying_system.json + Matrix Market files (doc/export-format.md). This script rebuilds
them with numpy, integrates them with scipy.integrate.solve_ivp (RK45, Radau, LSODA; Radau and
LSODA get the exact Jacobian) from HyGear's initial state (the static equilibrium, computed here
from the exported matrices and checked against HyGear's), and compares accuracy and wall time
with `hygear transient` on the same window of the same case:

  1. reference: Radau with rtol 1e-10 (checked against HyGear at 16x its default steps);
  2. accuracy measure: max |F_h3-h4(t) - F_ref(t)| over the window (the h3-h4 mesh force,
     column F_h3-h4_N of transient_time_series.csv), on a grid of 16 samples per period of the
     fastest mesh;
  3. HyGear at its default 32 steps per mesh period sets the target error; each SciPy method
     gets the loosest rtol (atol = rtol x a state scale) of a ladder that reaches that error;
  4. every run at its matched setting is timed, wall clock, best of --repeat (default 3).

Variants: the case as bundled (time-varying mesh stiffness) and with constant mesh stiffness
(every stiffness_variation replaced by a zero Fourier series). Plain numpy/scipy only.
Usage: python3 tests/benchmarks/scipy_peer.py --hygear build/bin/hygear [--duration 0.2]
       [--repeat 3] [--methods RK45,Radau,LSODA] [--variants varying,constant]
"""

import argparse
import json
import os
import platform
import re
import shutil
import subprocess
import sys
import tempfile
import time

import numpy as np
import scipy
import scipy.io
import scipy.linalg
from scipy.integrate import solve_ivp

# The case keys that carry a stiffness variation in cases/wtg-1.5mw; the constant variant
# replaces each with a Fourier series of zero coefficients (k = k_m exactly).
STIFFNESS_KEYS = [
    "planetary_stages.ps.sun_planet.stiffness_variation",
    "planetary_stages.ps.ring_planet.stiffness_variation",
    "meshes.h1-h2.stiffness_variation",
    "meshes.h3-h4.stiffness_variation",
]
CONSTANT = "{type: fourier, cos: [0], sin: [0]}"
# Every HyGear run: linear (contact loss off), statistics from t = 0, no VTK.
COMMON_SETS = ["analyses.transient.contact_loss=false", "analyses.transient.skip=0"]
SAMPLES_PER_PERIOD = 16  # comparison grid: 16 samples per period of the fastest mesh
DEFAULT_STEPS = 32  # HyGear's default steps per mesh period: sets the target accuracy


def run(cmd):
    """Runs a command; returns (wall seconds, stdout + stderr). Fails loudly."""
    t0 = time.perf_counter()
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    wall = time.perf_counter() - t0
    if p.returncode != 0:
        sys.exit("command failed (%d): %s\n%s" % (p.returncode, " ".join(cmd), p.stdout))
    return wall, p.stdout


def mtx(folder, name):
    """A Matrix Market file as a dense numpy array (the model is small)."""
    a = scipy.io.mmread(os.path.join(folder, name))
    return a.toarray() if hasattr(a, "toarray") else np.asarray(a)


class System:
    """The exported equations, evaluated with numpy (formulas: doc/export-format.md)."""

    def __init__(self, folder):
        with open(os.path.join(folder, "time_varying_system.json")) as f:
            j = json.load(f)
        self.j = j
        n = self.n = j["dofs"]
        self.M = mtx(folder, j["M"])
        self.Minv = np.diag(1.0 / np.diag(self.M))
        assert np.allclose(self.M, np.diag(np.diag(self.M)), rtol=0, atol=0), "M is diagonal"
        self.K0 = mtx(folder, j["K0"])
        self.C0 = mtx(folder, j["C0"])
        self.drag = mtx(folder, j["drag"]).ravel()
        self.beta = j["rayleigh_beta_s"]
        # Stages: carrier speed and the rotating elements (bearings on planets) as
        # X(phi) = X0 + X1c cos phi + X1s sin phi + X2c cos 2phi + X2s sin 2phi.
        parts = ["0", "cos1", "sin1", "cos2", "sin2"]
        self.omega_c = np.array([s["carrier_speed_rad_per_s"] for s in j["stages"]])
        self.Krot = [np.array([mtx(folder, s["K_rot"][p]) for p in parts]) for s in j["stages"]]
        self.Crot = [np.array([mtx(folder, s["C_rot"][p]) for p in parts]) for s in j["stages"]]
        # Meshes: g(phi) = G0 + Gc cos phi + Gs sin phi (column m = mesh m), same for h.
        self.G = [mtx(folder, j["G"][p]) for p in ["0", "cos1", "sin1"]]
        self.H = [mtx(folder, j["H"][p]) for p in ["0", "cos1", "sin1"]]
        self.has_twist = any(np.any(h) for h in self.H)
        ms = j["meshes"]
        self.names = [m["name"] for m in ms]
        self.stage = np.array([m["stage"] for m in ms])
        self.omega_m = np.array([m["mesh_frequency_rad_per_s"] for m in ms])
        self.gamma = np.array([m["phase_periods"] for m in ms])
        self.kmean = np.array([m["stiffness"]["mean_N_per_m"] for m in ms])
        self.cmesh = np.array([m["damping_Ns_per_m"] for m in ms])
        self.twist = np.array([m["twist_weight_m2"] for m in ms])
        te = [m["transmission_error_m"] for m in ms]
        self.te_mean = np.array([e["mean"] for e in te])
        self.te_amp = np.array([e["amplitude"] for e in te])
        self.te_phase = np.array([e["phase_rad"] for e in te])
        pe = [m["position_error_m"] for m in ms]
        self.pe = np.array([[e["0"], e["cos1"], e["sin1"]] for e in pe])
        # Stiffness k(theta) = k_m + sum_j a_j cos j theta + b_j sin j theta (zero-padded), or a
        # periodic table.
        self.tables = {}
        order = max([len(m["stiffness"].get("cos_N_per_m", [])) for m in ms] +
                    [len(m["stiffness"].get("sin_N_per_m", [])) for m in ms] + [0])
        self.ka = np.zeros((len(ms), order))
        self.kb = np.zeros((len(ms), order))
        for i, m in enumerate(ms):
            s = m["stiffness"]
            if s["kind"] == "table":
                self.tables[i] = (np.array(s["table_theta_rad"]), np.array(s["table_N_per_m"]))
            else:
                self.ka[i, :len(s["cos_N_per_m"])] = s["cos_N_per_m"]
                self.kb[i, :len(s["sin_N_per_m"])] = s["sin_N_per_m"]
        self.harm = np.arange(1, order + 1)
        self.in_dof = j["input"]["dof"]
        self.out_dof = j["output"]["dof"]
        self.t_out = j["output"]["torque_Nm"]
        self.torque = j["input"]["torque"]
        if self.torque["kind"] == "csv":
            data = np.genfromtxt(self.torque["file"], delimiter=",", names=True)
            self.csv = (data["time_s"], data["torque_Nm"])
        self.fastest_period = 2 * np.pi / self.omega_m.max()
        self.folder = folder

    def input_torque(self, t):
        T = self.torque
        if T["kind"] == "constant":
            return T["mean_Nm"]
        if T["kind"] == "sinusoidal":
            return T["mean_Nm"] + T["amplitude_Nm"] * np.sin(
                2 * np.pi * T["frequency_hz"] * t + T["phase_rad"])
        return np.interp(t, *self.csv)  # end values hold outside the series

    def at(self, t):
        """Everything that depends on t: g, h of every mesh, k(t), errors, rotating parts."""
        phi_s = self.omega_c * t
        phi = np.where(self.stage >= 0, phi_s[np.maximum(self.stage, 0)] if len(phi_s) else 0, 0)
        c, s = np.cos(phi), np.sin(phi)
        G = self.G[0] + self.G[1] * c + self.G[2] * s
        H = self.H[0] + self.H[1] * c + self.H[2] * s if self.has_twist else None
        theta = self.omega_m * t - 2 * np.pi * self.gamma
        ht = np.outer(theta, self.harm)
        k = self.kmean + (self.ka * np.cos(ht)).sum(1) + (self.kb * np.sin(ht)).sum(1)
        for i, (th, kt) in self.tables.items():
            k[i] = np.interp(theta[i] % (2 * np.pi), th, kt, period=2 * np.pi)
        e = (self.te_mean + self.te_amp * np.sin(theta + self.te_phase) + self.pe[:, 0] +
             self.pe[:, 1] * c + self.pe[:, 2] * s)
        Kr = self.K0
        Cr = self.C0
        for i, p in enumerate(phi_s):
            w = np.array([1, np.cos(p), np.sin(p), np.cos(2 * p), np.sin(2 * p)])
            Kr = Kr + np.tensordot(w, self.Krot[i], 1)
            Cr = Cr + np.tensordot(w, self.Crot[i], 1)
        cm = self.cmesh * k / self.kmean  # mesh damping scales with k(t)
        f = self.drag + G @ (k * e)
        f[self.in_dof] += self.input_torque(t)
        f[self.out_dof] += self.t_out
        return G, H, k, cm, e, Kr, Cr, f

    def matrices(self, t):
        """K(t), C(t), f(t) as dense arrays."""
        G, H, k, cm, e, Kr, Cr, f = self.at(t)
        K = Kr + (G * k) @ G.T
        if H is not None:
            K = K + (H * (k * self.twist)) @ H.T
        C = Cr + (G * cm) @ G.T + self.beta * K
        return K, C, f

    def rhs(self, t, y):
        """First-order form y = [q, v]: y' = [v, M^-1 (f - C v - K q)]."""
        n = self.n
        q, v = y[:n], y[n:]
        G, H, k, cm, e, Kr, Cr, f = self.at(t)
        Kq = Kr @ q + G @ (k * (G.T @ q))
        if H is not None:
            Kq += H @ (k * self.twist * (H.T @ q))
        Cv = Cr @ v + G @ (cm * (G.T @ v))
        if self.beta:
            Kv = Kr @ v + G @ (k * (G.T @ v))
            if H is not None:
                Kv += H @ (k * self.twist * (H.T @ v))
            Cv += self.beta * Kv
        return np.concatenate([v, self.Minv @ (f - Kq - Cv)])

    def jac(self, t, y):
        """d rhs / d y = [[0, I], [-M^-1 K(t), -M^-1 C(t)]] (the system is linear in y)."""
        n = self.n
        K, C, _ = self.matrices(t)
        J = np.zeros((2 * n, 2 * n))
        J[:n, n:] = np.eye(n)
        J[n:, :n] = -self.Minv @ K
        J[n:, n:] = -self.Minv @ C
        return J

    def mesh_force(self, m, t, q, v):
        """F_m(t) = k(t) (g.q - e) + c(t) g.v, as HyGear writes F_<mesh>_N (contact kept)."""
        G, _, k, cm, e, _, _, _ = self.at(t)
        return k[m] * (G[:, m] @ q - e[m]) + cm[m] * (G[:, m] @ v)

    def static_u0(self):
        """HyGear's initial state: the static equilibrium at t = 0 with mean stiffness, errors
        mean + position error (no amplitude term), the mean input torque and the output rotation
        held (its row and column replaced by the identity)."""
        n = self.n
        G = self.G[0] + self.G[1]  # phi = 0
        H = self.H[0] + self.H[1]
        K = self.K0.copy()
        for Kr in self.Krot:
            K += Kr[0] + Kr[1] + Kr[3]
        K += (G * self.kmean) @ G.T + (H * (self.kmean * self.twist)) @ H.T
        e = self.te_mean + self.pe[:, 0] + self.pe[:, 1]
        f = G @ (self.kmean * e)
        f[self.in_dof] += self.j["initial_static"]["input_torque_Nm"]
        h = self.j["initial_static"]["held_dof"]
        K[h, :] = 0
        K[:, h] = 0
        K[h, h] = 1
        f[h] = 0
        return np.linalg.solve(K, f)


def hygear_transient(hygear, case, out, duration, steps, sets):
    """One `hygear transient` run; returns (wall s, loop s or None, times, F_h3-h4, summary)."""
    stride = max(1, steps // SAMPLES_PER_PERIOD)
    cmd = [hygear, "transient", case, "-o", out, "--duration", repr(duration),
           "--steps-per-mesh-period", str(steps),
           "--set", "analyses.transient.output_stride=%d" % stride]
    for s in COMMON_SETS + sets:
        cmd += ["--set", s]
    wall, log = run(cmd)
    m = re.search(r"transient done: .* in ([0-9.eE+-]+) s", log)  # HyGear's own loop time
    loop = float(m.group(1)) if m else None
    data = np.genfromtxt(os.path.join(out, "transient_time_series.csv"), delimiter=",",
                         names=True, deletechars="")
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    return wall, loop, data["time_s"], data["F_h3-h4_N"], summary, data


def scipy_run(sys_, method, rtol, y0, t_end, t_eval, mesh):
    """solve_ivp on [0, t_end]; returns (wall s, F_mesh at t_eval, solver statistics)."""
    scale = np.concatenate([np.full(sys_.n, np.abs(y0[:sys_.n]).max()),
                            np.full(sys_.n, np.abs(y0[:sys_.n]).max() * sys_.omega_m.max())])
    kw = {"jac": sys_.jac} if method in ("Radau", "LSODA") else {}
    t0 = time.perf_counter()
    sol = solve_ivp(sys_.rhs, (0.0, t_end), y0, method=method, t_eval=t_eval, rtol=rtol,
                    atol=rtol * scale, **kw)
    n = sys_.n
    F = np.array([sys_.mesh_force(mesh, t, sol.y[:n, i], sol.y[n:, i])
                  for i, t in enumerate(sol.t)])
    wall = time.perf_counter() - t0
    if not sol.success:
        sys.exit("%s failed at rtol %g: %s" % (method, rtol, sol.message))
    return wall, F, {"nfev": sol.nfev, "njev": sol.njev, "nlu": sol.nlu}


def best_of(repeat, f):
    """Runs f() repeat times; returns (smallest wall time, last result)."""
    best, out = None, None
    for _ in range(repeat):
        out = f()
        best = out[0] if best is None else min(best, out[0])
    return best, out


def machine():
    cpu = platform.processor() or "?"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    load = " ".join("%.2f" % x for x in os.getloadavg())
    return cpu, os.cpu_count(), load


def git_state(root):
    try:
        head = subprocess.run(["git", "-C", root, "rev-parse", "--short", "HEAD"],
                              capture_output=True, text=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", root, "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True).stdout.strip().splitlines()
        return head, len(dirty)
    except OSError:
        return "?", 0


def variant(name, sets, args, tmp):
    """Export, reference, HyGear ladder, SciPy tolerance search and timings for one variant."""
    print("\n== %s ==" % name)
    exp = os.path.join(tmp, name + "-export")
    cmd = [args.hygear, "export", args.case, "-q", "-o", exp]
    for s in COMMON_SETS + sets:
        cmd += ["--set", s]
    run(cmd)
    S = System(exp)
    mesh = S.names.index(args.mesh)
    n = S.n
    # Initial state: computed from the exported matrices, checked against the exported u0
    # and, below, against HyGear's first time-series row.
    u0 = S.static_u0()
    u0_hy = mtx(exp, S.j["initial_static"]["u0"]).ravel()
    print("export: exact = %s, self-checks %s" % (S.j["exact"], ", ".join(
        "%s %.1e" % kv for kv in sorted(S.j["checks"].items()))))
    print("initial state: static equilibrium from the exported K, f; |u0 - u0_hygear| / |u0| = "
          "%.1e" % (np.linalg.norm(u0 - u0_hy) / np.linalg.norm(u0)))
    y0 = np.concatenate([u0, np.zeros(n)])
    T = S.fastest_period
    t_end = args.duration

    # HyGear at its default steps (the target) and finer, for the convergence check.
    runs = {}
    for steps in [DEFAULT_STEPS // 2, DEFAULT_STEPS, 2 * DEFAULT_STEPS, 4 * DEFAULT_STEPS,
                  16 * DEFAULT_STEPS]:
        runs[steps] = hygear_transient(args.hygear, args.case, os.path.join(tmp, name + "-hy"),
                                       t_end, steps, sets)
    # Comparison grid: the sample times k T / 16 before the end (the last step of a run may be
    # shortened to end at the duration); every HyGear run's rows are picked on it.
    t_all = runs[DEFAULT_STEPS][2]
    t_grid = t_all[t_all < t_end - 1e-6 * T]

    def on_grid(t, F):
        i = np.searchsorted(t, t_grid - 1e-6 * T)
        assert np.all(np.abs(t[i] - t_grid) < 1e-6 * T), "HyGear rows off the comparison grid"
        return F[i]

    runs = {k: (r[0], r[1], t_grid, on_grid(r[2], r[3]), r[4]) for k, r in runs.items()}
    F0 = S.mesh_force(mesh, 0.0, u0, np.zeros(n))
    print("t = 0: F_%s from u0 %.6f N, HyGear's first row %.6f N (rel. diff %.1e)"
          % (args.mesh, F0, runs[DEFAULT_STEPS][3][0],
             abs(F0 - runs[DEFAULT_STEPS][3][0]) / abs(F0)))

    # Reference: Radau at rtol 1e-10 on the same sample times.
    t_ref0 = time.perf_counter()
    _, F_ref, st = scipy_run(S, "Radau", 1e-10, y0, t_end, t_grid, mesh)
    print("reference: Radau rtol 1e-10 (%.1f s, %d f-evals); samples: %d over [0, %g] s "
          "(%d per period %.4g ms of the fastest mesh, %s)"
          % (time.perf_counter() - t_ref0, st["nfev"], len(t_grid), t_end, SAMPLES_PER_PERIOD,
             1e3 * T, S.names[int(np.argmax(S.omega_m))]))
    scale = np.abs(F_ref).max()

    def err(F):
        return np.abs(F - F_ref).max()

    print("HyGear convergence to the SciPy reference (max |F - F_ref| over the window, "
          "max |F_ref| = %.4g N):" % scale)
    for steps, r in runs.items():
        print("  %5d steps/period  dt %.3e s  error %.3e N (%.2e relative)"
              % (steps, T / steps, err(r[3]), err(r[3]) / scale))
    target = err(runs[DEFAULT_STEPS][3])
    print("target error (HyGear at %d steps/period): %.3e N" % (DEFAULT_STEPS, target))

    rows = []
    wall, res = best_of(args.repeat, lambda: hygear_transient(
        args.hygear, args.case, os.path.join(tmp, name + "-hy"), t_end, DEFAULT_STEPS, sets))
    summ = res[4]["dynamic"]
    rows.append(("HyGear transient (process)", "%d steps/period (%d steps, %.1f us/step), %s/%s" % (
        DEFAULT_STEPS, summ["steps"], 1e6 * wall / summ["steps"], summ.get("integrator"),
        summ.get("strategy_used", summ.get("strategy", "?"))),
        err(on_grid(res[2], res[3])), wall, res[1]))
    # HyGear's fixed cost: the same process for one step (start, case, set-up, static, files).
    one, _ = best_of(args.repeat, lambda: hygear_transient(
        args.hygear, args.case, os.path.join(tmp, name + "-hy"), T / DEFAULT_STEPS,
        DEFAULT_STEPS, sets))
    # SciPy: the loosest rtol of the ladder 1e-3, 10^-3.25, ... that reaches the target.
    for method in args.methods:
        found = None
        for i in range(0, 29):
            rtol = 10 ** (-3 - 0.25 * i)
            _, F, _ = scipy_run(S, method, rtol, y0, t_end, t_grid, mesh)
            if err(F) <= target:
                found = rtol
                break
        if found is None:
            rows.append(("scipy " + method, "no rtol >= 1e-10 reached the target", np.nan,
                         np.nan, None))
            continue
        wall, res = best_of(args.repeat,
                            lambda: scipy_run(S, method, found, y0, t_end, t_grid, mesh))
        rows.append(("scipy " + method, "rtol %.2e, atol rtol*scale, %d f-evals%s" % (
            found, res[2]["nfev"], ", %d jac" % res[2]["njev"] if res[2]["njev"] else ""),
            err(res[1]), wall, None))
    hy = rows[0][3]
    print("\n%-28s %-52s %11s %10s %8s" % ("method", "setting", "error [N]", "wall [s]",
                                            "ratio"))
    for r in rows:
        print("%-28s %-52s %11.3e %10.3f %8.2f" % (r[0], r[1], r[2], r[3], r[3] / hy))
    if rows[0][4] is not None:  # the log prints the loop time to 3 digits
        print("%-28s %-52s %11s %10.4f %8.2f" % ("  HyGear's own loop time", "(log line 'transient "
                                               "done: ... in X s')", "", rows[0][4],
                                               rows[0][4] / hy))
    print("%-28s %-52s %11s %10.3f %8.2f" % ("  HyGear process, 1 step", "(fixed cost: start, "
                                             "read, set-up, static, files)", "", one, one / hy))
    print("ratio = wall time / HyGear process wall time (> 1: slower than HyGear); SciPy times "
          "are solve_ivp + the force evaluation, without reading the export")
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--hygear", default="build/bin/hygear")
    ap.add_argument("--case", default="cases/wtg-1.5mw")
    ap.add_argument("--mesh", default="h3-h4", help="mesh whose force measures the accuracy")
    ap.add_argument("--duration", type=float, default=1.0, help="window [s] from t = 0")
    ap.add_argument("--repeat", type=int, default=3, help="timings: best of this many runs")
    ap.add_argument("--methods", default="RK45,Radau,LSODA")
    ap.add_argument("--variants", default="varying,constant")
    args = ap.parse_args()
    args.methods = args.methods.split(",")
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    head, dirty = git_state(root)
    cpu, cores, load = machine()
    _, version = run([args.hygear, "--version"])
    print("HyGear against SciPy on the same equations (tests/benchmarks/scipy_peer.py)")
    print("  case %s, window [0, %g] s, contact loss off, mesh force F_%s_N"
          % (args.case, args.duration, args.mesh))
    print("  script's tree: commit %s (%d tracked files modified in the working tree)"
          % (head, dirty))
    exe = shutil.which(args.hygear) or args.hygear
    print("  hygear binary: %s (%s, built %s); a build reflects its tree at build time"
          % (exe, version.strip(), time.strftime("%Y-%m-%d %H:%M:%S",
                                                time.localtime(os.path.getmtime(exe)))))
    print("  machine: %s, %d cores; load average %s (1/5/15 min, at start)" % (cpu, cores, load))
    print("  python %s, numpy %s, scipy %s" % (platform.python_version(), np.__version__,
                                               scipy.__version__))
    tmp = tempfile.mkdtemp(prefix="hygear-scipy-")
    try:
        variants = {"varying": [], "constant": ["%s=%s" % (k, CONSTANT) for k in STIFFNESS_KEYS]}
        for name in args.variants.split(","):
            variant({"varying": "time-varying mesh stiffness",
                     "constant": "constant mesh stiffness"}[name].replace(" ", "-"),
                    variants[name], args, tmp)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print("\nload average at the end: %s" % " ".join("%.2f" % x for x in os.getloadavg()))


if __name__ == "__main__":
    main()
