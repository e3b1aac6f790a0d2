#!/usr/bin/env python3
"""Exact and landmark ISOMAP on swiss rolls: `manimo embed --from-distances` beside
scikit-learn's Isomap(metric='precomputed') on the very same matrices.

For each n: X = sklearn.datasets.make_swiss_roll(n, random_state=0), D = SciPy cdist(X, X)
saved as float64 .npy. Manimo: `manimo embed --from-distances D.npy --coords Y.csv
--neighbors K --json` (its own stage timings, plus the child's wall and CPU time around the
whole command). scikit-learn: Isomap(n_neighbors=K, n_components=2,
metric='precomputed').fit_transform(D) on D already in memory (wall: perf_counter, CPU:
process_time). Agreement: relative Procrustes error |A - B R|_F / |A|_F after centring, R the
best rotation/reflection (no scaling). Ratios are reference time / Manimo time, for the
ISOMAP stages (graph + geodesic + mds, what fit_transform does) and for the whole command
(load + write too). The cost exponent is the least-squares slope of log(time) over log(n).
Each side runs --repeats times (default 3), the two alternating so neither always meets the
memory the other has just freed, and each figure is that side's fastest run (wall and CPU
separately): on a shared machine the fastest run is the one least disturbed by the others.
Landmark ISOMAP: `--landmarks M` on the largest exact n (error against exact ISOMAP) and on
`--landmark-n` points given as coordinates (`--from-points`; error against the unrolled
roll, since the exact n x n matrix would not fit).

usage: swiss_roll.py MANIMO OUT_DIR [--sizes 500,1000,2000,4000] [--neighbors 8]
                     [--landmarks 200] [--landmark-n 20000] [--repeats 3]
Prints one JSON object. Exit 77 with "SKIPPED: ..." without NumPy/SciPy/scikit-learn.
"""
import argparse
import json
import math
import os
import resource
import subprocess
import sys
import time


def child_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def run_manimo(cmd):
    w0, c0 = time.perf_counter(), child_cpu()
    p = subprocess.run(cmd, capture_output=True, text=True)
    wall, cpu = time.perf_counter() - w0, child_cpu() - c0
    if p.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed: {p.stderr.strip()}")
    stages = json.loads(p.stdout.strip().splitlines()[-1])
    return stages, wall, cpu


def fastest(repeats, cmd):
    """run_manimo `repeats` times: the stages of the fastest run, the fastest wall and CPU time."""
    runs = [run_manimo(cmd) for _ in range(max(1, repeats))]
    return min(runs, key=lambda r: r[1])[0], min(r[1] for r in runs), min(r[2] for r in runs)


def read_coords(np, path):
    return np.loadtxt(path, delimiter=",", skiprows=1)[:, 1:]


def procrustes(np, a, b):
    a = a - a.mean(axis=0)
    b = b - b.mean(axis=0)
    u, _, vt = np.linalg.svd(b.T @ a)
    return float(np.linalg.norm(a - b @ (u @ vt)) / np.linalg.norm(a))


