"""The exceptions of lmi_dsl (raised by the extension module too)."""


class LmiError(Exception):
    """Any error of lmi_dsl: a bad spec, bad data, or a failed solve."""


class SpecError(LmiError):
    """The specification has errors.

    ``str(e)`` is the diagnostic as ``lmi check`` renders it (the file name,
    line and column of each error, the source line, notes);
    ``e.diagnostics`` lists them as dicts with ``message``, ``line``,
    ``column`` (1-based), ``label`` and ``notes``.
    """

    def __init__(self, message, diagnostics=()):
        super().__init__(message)
        self.diagnostics = list(diagnostics)


class DataError(LmiError, ValueError):
    """Data or parameters that cannot be used: not numeric, not a matrix,
    NaN or infinite entries, an unreadable file, or a shape or name that does
    not fit the spec. The message names the data (and the entry or place)."""


class SolveError(LmiError):
    """The bound problem could not be compiled or handed to the solver.

    A solve that ran but did not certify its answer is not an error: the
    result says so (``status``, ``certified``, ``failures``)."""


class LmiWarning(UserWarning):
    """Something that did not stop the solve but is most likely not meant
    (an unused variable, an answer on the boundary of a strict constraint,
    a badly scaled solution)."""
