"""Bad specs and bad data raise lmi_dsl's exceptions with the place named."""

import re

import numpy as np
import pytest

import lmi_dsl
from conftest import DATA, SPECS, load_text_matrix

A = load_text_matrix(DATA / "lyapunov_stable.csv")
LYAP = SPECS / "lyapunov.lmi"

BAD_SPEC = """data A : n x n
var P : sym(n)
subject to
  P > 0
  A' * Q + P * A < 0
"""


def test_unknown_name_in_a_spec_text_has_line_and_column():
    with pytest.raises(lmi_dsl.SpecError) as e:
        lmi_dsl.solve(BAD_SPEC, data={"A": A})
    msg = str(e.value)
    # Rendered as `lmi check` renders it: `<spec>:LINE:COLUMN`, the source line.
    assert re.search(r"<spec>:5:8", msg), msg
    assert "Q" in msg
    assert "A' * Q + P * A < 0" in msg
    d = e.value.diagnostics
    assert len(d) >= 1
    assert (d[0]["line"], d[0]["column"]) == (5, 8)
    assert isinstance(e.value, lmi_dsl.LmiError)


def test_syntax_error_in_a_file_names_the_file(tmp_path):
    p = tmp_path / "broken.lmi"
    p.write_text("var P : sym(2)\nsubject to\n  P >= = I\n")
    with pytest.raises(lmi_dsl.SpecError) as e:
        lmi_dsl.check(p)
    msg = str(e.value)
    assert re.search(re.escape(str(p)) + r":3:\d+", msg), msg
    assert e.value.diagnostics[0]["line"] == 3


def test_missing_spec_file():
    with pytest.raises(lmi_dsl.SpecError, match="cannot read .*no_such.lmi"):
        lmi_dsl.solve("no_such.lmi")


@pytest.mark.parametrize(
    "value, pattern",
    [
        (np.zeros((2, 2, 2)), r"data `A`: a 3-D array of shape \(2, 2, 2\)"),
        (np.array([["a", "b"], ["c", "d"]]), r"data `A`: not numeric"),
        (np.array([[1 + 1j, 0], [0, 1]]), r"data `A`: a complex array"),
        (np.array([[True, False], [False, True]]), r"data `A`: a boolean array"),
        ([[1.0, 2.0], [3.0]], r"data `A`: not a numeric array"),
        (np.array([[-1.0, 0.0], [np.nan, -1.0]]), r"data `A`: entry \(2, 1\) is NaN"),
        (np.array([[-1.0, np.inf], [0.0, -1.0]]), r"data `A`: entry \(1, 2\) is inf"),
        (np.zeros((0, 2)), r"data `A`: the array is empty"),
        ({"x": 1}, r"data `A`: not numeric"),
    ],
)
def test_bad_arrays_name_the_data(value, pattern):
    with pytest.raises(lmi_dsl.DataError, match=pattern):
        lmi_dsl.solve(LYAP, data={"A": value})


def test_data_that_does_not_fit_the_spec():
    spec = str(LYAP)
    # Not square: the declared shape is n x n (the place of the declaration).
    with pytest.raises(lmi_dsl.DataError) as e:
        lmi_dsl.solve(LYAP, data={"A": np.ones((2, 3))})
    assert re.search(r"data `A` is 2 x 3 but declared n x n at " + re.escape(spec) + r":7:6", str(e.value)), str(e.value)
    # Missing.
    with pytest.raises(lmi_dsl.DataError, match=r"data `A` declared at .*lyapunov.lmi:7:6 is not bound"):
        lmi_dsl.solve(LYAP, data={})
    # A name the spec does not declare.
    with pytest.raises(lmi_dsl.DataError, match=r"data `B` is given but the spec declares no such data"):
        lmi_dsl.solve(LYAP, data={"A": A, "B": A})


def test_bad_data_file_names_file_and_place(tmp_path):
    p = tmp_path / "A.csv"
    p.write_text("-1 2\n0 x\n")
    with pytest.raises(lmi_dsl.DataError) as e:
        lmi_dsl.solve(LYAP, data={"A": str(p)})
    assert re.search(re.escape(str(p)) + r":2:3: `x` is not a number", str(e.value)), str(e.value)
    with pytest.raises(lmi_dsl.DataError, match="cannot read"):
        lmi_dsl.solve(LYAP, data={"A": tmp_path / "none.csv"})


@pytest.mark.parametrize(
    "params, pattern",
    [
        ({"alpha": "fast"}, r"param `alpha`: expected a real number"),
        ({"alpha": True}, r"param `alpha`: expected a real number"),
        ({"alpha": float("nan")}, r"param `alpha`: the value must be finite"),
        ({"beta": 1.0}, r"param `beta` is given but the spec declares no such param"),
    ],
)
def test_bad_params(params, pattern):
    spec = "data A : n x n\nparam alpha = 0\nvar P : sym(n)\nsubject to\n  P >= I\n  A' * P + P * A + 2 * alpha * P <= 0\n"
    with pytest.raises(lmi_dsl.DataError, match=pattern):
        lmi_dsl.solve(spec, data={"A": A}, params=params)


def test_bad_options_and_argument_types():
    with pytest.raises(lmi_dsl.LmiError, match="verify"):
        lmi_dsl.solve(LYAP, data={"A": A}, verify="sometimes")
    with pytest.raises(lmi_dsl.LmiError, match="eps"):
        lmi_dsl.solve(LYAP, data={"A": A}, eps=-1.0)
    with pytest.raises(TypeError, match="spec"):
        lmi_dsl.solve(42)
    with pytest.raises(lmi_dsl.DataError, match="data: expected a dict"):
        lmi_dsl.solve(LYAP, data=[A])
