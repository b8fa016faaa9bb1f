"""The cells of many points at once: float roots with a certified error bound, exact fallback.

:func:`locate_cells` gives, for arrays of points, the labels ``(i, j, k)`` that
:func:`.locate.locate_cell` gives one point at a time.  Its three levels, for
all points at once:

1. ``i``: ``d3`` against the critical values of the CAD (exact rational
   intervals, widened outwards to doubles).
2. ``j``: the roots in ``r2`` of the level-2 polynomials at ``d3``.
3. ``k``: the roots in ``d4`` of the level-3 polynomials (the surfaces) at
   ``(d3, r2)``.

The roots of one polynomial are the eigenvalues of its companion matrix
(:func:`cuspidal.base.numerics.batch_roots`).  Each approximation ``z_i`` of the
``n`` roots gets an inclusion disk of radius ``n |W_i|``, ``W_i = p(z_i) /
(a_n prod_{j != i} (z_i - z_j))`` (the Weierstrass correction): the union of
the disks holds every root, and a disk disjoint from the others holds exactly
one (B. T. Smith, *Math. Comp.* 24 (1970) 325-334, Gerschgorin's theorem on
the matrix ``diag(z) - W 1^T``, whose eigenvalues are the roots of ``p``).
A disk centred on the real axis that holds one root holds a real one (the
polynomial is real).  ``|W_i|`` is bounded from above with the rounding
errors of the coefficients (evaluated from the CAD's integer polynomials at the
exact doubles ``d3``, ``r2``), of Horner's rule and of the product
(:data:`cuspidal.base.tolerances.LOCATE_ERROR_INFLATION`).  A point is *certified*
at a level when every disk meeting the segment ``[0, x]`` of the real axis is
isolated, centred on the axis and inside ``(0, x)``; the count of roots below
``x`` is then the number of those disks, exactly.  The points left undecided
are tried again with each coefficient summed exactly in rationals and rounded
once (a coefficient lost to cancellation, as next to ``d3 = 1``); those still
undecided (near a boundary, near a critical value of ``d3``, an
ill-conditioned root) go to the exact :func:`.locate.locate_cell`.
"""
from __future__ import annotations

import math
from fractions import Fraction
from functools import lru_cache

import numpy as np

from cuspidal.base.budgets import LOCATE_CHUNK
from cuspidal.base.numerics import batch_roots
from cuspidal.base.tolerances import LOCATE_ERROR_INFLATION
from cuspidal.base.validation import check_supported, positive_array

from .decomposition import cad
from .flintpoly import NAMES, frac, univariate
from .locate import OnBoundaryError, check_keywords, locate_cell

__all__ = ["BOUNDARY_LABEL", "locate_cells"]

#: The row that ``locate_cells(..., on_boundary="mark")`` gives a point on a
#: cell boundary (labels are 1-based, so no cell has a 0).
BOUNDARY_LABEL = (0, 0, 0)

_U = 2.0 ** -53  # the unit roundoff of doubles
_ON_BOUNDARY = ("raise", "mark")


def _gamma(k: int) -> float:
    """Higham's ``gamma_k = k u / (1 - k u)``: the relative error bound of ``k`` roundings."""
    return k * _U / (1.0 - k * _U)


def _terms(f, var: str, params: tuple) -> tuple:
    """``(degree in var, [(power of var, exponents of params, integer coefficient)], gamma)``.

    ``gamma`` bounds the relative error of one coefficient evaluated by
    :func:`_coefficients`: a term ``a x^e y^f`` takes ``e + f`` roundings
    (``|a| < 2^53`` is exact), a sum of ``m`` terms ``m - 1`` more.
    """
    idx = {n: i for i, n in enumerate(NAMES)}
    out = []
    for m, c in f.to_dict().items():
        m = tuple(int(e) for e in m)
        a = int(c)
        if abs(a) >= 2 ** 53:  # pragma: no cover - the CAD's coefficients are below 12
            raise ValueError("a coefficient of the CAD is not exact in a double")
        out.append((m[idx[var]], tuple(m[idx[p]] for p in params), float(a)))
    deg = max(t[0] for t in out)
    per_power = max(sum(1 for t in out if t[0] == k) for k in range(deg + 1))
    ops = max(sum(t[1]) for t in out) + per_power
    return deg, tuple(out), _gamma(ops + 1)


