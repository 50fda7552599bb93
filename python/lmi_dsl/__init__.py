"""Solve linear matrix inequalities written as ``.lmi`` specifications.

    >>> import numpy as np, lmi_dsl
    >>> r = lmi_dsl.solve("specs/lyapunov.lmi", data={"A": np.array([[-1.0, 2], [0, -3]])})
    >>> r["status"], r["certified"], r["variables"]["P"]     # P as a NumPy array

:func:`solve` returns the content of ``lmi solve --json`` (status, certified,
verified and the verification, objective, variables, outputs, checks, dual,
attempts, timings, size, ...) as a :class:`Result` (a dict whose keys are
also attributes) with every variable and output as a 2-D ``numpy.ndarray``.
"""

import json
import numbers
import os
import warnings as _warnings

import numpy as np

from . import _native
from ._errors import DataError, LmiError, LmiWarning, SolveError, SpecError

__all__ = [
    "solve",
    "check",
    "expand",
    "Result",
    "LmiError",
    "SpecError",
    "DataError",
    "SolveError",
    "LmiWarning",
]

__version__ = _native.__version__


class Result(dict):
    """The JSON object of ``lmi solve --json`` with matrices as NumPy arrays;
    ``r.status`` is ``r["status"]``."""

    def __getattr__(self, key):
        try:
            return self[key]
        except KeyError:
            raise AttributeError(key) from None


def _read_spec(spec):
    """(name, text) of a spec given as text, a path string or a PathLike."""
    if isinstance(spec, os.PathLike):
        path = os.fspath(spec)
    elif isinstance(spec, str):
        one_line = "\n" not in spec
        if one_line and (spec.strip().endswith(".lmi") or os.path.isfile(spec)):
            path = spec
        else:
            return "<spec>", spec
    else:
        raise TypeError(
            f"spec: expected the text of a spec or a path, found {type(spec).__name__}"
        )
    if isinstance(path, bytes):
        path = os.fsdecode(path)
    try:
        with open(path, encoding="utf-8") as f:
            return path, f.read()
    except OSError as e:
        raise SpecError(f"error: cannot read {path}: {e.strerror or e}") from e
    except UnicodeDecodeError as e:
        raise SpecError(f"error: {path} is not UTF-8 text: {e}") from e


def _matrix(name, value):
    """A data value as (rows, cols, C-ordered little-endian f64 bytes)."""
    try:
        if isinstance(value, np.ndarray):
            arr = value
        else:
            arr = np.asarray(value)
    except (ValueError, TypeError) as e:
        raise DataError(f"data `{name}`: not a numeric array ({e})") from None
    kind = arr.dtype.kind
    if kind == "b":
        raise DataError(f"data `{name}`: a boolean array; give numbers")
    if kind == "c":
        raise DataError(f"data `{name}`: a complex array; the solver takes real data")
    if kind not in "iuf":
        try:
            arr = arr.astype(np.float64)
        except (ValueError, TypeError):
            raise DataError(
                f"data `{name}`: not numeric (an array of dtype {arr.dtype})"
            ) from None
    if arr.ndim == 0:
        arr = arr.reshape(1, 1)
    elif arr.ndim == 1:
        arr = arr.reshape(-1, 1)
    elif arr.ndim != 2:
        raise DataError(
            f"data `{name}`: a {arr.ndim}-D array of shape {arr.shape}; expected a "
            "matrix (2-D), a vector (1-D, taken as a column) or a number"
        )
    if arr.size == 0:
        raise DataError(f"data `{name}`: the array is empty (shape {arr.shape})")
    arr = np.ascontiguousarray(arr, dtype="<f8")
    return arr.shape[0], arr.shape[1], arr.tobytes()


