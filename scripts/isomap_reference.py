#!/usr/bin/env python3
"""Independent ISOMAP check for `manimo embed`.

Runs scikit-learn's Isomap(metric='precomputed', n_neighbors=K, n_components=d) on the
distance matrix that `manimo embed --distances D.csv` exported, and compares the result with
the coordinates `manimo embed --coords Y.csv` wrote: relative Procrustes error
|A - B R|_F / |A|_F after centring both (A = scikit-learn's, B = manimo's, R the best
rotation/reflection; no scaling). scikit-learn's k-NN graph uses K neighbours excluding the
sample itself, symmetrised as an undirected graph, as manimo does.

With --holdout NAME --projected P.csv it checks the out-of-sample projection instead: D.csv
holds all clips, Y.csv the coordinates of every clip but NAME, P.csv manimo's projection of
NAME (core/embed/projection.h). scikit-learn fits on D without NAME and transforms NAME's row
(Isomap.transform); manimo's projection, moved by the rotation that aligns Y.csv with the
fit, must land on scikit-learn's: "projection_error" = distance / |fit|_F * sqrt(n).

Prints one JSON line: {"sklearn", "n", "neighbors", "dims", "procrustes_error",
"max_abs_diff_after_alignment"[, "projection_error"]}. Exit codes: 0 ok (error < --tolerance), 1 error too large
or bad input, 77 skipped (scikit-learn or numpy missing), printed as "SKIPPED: ...".
"""
import argparse
import csv
import json
import sys


def read_matrix(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    names = [r[0] for r in body]
    values = [[float(x) for x in r[1:]] for r in body]
    return header, names, values


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("distances", help="D.csv from manimo embed --distances")
    ap.add_argument("coords", help="Y.csv from manimo embed --coords")
    ap.add_argument("--neighbors", type=int, required=True)
    ap.add_argument("--dims", type=int, default=2)
    ap.add_argument("--tolerance", type=float, default=1e-3)
    ap.add_argument("--holdout", help="name of the clip left out of the fit")
    ap.add_argument("--projected", help="CSV with manimo's projection of the held-out clip")
    args = ap.parse_args()
    try:
        import numpy as np
        import sklearn
        from sklearn.manifold import Isomap
    except ImportError as e:
        print(f"SKIPPED: scikit-learn is not available to {sys.executable} ({e})")
        return 77

    _, dnames, d = read_matrix(args.distances)
    _, ynames, y = read_matrix(args.coords)
    d = np.array(d)
    held = None
    if args.holdout:
        if args.holdout not in dnames or not args.projected:
            print("error: --holdout needs a clip named in D.csv and --projected P.csv")
            return 1
        h = dnames.index(args.holdout)
        keep = [i for i in range(len(dnames)) if i != h]
        held = d[h, keep][None, :]
        d = d[np.ix_(keep, keep)]
        dnames = [dnames[i] for i in keep]
    if dnames != ynames:
        print("error: D.csv and Y.csv name different clips")
        return 1
    ours = np.array(y)
    iso = Isomap(n_neighbors=args.neighbors, n_components=args.dims, metric="precomputed")
    ref = iso.fit_transform(d)

    a = ref - ref.mean(axis=0)
    b = ours - ours.mean(axis=0)
    u, _, vt = np.linalg.svd(b.T @ a)
    r = u @ vt
    err = float(np.linalg.norm(a - b @ r) / np.linalg.norm(a))
    out = {
        "sklearn": sklearn.__version__,
        "n": int(d.shape[0]),
        "neighbors": args.neighbors,
        "dims": args.dims,
        "procrustes_error": err,
        "max_abs_diff_after_alignment": float(np.abs(a - b @ r).max()),
    }
    ok = err < args.tolerance
    if held is not None:
        ref_p = iso.transform(held)[0]
        _, _, p = read_matrix(args.projected)
        ours_p = (np.array(p[0]) - ours.mean(axis=0)) @ r + ref.mean(axis=0)
        perr = float(np.linalg.norm(ours_p - ref_p) / np.linalg.norm(a) * np.sqrt(len(a)))
        out["projection_error"] = perr
        ok = ok and perr < args.tolerance
    print(json.dumps(out))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