@lru_cache(maxsize=None)
def _tables() -> tuple:
    """The term tables of levels 2 and 3 and the critical values of ``d3`` as double intervals."""
    c = cad()
    level2 = tuple(_terms(f, "r2", ("d3",)) for f in c.level2_flint.values())
    level3 = tuple(_terms(f, "d4", ("d3", "r2")) for f in c.level3_flint.values())
    crit = []
    for cv in c.critical_values:
        lo, hi = cv.root.lo, cv.root.hi
        if lo != hi:
            p = univariate(c.level1_flint[cv.root.name], "d3")
            lo, hi = map(frac, p.refine_root(lo, hi, eps=Fraction(1, 10**30)))
        flo, fhi = float(lo), float(hi)
        flo = flo if Fraction(flo) <= lo else math.nextafter(flo, -math.inf)
        fhi = fhi if Fraction(fhi) >= hi else math.nextafter(fhi, math.inf)
        crit.append((flo, fhi, not cv.spurious))
    return level2, level3, tuple(crit)


def _powers(x: np.ndarray, top: int) -> list:
    """``[1, x, x^2, ..., x^top]`` by repeated products (``e - 1`` roundings for ``x^e``)."""
    out = [np.ones_like(x), x]
    for _ in range(top - 1):
        out.append(out[-1] * x)
    return out[: top + 1]


def _coefficients(table: tuple, powers: tuple) -> tuple[np.ndarray, np.ndarray]:
    """The coefficients (highest first) of one polynomial at every point, and their error bounds.

    ``powers[p][e]`` is the ``e``-th power of parameter ``p``; the bound of a
    coefficient is ``gamma`` times the sum of the absolute values of its terms.
    """
    deg, terms, gamma = table
    n = powers[0][0].shape[0]
    c = np.zeros((n, deg + 1))
    s = np.zeros((n, deg + 1))
    for k, exps, a in terms:
        t = a
        for p, e in enumerate(exps):
            if e:
                t = t * powers[p][e]
        c[:, deg - k] += t
        s[:, deg - k] += np.abs(t)
    return c, LOCATE_ERROR_INFLATION * gamma * s


def _rounded_coefficients(table: tuple, values: tuple) -> tuple[np.ndarray, np.ndarray]:
    """As :func:`_coefficients`, the sums exact (rationals at the doubles ``values``), rounded once.

    The second try on the points the float sums leave undecided (a coefficient
    lost to cancellation, as next to ``d3 = 1``): each coefficient is within
    ``u |c|`` of the exact one.  About 50 times faster than
    :func:`.locate.locate_cell` and 100 times slower than :func:`_coefficients`.
    """
    deg, terms, _ = table
    c = np.zeros((values[0].shape[0], deg + 1))
    for m, xs in enumerate(zip(*(v.tolist() for v in values))):
        qs = [Fraction(x) for x in xs]
        acc = [Fraction(0)] * (deg + 1)
        for k, exps, a in terms:
            t = Fraction(int(a))
            for q, e in zip(qs, exps):
                if e:
                    t *= q ** e
            acc[deg - k] += t
        c[m] = [float(q) for q in acc]
    return c, LOCATE_ERROR_INFLATION * _U * np.abs(c)


def _disks(c: np.ndarray, err: np.ndarray) -> tuple:
    """Inclusion disks of the roots of each row's polynomial: ``(ok, z, rho, isolated)``.

    ``c`` holds the float coefficients (highest first), ``err`` bounds their
    errors.  ``ok``: the leading coefficient is certainly not zero and the
    radii are finite; ``z``, ``rho``: the centres (the companion eigenvalues)
    and the radii (module docstring); ``isolated``: the disk meets no other.
    """
    n_pts, n = c.shape[0], c.shape[1] - 1
    lead = np.abs(c[:, 0])
    ok = lead > err[:, 0]
    if n == 0:
        empty = np.zeros((n_pts, 0))
        return ok, empty.astype(complex), empty, empty.astype(bool)
    with np.errstate(all="ignore"):
        ok &= np.all(np.isfinite(c[:, 1:] / c[:, :1]), axis=1)
    dummy = np.zeros(n + 1)
    dummy[[0, -1]] = 1.0, -1.0  # z^n - 1: well conditioned, its rows are discarded
    c = np.where(ok[:, None], c, dummy)
    err = np.where(ok[:, None], err, 0.0)
    z = batch_roots(c).astype(complex)
    az = np.abs(z)
    # |p(z)| by Horner's rule, and a bound on its error: the coefficients' errors
    # plus gamma_{8n} sum |c_k| |z|^k (a complex product and sum cost < 4 roundings)
    absc = _gamma(8 * n) * np.abs(c) + err
    pz = np.broadcast_to(c[:, :1], z.shape).astype(complex)
    bound = np.broadcast_to(absc[:, :1], z.shape).copy()
    for k in range(1, n + 1):
        pz = pz * z + c[:, k:k + 1]
        bound = bound * az + absc[:, k:k + 1]
    dist = np.abs(z[:, :, None] - z[:, None, :])
    eye = np.eye(n, dtype=bool)
    with np.errstate(all="ignore"):
        prod = np.prod(np.where(eye, 1.0, dist), axis=2)
        den = (lead - err[:, 0])[:, None] * prod
        # Smith's radius n |W_i|; the factor covers the rounding of the bound itself
        rho = LOCATE_ERROR_INFLATION * n * (np.abs(pz) + bound) / den
        sep = dist * (1 - 4 * _U) > (rho[:, :, None] + rho[:, None, :]) * (1 + 4 * _U)
    ok &= np.all(np.isfinite(rho) & np.isfinite(z), axis=1)
    return ok, z, rho, np.all(sep | eye, axis=2)