def _inputs(data, params):
    """The data (arrays and file paths) and params for the extension."""
    arrays, files, plist = [], [], []
    if data is None:
        data = {}
    if not hasattr(data, "items"):
        raise DataError(
            f"data: expected a dict of name -> array or file path, found {type(data).__name__}"
        )
    for name, value in data.items():
        if not isinstance(name, str):
            raise DataError(f"data: the names must be strings, found {name!r}")
        if isinstance(value, (str, os.PathLike)):
            files.append((name, os.fsdecode(os.fspath(value))))
        else:
            rows, cols, raw = _matrix(name, value)
            arrays.append((name, rows, cols, raw))
    if params is None:
        params = {}
    if not hasattr(params, "items"):
        raise DataError(
            f"params: expected a dict of name -> number, found {type(params).__name__}"
        )
    for name, value in params.items():
        if not isinstance(name, str):
            raise DataError(f"params: the names must be strings, found {name!r}")
        if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
            raise DataError(
                f"param `{name}`: expected a real number, found {type(value).__name__} {value!r}"
            )
        plist.append((name, float(value)))
    return arrays, files, plist


def _arrays_of(report):
    """Variables and outputs of one solve's report as NumPy arrays."""
    for key in ("variables", "outputs"):
        for name, value in list(report.get(key, {}).items()):
            if isinstance(value, list):
                report[key][name] = np.array(value, dtype=float)
    return report


def _result(text):
    root = json.loads(text)
    if "bisection" in root:
        b = root["bisection"]
        for end in ("feasible_end", "infeasible_end"):
            if b.get(end) is not None:
                b[end]["report"] = Result(_arrays_of(b[end]["report"]))
    else:
        _arrays_of(root)
    return Result(root)


def _warn(result):
    for w in result.get("warnings", []):
        _warnings.warn(w, LmiWarning, stacklevel=3)


def solve(
    spec,
    data=None,
    params=None,
    *,
    eps=1e-6,
    reduce=True,
    retry=True,
    verify="full",
    max_iter=200,
    time_limit=None,
    verbose=False,
    tol_gap_abs=1e-8,
    tol_gap_rel=1e-8,
    tol_feas=1e-8,
):
    """Solve a spec on its data, as ``lmi solve --json`` does.

    spec: the text of a spec, or the path of a ``.lmi`` file (a ``str``
    ending in ``.lmi`` or naming a file, or a ``pathlib.Path``).
    data: ``{name: value}`` with a value a NumPy array (or anything
    ``numpy.asarray`` takes: nested lists, a number), 2-D, 1-D (a column) or
    0-D, or the path of a file that ``lmi solve --data NAME=PATH`` reads.
    params: ``{name: number}`` overriding the spec's ``param`` values.
    The keyword options are those of ``lmi solve`` (``eps`` the margin of
    strict inequalities, ``verify`` one of "full", "check", "none", ...).

    Returns a :class:`Result`; raises :class:`SpecError` (with the rendered
    diagnostics), :class:`DataError` or :class:`SolveError`. Warnings also go
    to ``warnings.warn`` as :class:`LmiWarning`. The solve releases the GIL.
    """
    name, text = _read_spec(spec)
    arrays, files, plist = _inputs(data, params)
    options = (
        float(eps),
        bool(reduce),
        bool(retry),
        str(verify),
        int(max_iter),
        None if time_limit is None else float(time_limit),
        bool(verbose),
        float(tol_gap_abs),
        float(tol_gap_rel),
        float(tol_feas),
    )
    out = _native.solve_json(name, text, arrays, files, plist, options)
    result = _result(out)
    _warn(result)
    return result


def check(spec, data=None, params=None, *, eps=1e-6):
    """Parse and elaborate a spec (and bind it when data or params are given,
    or none are needed), as ``lmi check`` does. Returns a dict: ``variables``
    and ``data`` (name -> declared shape), ``params``, ``dims_from_data``,
    ``objective``, ``constraints`` (their number), ``warnings`` and, when
    bound, ``bound`` (``unknowns``, ``constraints``). Raises as :func:`solve`.
    """
    name, text = _read_spec(spec)
    arrays, files, plist = _inputs(data, params)
    return json.loads(_native.check_json(name, text, arrays, files, plist, float(eps)))


def expand(spec, *, eps=1e-6):
    """The canonical program after the passes, in the DSL's syntax
    (``lmi expand``). Raises :class:`SpecError` on a bad spec."""
    name, text = _read_spec(spec)
    return _native.expand(name, text, float(eps))
