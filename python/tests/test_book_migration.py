"""The user guide's migration chapter (docs/src/migration.md) shows a CVXPY
program beside its .lmi spec: the program is run here, as printed in the
book, and must reach the optimal value `lmi` gives for the spec on the same
data. Skipped, with the reason printed, where CVXPY is missing."""

import contextlib
import io
import re

import numpy as np
import pytest

import lmi_dsl
from conftest import DATA, ROOT, SPECS, load_json_matrices

try:
    import cvxpy as cp
except ImportError as e:
    pytest.skip(f"cvxpy cannot be imported ({e}); pip install cvxpy", allow_module_level=True)

PAGE = ROOT / "docs" / "src" / "migration.md"


def python_listings(text):
    return re.findall(r"```python\n(.*?)```", text, flags=re.S)


def test_the_books_cvxpy_program_gives_the_specs_optimum():
    if "CLARABEL" not in cp.installed_solvers():
        pytest.skip(f"cvxpy has no Clarabel solver (installed: {cp.installed_solvers()})")
    listings = python_listings(PAGE.read_text())
    assert len(listings) == 1, f"expected one python listing in {PAGE}, found {len(listings)}"
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(listings[0], str(PAGE), "exec"), {})
    printed = out.getvalue().split()
    assert printed[0] == "optimal", out.getvalue()
    gamma_cvxpy = float(printed[1])

    # The listing's A, B, C, D are those of the data file the book's spec runs on.
    d = load_json_matrices(DATA / "second_order_zeta005.json")
    r = lmi_dsl.solve(SPECS / "bounded_real.lmi", data=d)
    assert r["certified"], r["status"]
    print(f"book's CVXPY program: gamma {gamma_cvxpy:.8f}; lmi_dsl on bounded_real.lmi: {r['objective']:.8f}")
    assert np.isclose(gamma_cvxpy, r["objective"], rtol=1e-5)
    # and the closed form of this system, 1 / (2 zeta sqrt(1 - zeta^2)), zeta = 0.05
    zeta = 0.05
    assert np.isclose(r["objective"], 1 / (2 * zeta * np.sqrt(1 - zeta**2)), rtol=1e-6)
