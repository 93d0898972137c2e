"""Errors the core raises about the user's model (as opposed to bugs).

A :class:`ModelError` says that the input, although valid field by field, cannot be
analysed as given (a time history that would need too many samples, a mesh that does
not converge, a time step too coarse for the frequencies). The CLI reports it as one
input-error line (exit 2) located at ``path`` in the spec when one is given.
"""

from __future__ import annotations


class ModelError(ValueError):
    """An input that cannot be analysed; ``path`` is the dotted spec field to blame."""

    def __init__(self, message: str, path: str = ""):
        super().__init__(message)
        self.path = path
        self.message = message


#: Largest number of time samples one time history may take (about 40 MB of float64).
MAX_SAMPLES = 5_000_000


def check_samples(n: float, path: str, what: str = "the time history") -> None:
    """Raise :class:`ModelError` if ``what`` would need more than :data:`MAX_SAMPLES` samples."""
    if not n <= MAX_SAMPLES:
        raise ModelError(
            f"{what} would need {n:.3g} time samples (at most {MAX_SAMPLES:.0e}); "
            "check the span, the load duration and the time step",
            path,
        )
