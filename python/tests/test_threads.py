"""The solve releases the GIL: Python threads run while it solves."""

import threading
import time

import numpy as np

import lmi_dsl


def _hurwitz(n=14, seed=1):
    rng = np.random.default_rng(seed)
    M = rng.standard_normal((n, n))
    return M - (np.linalg.eigvals(M).real.max() + 1.0) * np.eye(n)


SPEC = "data A : n x n\nvar P : sym(n)\nsubject to\n  P >= I\n  A' * P + P * A <= -I\nminimize trace(P)\n"


def test_python_threads_run_during_a_solve(monkeypatch):
    A = _hurwitz()
    native = lmi_dsl._native.solve_json
    window = {}

    def timed(*args):
        window["start"] = time.perf_counter()
        try:
            return native(*args)
        finally:
            window["end"] = time.perf_counter()

    monkeypatch.setattr(lmi_dsl._native, "solve_json", timed)
    box = {}
    th = threading.Thread(target=lambda: box.update(r=lmi_dsl.solve(SPEC, data={"A": A})))
    # The longest pause of a Python loop while the other thread solves: with
    # the GIL held through the native call it would last the whole call.
    stamps = []
    th.start()
    while th.is_alive():
        stamps.append(time.perf_counter())
    th.join()
    assert box["r"]["certified"]
    start, end = window["start"], window["end"]
    inside = [t for t in stamps if start <= t <= end]
    longest = max(np.diff([start] + inside + [end]))
    native_s = end - start
    print(f"native call {native_s:.3f} s: {len(inside)} loop iterations inside it, "
          f"longest pause {longest * 1e3:.1f} ms")
    assert native_s > 0.05, "the solve is too short to tell"
    assert longest < 0.5 * native_s
    assert len(inside) > 100
