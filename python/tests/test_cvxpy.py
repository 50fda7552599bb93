"""The same problems in CVXPY (with Clarabel) and as .lmi specs: the same
optimal values. Skipped, with the reason printed, where CVXPY is missing."""

import numpy as np
import pytest

import lmi_dsl
from conftest import DATA, SPECS, load_json_matrices, load_text_matrix

try:
    import cvxpy as cp
except ImportError as e:  # missing, or installed without a working solver stack
    pytest.skip(f"cvxpy cannot be imported ({e}); pip install cvxpy", allow_module_level=True)


def _clarabel():
    if "CLARABEL" not in cp.installed_solvers():
        pytest.skip(f"cvxpy has no Clarabel solver (installed: {cp.installed_solvers()})")
    return cp.CLARABEL


def test_lqr_same_optimum_as_cvxpy():
    solver = _clarabel()
    d = load_json_matrices(DATA / "lqr_double_integrator.json")
    A, B, Q, R = d["A"], d["B"], d["Q"], d["R"]
    n = A.shape[0]
    P = cp.Variable((n, n), symmetric=True)
    M = cp.bmat([[A.T @ P + P @ A + Q, P @ B], [B.T @ P, R]])
    prob = cp.Problem(cp.Maximize(cp.trace(P)), [(M + M.T) / 2 >> 0])
    prob.solve(solver=solver)
    assert prob.status == cp.OPTIMAL

    r = lmi_dsl.solve(SPECS / "lqr.lmi", data=d)
    assert r["certified"]
    print(f"LQR trace(P): cvxpy {prob.value:.10f}, lmi_dsl {r['objective']:.10f}")
    assert np.isclose(r["objective"], prob.value, rtol=1e-6, atol=1e-7)
    assert np.allclose(r["variables"]["P"], P.value, atol=1e-5)


def test_hinf_norm_same_optimum_as_cvxpy():
    solver = _clarabel()
    rng = np.random.default_rng(7)
    n, m, p = 4, 2, 2
    M = rng.standard_normal((n, n))
    A = M - (np.linalg.eigvals(M).real.max() + 0.5) * np.eye(n)
    B = rng.standard_normal((n, m))
    C = rng.standard_normal((p, n))
    D = 0.1 * rng.standard_normal((p, m))

    P = cp.Variable((n, n), symmetric=True)
    g = cp.Variable()
    K = cp.bmat(
        [
            [A.T @ P + P @ A, P @ B, C.T],
            [B.T @ P, -g * np.eye(m), D.T],
            [C, D, -g * np.eye(p)],
        ]
    )
    eps = 1e-6
    prob = cp.Problem(cp.Minimize(g), [P >> eps * np.eye(n), (K + K.T) / 2 << 0])
    prob.solve(solver=solver)
    assert prob.status == cp.OPTIMAL

    r = lmi_dsl.solve(SPECS / "bounded_real.lmi", data={"A": A, "B": B, "C": C, "D": D})
    assert r["certified"]
    # The H-infinity norm on a frequency grid bounds the optimum from below.
    w = np.logspace(-3, 3, 4000)
    peak = max(
        np.linalg.norm(C @ np.linalg.solve(1j * wi * np.eye(n) - A, B) + D, 2) for wi in w
    )
    print(f"H-inf gamma: cvxpy {prob.value:.8f}, lmi_dsl {r['objective']:.8f}, grid peak {peak:.8f}")
    assert np.isclose(r["objective"], prob.value, rtol=1e-5)
    assert r["objective"] >= peak * (1 - 1e-6)
    assert r["objective"] <= peak * (1 + 1e-3)


def test_max_volume_ellipsoid_same_optimum_as_cvxpy():
    solver = _clarabel()
    Bv = cp.Variable((2, 2), symmetric=True)
    dv = cp.Variable(2)
    sides = [(np.array([-1.0, 0.0]), 0.0), (np.array([0.0, -1.0]), 0.0), (np.array([1.0, 1.0]), 1.0)]
    cons = [cp.norm(Bv @ a, 2) <= b - a @ dv for a, b in sides]
    prob = cp.Problem(cp.Maximize(cp.log_det(Bv)), cons)
    prob.solve(solver=solver)
    assert prob.status == cp.OPTIMAL

    r = lmi_dsl.solve(SPECS / "max_volume_ellipsoid.lmi")
    assert r["certified"]
    print(f"logdet B: cvxpy {prob.value:.8f}, lmi_dsl {r['objective']:.8f}")
    assert np.isclose(r["objective"], prob.value, rtol=1e-6, atol=1e-6)
