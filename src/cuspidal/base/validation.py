"""Checks of public arguments (layer 0).

Each check returns the value converted (a float or a float array) or raises a
:class:`TypeError` (wrong kind of object) or :class:`ValueError` (right kind,
wrong value) whose message names the parameter and the allowed range.
"""
from __future__ import annotations

import math
import numbers

import numpy as np

# --- the supported range of the parameters ---------------------------------------

#: Smallest and largest length (over ``d2``) of each of ``d3, d4, r2`` that
#: :func:`cuspidal.classify`, :func:`cuspidal.workspace_regions`,
#: :func:`cuspidal.count_cusps` and :func:`cuspidal.cad.locate_cell` accept;
#: outside it they raise one ``ValueError`` naming the parameter and this
#: range.  Chosen from seeded scans (each parameter log-uniform, one pushed to
#: an end of the range, every cusp count checked against an 80-digit mpmath
#: count): beyond ``1e6`` the sweep hangs (``d4 >= 1e6``: minutes from
#: ``1e16``), fails (``r2 <= 1e-6``) or the cusp count is wrong (``d3 >=
#: 1e10``, ``r2 <= 3e-13``).  Inside ``[1e-5, 1e5]`` every cusp count was
#: right and every call returned within the time bound; the range also holds
#: every point that the cell sweep draws (``2e-5 .. 9e3``).  The region sweep
#: in doubles resolves ratios of the lengths up to about ``1e3`` (no failure
#: in ``[1e-2, 1e2]``); at larger ratios, as next to a surface, it can fail its
#: own consistency checks and is then redone at raised precision
#: (:data:`cuspidal.base.tolerances.PRECISE_DPS`); no point of the seeded
#: scans was left unresolved.  The paper's family lives in ``(0, 4]``.
SUPPORTED_MIN = 1e-5
SUPPORTED_MAX = 1e5

__all__ = [
    "SUPPORTED_MIN",
    "SUPPORTED_MAX",
    "validate_length",
    "validate_offset",
    "validate_signed",
    "validate_angle",
    "check_instance",
    "real_array",
    "positive_array",
    "check_shape",
    "check_supported",
    "validate_tolerance",
    "supported_range_message",
]


def _describe(value: object) -> str:
    return f"{value!r} of type {type(value).__name__}"


def validate_length(name: str, value: object) -> float:
    """Return ``value`` as a float after checking it is a finite length > 0.

    Parameters
    ----------
    name : str
        The parameter's name, for the message.
    value : object
        The value to check.

    Raises
    ------
    ValueError
        If ``value`` is a bool, not a real number, NaN, infinite, zero or
        negative.  The message names the parameter and the allowed range.

    Examples
    --------
    >>> validate_length("d3", 2)
    2.0
    >>> validate_length("d3", -1.0)
    Traceback (most recent call last):
    ...
    ValueError: d3 must be a finite real number > 0 (a length divided by d2); got -1.0
    """
    allowed = f"{name} must be a finite real number > 0 (a length divided by d2)"
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise ValueError(f"{allowed}; got {_describe(value)}")
    v = float(value)
    if math.isnan(v) or math.isinf(v):
        raise ValueError(f"{allowed}; got {v!r}")
    if v <= 0.0:
        raise ValueError(f"{allowed}; got {v!r}")
    return v


def validate_offset(name: str, value: object) -> float:
    """Return ``value`` as a float after checking it is a finite real number.

    For the offset ``r3`` (a signed length along the last joint axis, divided
    by ``d2``): any finite real, zero included.  ``-0.0`` is returned as
    ``0.0`` so that ``r3 = -0.0`` is the paper's family exactly.

    Raises
    ------
    ValueError
        If ``value`` is a bool, not a real number, NaN or infinite.  The
        message names the parameter and the allowed range.

    Examples
    --------
    >>> validate_offset("r3", -0.25)
    -0.25
    >>> validate_offset("r3", float("nan"))
    Traceback (most recent call last):
    ...
    ValueError: r3 must be a finite real number (a signed offset divided by d2; 0 is the paper's family); got nan
    """
    return _finite_real(
        f"{name} must be a finite real number (a signed offset divided by d2; 0 is the paper's family)",
        value)


