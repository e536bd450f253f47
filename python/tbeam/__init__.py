"""tbeam for Python: the closed form of an infinite Timoshenko beam on a
viscoelastic foundation under a harmonic moving load (the dynamic stiffness
of Y.-H. Chen, Y.-H. Huang and C.-T. Shih, Journal of Sound and Vibration
241(5), 2001, its misprints corrected: docs/theory.md), tbeam's own FE
arbiter, and the gate that judges an FE code's steady state against the
closed form (docs/python.md).

Every function calls the C++ library the ``tbeam`` executable calls, with the
same validation and messages: a case is read with the same keys, a history
with the same reader rules, judged by the same gate.

    import tbeam
    case = tbeam.load_case("cases/uic60_paper.toml", set={"load.v": 300.0})
    r = tbeam.response(case, [0.0, 0.5])          # r["Phi"]: complex, r["x1"]
    result = tbeam.verify(case, history=tbeam.History(t=t, x=x, w=w, x_start=x0))
    assert result.passed, result.reason
"""

import os as _os
import warnings as _warnings
from dataclasses import dataclass as _dataclass
from typing import Any

from ._build import INTERPRETER as _INTERPRETER

try:
    import numpy as _np
except ImportError:  # another interpreter than the one tbeam was built for
    import sys as _sys
    raise ImportError(f"tbeam needs NumPy, which {_sys.executable} does not have; tbeam was "
                      f"built for {_INTERPRETER} (Debian's, with python3-numpy): run that "
                      "one (docs/python.md)") from None

from . import _tbeam
from ._tbeam import Case, FemResult, VerifyResult
from ._values import assignments as _assignments
from .errors import CannotJudge, InputError, IoError, NumericalError

__all__ = [
    "Case", "FemResult", "VerifyResult", "History", "load_case", "case_from_dict",
    "response", "stiffness", "critical_velocities", "resonant_frequencies", "fem",
    "verify", "InputError", "NumericalError", "CannotJudge", "IoError",
]


def _real(value, key, ndmin=0):
    """``value`` as a float array (InputError naming ``key`` for complex,
    text or other non-numbers: never a silent cast)."""
    try:
        a = _np.asarray(value)
    except Exception as e:  # ragged nesting and the like
        raise InputError(f"{key}: {e}", key) from None
    if a.dtype.kind not in "biuf":
        raise InputError(f"{key}: an array of {a.dtype} values: give real numbers", key)
    a = a.astype(float)
    return _np.atleast_1d(a) if ndmin else a


def _number(value, key):
    """``value`` as one float (InputError naming ``key`` otherwise)."""
    a = _real(value, key)
    if a.ndim != 0:
        raise InputError(f"{key}: an array of shape {a.shape}: give one number", key)
    return float(a)


def load_case(path, set=None):
    """The case file ``path`` with the keys of ``set`` overriding its values
    (``{"load.v": 300.0}`` or ``{"load": {"v": 300.0}}``), as ``--set`` does."""
    return _tbeam._load_case(_os.fsdecode(path), _assignments(set))


def case_from_dict(keys):
    """A case from its keys alone, as a case file would give them:
    ``{"beam": {"E": 2.1e11, ...}, "foundation": {...}, "load": {...}}`` or
    flat ``{"beam.E": 2.1e11, ...}`` (``tbeam keys`` lists them)."""
    return _tbeam._case_from_assignments(_assignments(keys))


def response(case, x1, method="closed"):
    """The moving-frame steady state at the points ``x1`` [m] (any 1-D array):
    a dict of ``x1`` and the complex amplitudes ``Phi`` [m], ``Psi`` [rad],
    ``M`` [N m], ``V`` [N]; at x1 = 0 the front-side value, as ``tbeam
    response``. ``method``: "closed" (eq 26) or "wavenumber" (the independent
    integral of eqs 5-6)."""
    return _tbeam._response(case, _real(x1, "x1", ndmin=1), method)


def stiffness(case, v, part="total"):
    """K(v) at the case's frequency for the speeds ``v`` [m/s]: a dict of
    ``v`` (the speeds computed), ``K`` (complex, shape (n, 2, 2)) and ``det``.
    ``part``: "total" (eq 23), "plus" (eq 21), "minus" (eq 22). A speed where
    K is singular is left out with a warning, as the CLI leaves out its row."""
    speeds, K, det, skipped = _tbeam._stiffness(case, _real(v, "v", ndmin=1), part)
    for why in skipped:
        _warnings.warn(why, RuntimeWarning, stacklevel=2)
    return {"v": speeds, "K": K, "det": det}