def _count_below(disks: tuple, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The number of roots in ``(0, x)``, and whether it is certified: every
    disk meeting ``[0, x]`` is isolated, centred on the real axis and inside
    ``(0, x)`` (then each holds one real root)."""
    ok, z, rho, isolated = disks
    re, im = z.real, z.imag
    with np.errstate(invalid="ignore"):
        lo = np.nextafter(re - rho, -np.inf)
        hi = np.nextafter(re + rho, np.inf)
        meets = np.abs(im) <= rho * (1 + 4 * _U)
    xx = x[:, None]
    relevant = meets & (hi >= 0) & (lo <= xx)
    good = (im == 0) & isolated & (lo > 0) & (hi < xx)
    return np.sum(relevant, axis=1), ok & np.all(~relevant | good, axis=1)


def _level(tables: tuple, values: tuple, inverse: np.ndarray, x: np.ndarray, rounded: bool) -> tuple:
    """``1 +`` the roots below ``x`` of every polynomial of a level; certified rows.

    The disks are computed once per distinct value of the parameters
    (``values``, 1-D arrays; ``inverse`` maps the points to them), the
    coefficients by :func:`_rounded_coefficients` if ``rounded``, else by
    :func:`_coefficients`.
    """
    count = np.ones(x.shape, dtype=np.int64)
    ok = np.ones(x.shape, dtype=bool)
    if not rounded:
        top = [max(max(t[1][p] for t in tab[1]) for tab in tables) for p in range(len(values))]
        powers = tuple(_powers(v, n) for v, n in zip(values, top))
    for tab in tables:
        coeffs = _rounded_coefficients(tab, values) if rounded else _coefficients(tab, powers)
        disks = tuple(a[inverse] for a in _disks(*coeffs))
        cnt, good = _count_below(disks, x)
        count += cnt
        ok &= good
    return count, ok


def _float_labels(d3: np.ndarray, r2: np.ndarray, d4: np.ndarray,
                  rounded: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """Labels ``(n, 3)`` from the float roots, and the rows whose labels are certified.

    ``rounded``: the coefficients by :func:`_rounded_coefficients` (the second try).
    """
    level2, level3, crit = _tables()
    ok = np.ones(d3.shape, dtype=bool)
    i = np.ones(d3.shape, dtype=np.int64)
    for lo, hi, zone in crit:
        ok &= (d3 < lo) | (d3 > hi)
        if zone:
            i += d3 > hi
    u3, inv3 = np.unique(d3, return_inverse=True)
    j, ok2 = _level(level2, (u3,), inv3.ravel(), r2, rounded)
    u32, inv32 = np.unique(np.stack([d3, r2], axis=1), axis=0, return_inverse=True)
    k, ok3 = _level(level3, (u32[:, 0], u32[:, 1]), inv32.ravel(), d4, rounded)
    return np.stack([i, j, k], axis=1), ok & ok2 & ok3


def _points(d3, d4, r2) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The coordinates as three float arrays of one length, checked."""
    arrs = []
    for name, v in (("d3", d3), ("d4", d4), ("r2", r2)):
        a = positive_array(name, v)
        check_supported(name, a)
        if a.ndim > 1:
            raise ValueError(f"{name} must be a number or a 1-D array; got shape {a.shape}")
        arrs.append(a)
    try:
        x3, x4, x2 = np.broadcast_arrays(*(np.atleast_1d(a) for a in arrs))
    except ValueError:
        raise ValueError("d3, d4 and r2 must have one length (or be numbers); got shapes "
                         f"{', '.join(str(a.shape) for a in arrs)}") from None
    return x3, x4, x2


def locate_cells(*args, d3=None, d4=None, r2=None, on_boundary: str = "raise") -> np.ndarray:
    """Labels ``(i, j, k)`` of the open cells holding many points, keyword-only.

    The same labels as :func:`.locate.locate_cell` point by point, some
    hundreds of times faster: float roots with a certified error bound
    (module docstring), and :func:`.locate.locate_cell` itself for the points
    that bound does not settle (near a cell boundary).

    Parameters
    ----------
    d3, d4, r2 : float or array_like of float, 1-D
        The manipulators, by keyword (the CAD's order ``d3, r2, d4`` differs
        from the public ``d3, d4, r2``); numbers and arrays of one length
        broadcast together.  Each value is taken as a double, exactly (a
        ``Fraction`` is rounded to the nearest double first; for exact
        rationals use :func:`.locate.locate_cell`).
    on_boundary : {"raise", "mark"}
        What a point on a cell boundary gets.  ``"raise"`` (the default):
        the :class:`.locate.OnBoundaryError` of :func:`.locate.locate_cell`,
        its message prefixed with the point's index (the first such point).
        ``"mark"``: the row :data:`BOUNDARY_LABEL` ``(0, 0, 0)``, never an
        exception for a boundary.  The same holds for a point at which
        :func:`.locate.locate_cell` finds the fibre not generic (a plain
        ``ValueError`` "on a cell boundary").

    Returns
    -------
    ndarray of int64, shape (n, 3)
        Row ``m`` is ``locate_cell(d3=d3[m], d4=d4[m], r2=r2[m])`` (or
        ``(0, 0, 0)`` on a boundary with ``on_boundary="mark"``); ``n`` is the
        common length (1 for three numbers, 0 for empty arrays).

    Raises
    ------
    TypeError
        If the coordinates are passed by position, one is missing, or one
        holds something other than real numbers (bools, strings, complex...).
    ValueError
        If a value is not finite and > 0 or outside the supported range
        ``[1e-5, 1e5]``, if the lengths differ or an array is not 1-D, if
        ``on_boundary`` is neither ``"raise"`` nor ``"mark"``; with
        ``on_boundary="raise"``, :class:`.locate.OnBoundaryError` (a
        subclass) for a point on a cell boundary.

    Examples
    --------
    Two manipulators of Table 4 of the paper, (a) in cell (1, 1, 1), and a
    point on the zone boundary ``d3 = 1``:

    >>> locate_cells(d3=[0.21, 1.0], d4=[0.05, 0.3], r2=[0.1, 0.3], on_boundary="mark").tolist()
    [[1, 1, 1], [0, 0, 0]]
    """
    check_keywords("locate_cells", args, d3, d4, r2)
    if not isinstance(on_boundary, str) or on_boundary not in _ON_BOUNDARY:
        raise ValueError(f"on_boundary must be 'raise' or 'mark'; got {on_boundary!r}")
    x3, x4, x2 = _points(d3, d4, r2)
    labels = np.zeros((x3.size, 3), dtype=np.int64)
    ok = np.zeros(x3.size, dtype=bool)
    for start in range(0, x3.size, LOCATE_CHUNK):
        part = slice(start, start + LOCATE_CHUNK)
        labels[part], ok[part] = _float_labels(x3[part], x2[part], x4[part])
    again = np.flatnonzero(~ok)
    if again.size:
        labels[again], ok[again] = _float_labels(x3[again], x2[again], x4[again], rounded=True)
    for m in np.flatnonzero(~ok):
        labels[m] = _exact(m, float(x3[m]), float(x4[m]), float(x2[m]), on_boundary)
    return labels


def _exact(m: int, d3: float, d4: float, r2: float, on_boundary: str) -> tuple:
    """:func:`.locate.locate_cell` of point ``m``, a boundary raised or marked."""
    try:
        return locate_cell(d3=d3, d4=d4, r2=r2)
    except OnBoundaryError as exc:
        if on_boundary == "mark":
            return BOUNDARY_LABEL
        raise OnBoundaryError(f"point {m}: {exc}", exc.surface, exc.level) from None
    except ValueError as exc:  # the fibre is not generic: locate_cell's "on a cell boundary"
        if on_boundary == "mark":
            return BOUNDARY_LABEL
        raise ValueError(f"point {m}: {exc}") from None