def _finite_real(allowed: str, value: object) -> float:
    """``value`` as a float, or :class:`ValueError` with ``allowed`` in the message."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise ValueError(f"{allowed}; got {_describe(value)}")
    v = float(value)
    if not math.isfinite(v):
        raise ValueError(f"{allowed}; got {v!r}")
    return v + 0.0  # -0.0 -> 0.0


def validate_signed(name: str, value: object, minimum: float | None = None) -> float:
    """A length of a general 3R (over ``d2``): any finite real, or one ``>= minimum``.

    Examples
    --------
    >>> validate_signed("r2", -0.5), validate_signed("d3", 0, minimum=0.0)
    (-0.5, 0.0)
    >>> validate_signed("d3", -1, minimum=0.0)
    Traceback (most recent call last):
    ...
    ValueError: d3 must be a finite real number >= 0.0 (a length of a general 3R divided by d2); got -1.0
    """
    bound = "" if minimum is None else f" >= {minimum!r}"
    allowed = f"{name} must be a finite real number{bound} (a length of a general 3R divided by d2)"
    v = _finite_real(allowed, value)
    if minimum is not None and v < minimum:
        raise ValueError(f"{allowed}; got {v!r}")
    return v


def validate_angle(name: str, value: object) -> float:
    """A twist angle: any finite real (radians).

    Examples
    --------
    >>> validate_angle("alpha2", float("inf"))
    Traceback (most recent call last):
    ...
    ValueError: alpha2 must be a finite real number (a twist angle in radians); got inf
    """
    return _finite_real(f"{name} must be a finite real number (a twist angle in radians)", value)


def check_instance(name: str, value: object, cls: type, what: str) -> None:
    """Raise :class:`TypeError` unless ``value`` is an instance of ``cls``.

    ``what`` describes the allowed values in the message.
    """
    if not isinstance(value, cls):
        raise TypeError(f"{name} must be {what}; got {_describe(value)}")


def _real_kind(name: str, value: object, what: str) -> np.ndarray:
    """``value`` as a float array, refusing non-real kinds (:class:`TypeError`)."""
    if isinstance(value, np.ndarray):
        arr = value
    elif isinstance(value, (str, bytes)):
        raise TypeError(f"{name} must be {what}; got {_describe(value)}")
    else:
        try:
            arr = np.asarray(value)
        except (ValueError, TypeError) as exc:  # ragged nested sequences
            raise TypeError(f"{name} must be {what}; got {_describe(value)}") from exc
    kind = arr.dtype.kind
    if isinstance(value, (list, tuple)) and kind in "iuf":
        # numpy turns [True, 1.5] into floats: look at the elements themselves
        kind = "O"
        try:
            arr = np.asarray(value, dtype=object)
        except (ValueError, TypeError) as exc:  # pragma: no cover - converted above
            raise TypeError(f"{name} must be {what}; got {_describe(value)}") from exc
    if kind == "O":
        flat = arr.ravel().tolist()
        if any(isinstance(v, (bool, np.bool_)) or not isinstance(v, numbers.Real) for v in flat):
            raise TypeError(f"{name} must be {what}; got {_describe(value)}")
    elif kind not in "iuf":
        raise TypeError(f"{name} must be {what}; got {_describe(value)}")
    return np.asarray(arr, dtype=float)


def real_array(name: str, value: object, what: str = "finite real numbers") -> np.ndarray:
    """``value`` as a float array, checking it holds finite real numbers only.

    Bools, complex numbers, strings and other objects are refused with a
    :class:`TypeError`; NaN and infinities with a :class:`ValueError`.

    Parameters
    ----------
    name : str
        The parameter's name, for the message.
    value : object
        A real number or an array_like of real numbers.
    what : str
        Description of the allowed values, for the message.

    Returns
    -------
    ndarray of float
    """
    out = _real_kind(name, value, what)
    if not np.all(np.isfinite(out)):
        raise ValueError(f"{name} must be {what}; got non-finite values in {value!r}")
    return out


def positive_array(name: str, value: object) -> np.ndarray:
    """Like :func:`real_array`, also requiring every value to be > 0 (a length).

    A NaN, an infinity or a value <= 0 is reported with its index (the first
    one) and the value itself.
    """
    what = "finite real numbers > 0 (lengths divided by d2)"
    if type(value) is float and 0.0 < value < math.inf:  # the common case, without numpy's calls
        return np.asarray(value)
    arr = _real_kind(name, value, what)
    bad = ~np.isfinite(arr) | ~(arr > 0.0)
    if np.any(bad):
        if arr.ndim == 0:
            raise ValueError(f"{name} must be {what}; got {float(arr)!r}")
        i = tuple(int(k) for k in np.argwhere(bad)[0])
        where = i[0] if len(i) == 1 else i
        raise ValueError(f"{name} must be {what}; got {float(arr[i])!r} at index {where}")
    return arr


def check_shape(name: str, arr: np.ndarray, last: int | None = None,
                shape: tuple[int, ...] | None = None, what: str = "") -> None:
    """Raise :class:`ValueError` unless ``arr`` has the given (trailing) shape."""
    if shape is not None and arr.shape != shape:
        raise ValueError(f"{name} must be {what or f'of shape {shape}'}; got shape {arr.shape}")
    if last is not None and arr.shape[-1:] != (last,):
        raise ValueError(f"{name} must be {what or f'of shape (..., {last})'}; got shape {arr.shape}")


def supported_range_message(name: str) -> str:
    """The start of the message of :func:`check_supported`."""
    return (f"{name} must be in the supported range [{SUPPORTED_MIN:g}, {SUPPORTED_MAX:g}] "
            "(lengths over d2; outside it the floating-point computations are not trustworthy)")


def check_supported(name: str, value: object) -> None:
    """Raise :class:`ValueError` unless every value lies in the supported range.

    The supported range ``[SUPPORTED_MIN, SUPPORTED_MAX]`` of a length (its
    reason is in :mod:`cuspidal.base.tolerances`).  ``value`` is a float or a float
    array already checked by :func:`validate_length` / :func:`positive_array`;
    for an array the message names the index of the first value outside.

    Examples
    --------
    >>> try:
    ...     check_supported("d4", 1e20)
    ... except ValueError as exc:
    ...     print(str(exc)[:49])
    d4 must be in the supported range [1e-05, 100000]
    """
    v = value.item() if isinstance(value, np.ndarray) and value.shape == () else value
    if type(v) is float and SUPPORTED_MIN <= v <= SUPPORTED_MAX:  # the common case
        return
    arr = np.asarray(value, dtype=float)
    bad = (arr < SUPPORTED_MIN) | (arr > SUPPORTED_MAX)
    if not np.any(bad):
        return
    if arr.ndim == 0:
        raise ValueError(f"{supported_range_message(name)}; got {float(arr)!r}")
    i = tuple(int(k) for k in np.argwhere(bad)[0])
    where = i[0] if len(i) == 1 else i
    raise ValueError(f"{supported_range_message(name)}; got {float(arr[i])!r} at index {where}")


def validate_tolerance(name: str, value: object) -> float:
    """Return ``value`` as a float after checking it is a finite real >= 0.

    Raises
    ------
    TypeError
        If ``value`` is a bool or not a real number.
    ValueError
        If it is NaN, infinite or negative.
    """
    allowed = f"{name} must be a finite real number >= 0 (a tolerance)"
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise TypeError(f"{allowed}; got {_describe(value)}")
    v = float(value)
    if not math.isfinite(v) or v < 0.0:
        raise ValueError(f"{allowed}; got {v!r}")
    return v
