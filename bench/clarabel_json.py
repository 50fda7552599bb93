#!/usr/bin/env python3
"""Solve one problem written by `lmi sdpa FILE --clarabel-json OUT` with the
Python Clarabel wheel, with the settings stored in the file (the ones `lmi`
would use: same tolerances, same direct_solve_method, ...).

    python3 clarabel_json.py OUT.json [--kkt auto|qdldl|faer]

Prints one JSON line: status, iterations, objective, solve_time (Clarabel's
own, setup excluded), wall (DefaultSolver(...) + solve(): setup included, the
same span as lmi's `solve` timing), linear solver name and threads.
Reading the JSON and building the scipy matrices are not timed.
"""
import json
import sys
import time

import clarabel
import numpy as np
from scipy import sparse

CONES = {
    "ZeroConeT": clarabel.ZeroConeT,
    "NonnegativeConeT": clarabel.NonnegativeConeT,
    "SecondOrderConeT": clarabel.SecondOrderConeT,
    "PSDTriangleConeT": clarabel.PSDTriangleConeT,
}


def csc(d):
    return sparse.csc_matrix(
        (np.array(d["nzval"], dtype=float), np.array(d["rowval"]), np.array(d["colptr"])),
        shape=(d["m"], d["n"]),
    )


def cone(c):
    ((name, dim),) = c.items()
    return CONES[name](dim)


def main():
    path = sys.argv[1]
    kkt = sys.argv[3] if len(sys.argv) > 3 and sys.argv[2] == "--kkt" else None
    with open(path) as f:
        d = json.load(f)
    P, A = csc(d["P"]), csc(d["A"])
    q, b = np.array(d["q"], dtype=float), np.array(d["b"], dtype=float)
    cones = [cone(c) for c in d["cones"]]
    s = clarabel.DefaultSettings()
    for k, v in d["settings"].items():
        if k == "time_limit" and v >= 1e300:
            v = float("inf")
        try:
            setattr(s, k, v)
        except (AttributeError, TypeError):
            pass
    if kkt:
        s.direct_solve_method = kkt
    s.verbose = False
    t0 = time.perf_counter()
    solver = clarabel.DefaultSolver(P, q, A, b, cones, s)
    sol = solver.solve()
    wall = time.perf_counter() - t0
    info = solver.info() if callable(getattr(solver, "info", None)) else None
    lin = getattr(info, "linsolver", None) if info is not None else None
    print(
        json.dumps(
            {
                "status": str(sol.status),
                "iterations": sol.iterations,
                "objective": sol.obj_val,
                "solve_time": sol.solve_time,
                "wall": wall,
                "kkt": getattr(lin, "name", ""),
                "threads": getattr(lin, "threads", 0),
            }
        )
    )


if __name__ == "__main__":
    main()
