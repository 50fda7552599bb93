"""Solves of the specs in specs/ with NumPy data, checked with NumPy."""

import json
import pathlib

import numpy as np
import pytest

import lmi_dsl
from conftest import DATA, SPECS, load_json_matrices, load_text_matrix

A_STABLE = load_text_matrix(DATA / "lyapunov_stable.csv")
A_UNSTABLE = load_text_matrix(DATA / "lyapunov_unstable.csv")


def test_lyapunov_certificate_checked_with_numpy():
    r = lmi_dsl.solve(SPECS / "lyapunov.lmi", data={"A": A_STABLE})
    assert r["status"] == "solved"
    assert r["certified"] is True
    assert isinstance(r["verified"], bool)
    P = r["variables"]["P"]
    assert isinstance(P, np.ndarray) and P.shape == (2, 2)
    assert np.allclose(P, P.T, atol=1e-9)
    # P > 0 and A'P + PA < 0, with the default margin eps = 1e-6 (to the
    # check's relative tolerance).
    assert np.linalg.eigvalsh(P).min() > 0.9e-6
    lyap = A_STABLE.T @ P + P @ A_STABLE
    assert np.linalg.eigvalsh((lyap + lyap.T) / 2).max() < -0.9e-6
    # The checks are those of `lmi solve --json`: one per constraint, passed.
    assert len(r["checks"]) == 2
    assert all(c["passed"] for c in r["checks"])
    for key in ("parse", "bind", "compile", "solve", "check", "verify"):
        assert r["timings"][key] >= 0.0, key
    assert r.status == r["status"]  # attribute access


def test_lyapunov_unstable_is_proven_infeasible():
    assert np.linalg.eigvals(A_UNSTABLE).real.max() > 0
    r = lmi_dsl.solve(str(SPECS / "lyapunov.lmi"), data={"A": A_UNSTABLE})
    assert r["status"] == "infeasible"
    assert r["certified"] is True
    assert r["infeasibility"]["passed"] is True


def test_json_content_matches_keys_of_the_cli():
    r = lmi_dsl.solve(SPECS / "lyapunov.lmi", data={"A": A_STABLE})
    for key in (
        "status",
        "certified",
        "verified",
        "verification",
        "variables",
        "outputs",
        "checks",
        "dual",
        "infeasibility",
        "failures",
        "notes",
        "scaling",
        "attempts",
        "kkt",
        "iterations",
        "residuals",
        "timings",
        "size",
        "warnings",
        "reductions",
    ):
        assert key in r, key


def test_lqr_riccati_and_gain():
    d = load_json_matrices(DATA / "lqr_double_integrator.json")
    r = lmi_dsl.solve(SPECS / "lqr.lmi", data=d)
    assert r["status"] == "solved" and r["certified"]
    A, B, Q, R = d["A"], d["B"], d["Q"], d["R"]
    P = r["variables"]["P"]
    # The stabilising Riccati solution: A'P + PA - P B R^-1 B'P + Q = 0.
    res = A.T @ P + P @ A - P @ B @ np.linalg.solve(R, B.T) @ P + Q
    assert np.abs(res).max() < 1e-5 * max(1.0, np.abs(P).max())
    assert np.isclose(r["objective"], np.trace(P), rtol=1e-7)
    K = r["outputs"]["K"]
    assert K.shape == (1, 2)
    assert np.allclose(K, np.linalg.solve(R, B.T @ P), rtol=1e-8, atol=1e-10)
    # u = -K x stabilises.
    assert np.linalg.eigvals(A - B @ K).real.max() < 0
    # Known answer for the double integrator with Q = I, R = 1.
    s3 = np.sqrt(3.0)
    assert np.allclose(P, [[s3, 1.0], [1.0, s3]], atol=1e-5)


def test_spec_as_text_and_data_as_a_file_path():
    text = (SPECS / "lyapunov.lmi").read_text()
    r = lmi_dsl.solve(text, data={"A": str(DATA / "lyapunov_stable.csv")})
    assert r["status"] == "solved" and r["certified"]
    r2 = lmi_dsl.solve(text, data={"A": A_STABLE.tolist()})
    assert np.allclose(r["variables"]["P"], r2["variables"]["P"], atol=1e-9)
    # A file of named matrices: each name picks its entry.
    names = ["A", "B", "Q", "R"]
    path = DATA / "lqr_double_integrator.json"
    r3 = lmi_dsl.solve(SPECS / "lqr.lmi", data={n: path for n in names})
    assert r3["certified"]