def critical_velocities(case, omega):
    """Every critical velocity [m/s] of the undamped track at load frequency
    ``omega`` >= 0 [rad/s], ascending (eq 28; ``tbeam critical``)."""
    return _tbeam._critical_velocities(case, _number(omega, "omega"))


def resonant_frequencies(case, v, omega_max=float("inf")):
    """Every resonant frequency [rad/s] in [0, omega_max] of the undamped
    track at speed ``v`` [m/s], ascending (``tbeam resonance``)."""
    return _tbeam._resonant_frequencies(case, _number(v, "v"), _number(omega_max, "omega_max"))


def fem(case, progress=None):
    """tbeam's FE run of the case (its [fem] keys), as ``tbeam fem`` runs it:
    the GIL is released while it runs; ``progress(t, t_end)`` is called with
    the model time about every 1 % of the run. The plan's warnings are issued
    as RuntimeWarning. Returns a FemResult (``x1``, ``Phi`` ... ``V``,
    ``stats``)."""
    result = _tbeam._fem(case, progress)
    for w in result.warnings:
        _warnings.warn(w, RuntimeWarning, stacklevel=2)
    return result


@_dataclass
class History:
    """Another code's time history in memory, the rows of the tbeam
    FE-history format (docs/verification.md): one value per (time, node).

    ``t`` [s] with ``x`` [m] and ``w`` [m] (and optionally ``theta`` [rad],
    ``M`` [N m], ``V`` [N]) either as 1-D arrays of equal length (one entry
    per row), or ``t`` of n times, ``x`` of m nodes and each field of shape
    (n, m). ``x_start`` [m] is the load's position at t = 0; ``h`` and ``dt``
    the run's element size and step where known (order studies)."""

    t: Any
    x: Any
    w: Any
    x_start: float
    theta: Any = None
    M: Any = None
    V: Any = None
    h: float = float("nan")
    dt: float = float("nan")

    def rows(self):
        """The same history with every column as rows (1-D, equal length),
        every value a real number (InputError naming history.<column>)."""
        t = _real(self.t, "history.t")
        x = _real(self.x, "history.x")
        w = _real(self.w, "history.w")
        fields = {k: None if f is None else _real(f, f"history.{k}")
                  for k, f in (("theta", self.theta), ("M", self.M), ("V", self.V))}
        scalars = {"x_start": _number(self.x_start, "history.x_start"),
                   "h": _number(self.h, "history.h"), "dt": _number(self.dt, "history.dt")}
        if w.ndim == 2:
            if t.ndim != 1 or x.ndim != 1 or w.shape != (t.size, x.size):
                raise InputError(
                    f"history.w: shape {w.shape}; with 1-D t ({t.size}) and x ({x.size}) "
                    f"each field is ({t.size}, {x.size})", "history.w")
            grid = {}
            for k, f in fields.items():
                if f is not None:
                    if f.shape != w.shape:
                        raise InputError(f"history.{k}: shape {f.shape}, w has {w.shape}",
                                         f"history.{k}")
                    grid[k] = f.ravel()
            return History(t=_np.repeat(t, x.size), x=_np.tile(x, t.size), w=w.ravel(),
                           **scalars, **grid)
        return History(t=t, x=x, w=w, **scalars, **fields)


def verify(case, history=None, progress=None, strict=False):
    """The gate's verdict on an FE steady state against the closed form.

    ``history``: None runs tbeam's own FE model; a path reads another code's
    results (any file ``tbeam verify --fe-results`` reads); a History judges
    arrays in memory by the same reader rules and evidence, with no file.
    Returns a VerifyResult: ``verdict`` ("pass", "fail", "cannot_judge"),
    ``passed``, ``reason``, ``json`` (``tbeam verify --json``'s), ``table``,
    ``to_json(path)``, ``to_junit(path)``. A history too short to judge is a
    "cannot_judge" verdict with its reason (the report exists for every
    verdict); with ``strict=True`` it raises CannotJudge (and numerical trouble
    NumericalError) instead. Bad input raises InputError."""
    if history is None:
        return _tbeam._verify(case, "", None, progress, strict)
    if isinstance(history, History):
        return _tbeam._verify(case, "", history.rows(), progress, strict)
    if isinstance(history, (str, bytes)) or hasattr(history, "__fspath__"):
        path = _os.fsdecode(history)
        if not path:  # never tbeam's own run in place of the results asked for
            raise InputError("history: an empty path: give the results file, or None for "
                             "tbeam's own FE run", "history")
        return _tbeam._verify(case, path, None, progress, strict)
    raise InputError(f"history: a {type(history).__name__}: give None, a path or a "
                     "tbeam.History", "history")