def slope(np, ns, ts):
    ok = [(n, t) for n, t in zip(ns, ts) if t and t > 0]
    if len(ok) < 2:
        return None
    x = np.log([n for n, _ in ok])
    y = np.log([t for _, t in ok])
    return float(np.polyfit(x, y, 1)[0])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("manimo")
    ap.add_argument("out")
    ap.add_argument("--sizes", default="500,1000,2000,4000")
    ap.add_argument("--neighbors", type=int, default=8)
    ap.add_argument("--landmarks", type=int, default=200)
    ap.add_argument("--landmark-n", type=int, default=20000)
    ap.add_argument("--repeats", type=int, default=3)
    a = ap.parse_args()
    try:
        import numpy as np
        import sklearn
        from scipy.spatial.distance import cdist
        from sklearn.datasets import make_swiss_roll
        from sklearn.manifold import Isomap
    except ImportError as e:
        print(f"SKIPPED: numpy/scipy/scikit-learn not available to {sys.executable} ({e}); "
              "Debian: apt-get install python3-sklearn, run with /usr/bin/python3")
        return 77
    os.makedirs(a.out, exist_ok=True)
    k = a.neighbors
    report = {"neighbors": k, "sklearn": sklearn.__version__, "repeats": a.repeats, "sizes": [],
              "load_average": os.getloadavg()}
    largest = None
    for n in [int(s) for s in a.sizes.split(",") if s]:
        x, _ = make_swiss_roll(n, random_state=0)
        d = cdist(x, x)
        d_path = os.path.join(a.out, f"swiss_{n}.npy")
        y_path = os.path.join(a.out, f"swiss_{n}_manimo.csv")
        np.save(d_path, d)
        runs, sk = [], []
        for _ in range(max(1, a.repeats)):
            runs.append(run_manimo([a.manimo, "embed", "--from-distances", d_path, "--coords", y_path,
                                    "--neighbors", str(k), "--json"]))
            w0, c0 = time.perf_counter(), time.process_time()
            ys = Isomap(n_neighbors=k, n_components=2, metric="precomputed").fit_transform(d)
            sk.append((time.perf_counter() - w0, time.process_time() - c0))
        ym = read_coords(np, y_path)
        sk_wall, sk_cpu = min(t[0] for t in sk), min(t[1] for t in sk)
        stages = min(runs, key=lambda r: r[0]["graph"] + r[0]["geodesic"] + r[0]["mds"])[0]
        wall, cpu = min(r[1] for r in runs), min(r[2] for r in runs)
        iso_cpu = min(r[0]["cpu"]["graph"] + r[0]["cpu"]["geodesic"] + r[0]["cpu"]["mds"] for r in runs)
        iso_wall = stages["graph"] + stages["geodesic"] + stages["mds"]
        row = {"n": n, "manimo_stages": stages, "manimo_isomap_wall_s": iso_wall, "manimo_isomap_cpu_s": iso_cpu,
               "manimo_command_wall_s": wall, "manimo_command_cpu_s": cpu,
               "sklearn_wall_s": sk_wall, "sklearn_cpu_s": sk_cpu,
               "ratio_isomap_wall": sk_wall / iso_wall, "ratio_isomap_cpu": sk_cpu / iso_cpu,
               "ratio_command_wall": sk_wall / wall, "procrustes": procrustes(np, ys, ym),
               "runs": [{"stages": r[0], "command_wall_s": r[1], "command_cpu_s": r[2]} for r in runs],
               "sklearn_runs": [{"wall_s": t[0], "cpu_s": t[1]} for t in sk]}
        report["sizes"].append(row)
        print(f"n={n}: manimo ISOMAP {iso_wall:.3f} s (CPU {iso_cpu:.3f} s), command {wall:.3f} s; "
              f"scikit-learn {sk_wall:.3f} s (CPU {sk_cpu:.3f} s); ratio {row['ratio_isomap_wall']:.1f}x "
              f"(CPU {row['ratio_isomap_cpu']:.1f}x); Procrustes {row['procrustes']:.2e}", file=sys.stderr)
        largest = (n, d_path, ym)
        del d
    ns = [r["n"] for r in report["sizes"]]
    report["exponent_manimo"] = slope(np, ns, [r["manimo_isomap_cpu_s"] for r in report["sizes"]])
    report["exponent_sklearn"] = slope(np, ns, [r["sklearn_cpu_s"] for r in report["sizes"]])

    if largest and a.landmarks > 0:
        n, d_path, exact = largest
        y_path = os.path.join(a.out, f"swiss_{n}_landmarks.csv")
        stages, wall, cpu = fastest(a.repeats, [a.manimo, "embed", "--from-distances", d_path, "--coords", y_path,
                                                "--neighbors", str(k), "--landmarks", str(a.landmarks), "--json"])
        report["landmarks_vs_exact"] = {"n": n, "landmarks": a.landmarks, "command_wall_s": wall,
                                        "command_cpu_s": cpu, "stages": stages,
                                        "procrustes_vs_exact": procrustes(np, exact, read_coords(np, y_path))}
    if a.landmark_n > 0 and a.landmarks > 0:
        n = a.landmark_n
        x, t = make_swiss_roll(n, random_state=0)
        x_path = os.path.join(a.out, f"swiss_points_{n}.npy")
        y_path = os.path.join(a.out, f"swiss_points_{n}_landmarks.csv")
        np.save(x_path, x)
        stages, wall, cpu = fastest(a.repeats, [a.manimo, "embed", "--from-points", x_path, "--coords", y_path,
                                                "--neighbors", str(k), "--landmarks", str(a.landmarks), "--json"])
        # The unrolled sheet: arc length of the spiral r = t at angle t, and the height.
        arc = 0.5 * (t * np.sqrt(1 + t * t) + np.arcsinh(t))
        truth = np.column_stack([arc, x[:, 1]])
        report["landmarks_large"] = {"n": n, "landmarks": a.landmarks, "command_wall_s": wall,
                                     "command_cpu_s": cpu, "stages": stages,
                                     "procrustes_vs_unrolled": procrustes(np, truth, read_coords(np, y_path))}
        print(f"landmark ISOMAP n={n}, M={a.landmarks}: {wall:.2f} s (CPU {cpu:.2f} s), Procrustes vs unrolled "
              f"{report['landmarks_large']['procrustes_vs_unrolled']:.3g}", file=sys.stderr)
    print(json.dumps(report))
    return 0


if __name__ == "__main__":
    sys.exit(main())