def test_fortran_order_and_integer_arrays_are_read_as_matrices():
    r1 = lmi_dsl.solve(SPECS / "lyapunov.lmi", data={"A": np.asfortranarray(A_STABLE)})
    r2 = lmi_dsl.solve(SPECS / "lyapunov.lmi", data={"A": A_STABLE.astype(np.int64)})
    r3 = lmi_dsl.solve(SPECS / "lyapunov.lmi", data={"A": A_STABLE.astype(np.float32)})
    for r in (r1, r2, r3):
        assert r["certified"]
        assert np.allclose(r["variables"]["P"], r1["variables"]["P"], atol=1e-9)


DECAY_SPEC = """
data A : n x n
param alpha = 0
var P : sym(n)
subject to
  P >= I
  A' * P + P * A + 2 * alpha * P <= 0
"""


def test_params_override_the_spec():
    # The decay rate of A_STABLE is 1 (eigenvalues -1 and -3).
    rate = -np.linalg.eigvals(A_STABLE).real.max()
    assert np.isclose(rate, 1.0)
    ok = lmi_dsl.solve(DECAY_SPEC, data={"A": A_STABLE}, params={"alpha": 0.5})
    assert ok["status"] == "solved" and ok["certified"]
    P = ok["variables"]["P"]
    m = A_STABLE.T @ P + P @ A_STABLE + 2 * 0.5 * P
    assert np.linalg.eigvalsh((m + m.T) / 2).max() < 1e-6
    bad = lmi_dsl.solve(DECAY_SPEC, data={"A": A_STABLE}, params={"alpha": 2.0})
    assert bad["status"] == "infeasible" and bad["certified"]


def test_bisection_brackets_the_decay_rate():
    A = load_text_matrix(DATA / "decay_rate_A.csv")
    rate = -np.linalg.eigvals(A).real.max()
    r = lmi_dsl.solve(SPECS / "decay_rate.lmi", data={"A": A}, verify="check")
    b = r["bisection"]
    assert b["certified"] and b["converged"]
    lo, hi = b["bracket"]
    assert lo <= rate + 1e-6 and rate - 1e-6 <= hi
    assert hi - lo <= 1e-4 * max(1.0, rate)
    P = b["feasible_end"]["report"]["variables"]["P"]
    assert isinstance(P, np.ndarray)
    assert np.linalg.eigvalsh(P).min() >= 1 - 1e-6


def test_max_volume_ellipsoid_outputs():
    r = lmi_dsl.solve(SPECS / "max_volume_ellipsoid.lmi")
    assert r["certified"]
    B = r["variables"]["B"]
    d = r["variables"]["d"]
    # The Steiner inellipse: centre (1/3, 1/3), det B = 1 / (6 sqrt 3).
    assert np.allclose(d.ravel(), [1 / 3, 1 / 3], atol=1e-5)
    assert np.isclose(np.linalg.det(B), 1 / (6 * np.sqrt(3)), rtol=1e-5)
    assert np.isclose(r["objective"], np.log(np.linalg.det(B)), atol=1e-6)
    assert np.isclose(r["outputs"]["area"][0, 0], np.pi * np.linalg.det(B), rtol=1e-6)


def test_check_and_expand():
    c = lmi_dsl.check(SPECS / "lyapunov.lmi")
    assert c["variables"] == {"P": "n x n"}  # as `lmi check` prints it
    assert c["data"] == {"A": "n x n"}
    assert c["dims_from_data"] == ["n"]
    assert c["objective"] == "feasibility"
    assert c["constraints"] == 2
    assert "bound" not in c
    bound = lmi_dsl.check(SPECS / "lyapunov.lmi", data={"A": A_STABLE})
    assert bound["bound"]["unknowns"] == 3  # sym(2)
    text = lmi_dsl.expand(SPECS / "lyapunov.lmi")
    assert "subject to" in text
    # The expanded program is a spec too, with the same solution.
    r = lmi_dsl.solve(text, data={"A": A_STABLE})
    assert r["certified"]


def test_warnings_are_reported(recwarn):
    text = "var x : scalar\nvar unused : scalar\nsubject to\n  x >= 1\nminimize x\n"
    r = lmi_dsl.solve(text)
    assert r["certified"] and np.isclose(r["objective"], 1.0, atol=1e-6)
    assert any("unused" in w for w in r["warnings"])
    assert any(issubclass(w.category, lmi_dsl.LmiWarning) for w in recwarn.list)
