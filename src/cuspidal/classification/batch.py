"""The classification of many manipulators at once: :func:`classify_many`.

Every field of :class:`~cuspidal.classification.result.Classification` for arrays of
``(d3, d4, r2)``, from sign conditions, with the certified
:func:`~cuspidal.classification.classify.classify` wherever a sign is not certain.

The rules (``r3 = 0``)
----------------------
Write ``w = d4^2``, ``u = d3^2 + r2^2`` and ``L = [d4 > d3]`` (the singular
lines ``F1: d3 + d4 cos theta3 = 0`` exist, :mod:`cuspidal.singular.singularities`).
The sign conditions are read from polynomials of the catalogue
(:mod:`cuspidal.singular.surfaces`), whose signs are certified by a bound on their
rounding error, and checked against the closed forms of
:mod:`cuspidal.criteria`:

* ``Q`` (quaternary, ``d4 > quaternary_bound``): ``disc_S = -Q' w^2 + u Q' w
  - d3^2 r2^2`` is a quadratic in ``w`` whose roots add up to ``u``, and its
  root ``quaternary_bound^2 = (u - F / sqrt(Q'))/2`` is the lower one where
  ``F = u^2 + r2^2 - d3^2`` (the catalogue's ``disc_d4(disc_S)``) is > 0, the
  upper one where ``F < 0``.  So between the roots (``disc_S > 0``) ``Q = [F >
  0]``, and outside them ``Q = [2 w > u]`` (above both);
* ``P = [d4 > z0_plus]``: ``cusp_on_z0_plus = (1 + d3)^2 (z0_plus^2 - w) < 0``;
  ``M = [d4 > z0_minus]``: ``cusp_on_z0_minus = (1 - d3)^2 (z0_minus^2 - w) < 0``;
* ``V`` (void, ``d4 < (s2 - s1)/2``) and ``F`` (``d4 > (s1 + s2)/2``):
  ``nodes_on_z0 = -(w - void^2)(w - nodes_far^2)`` (roots adding up to
  ``1 + u``) is < 0, with ``2 w < 1 + u`` resp. ``2 w > 1 + u``.

Then ``n_ik_max = 2 + 2 Q``, ``n_cusps`` and ``n_nodes`` are the closed forms
of :func:`cuspidal.criteria.cusp_count` and :func:`~cuspidal.criteria.n_nodes`
(in ``P, M, Q, V, F``), ``void = V``, ``cuspidal = n_cusps > 0``, and:

* **crossings** (genericity): on the line ``theta3 = +a`` (``cos a = -d3/d4``,
  ``sin a = S/d4``, ``S = sqrt(w - d3^2)``) the ``F2`` equation gives ``cos
  theta2 = -S / (d3 (r2 + S))``, a crossing iff ``S (1 - d3) <= d3 r2``:
  ``d3 >= 1`` or ``not M``.  On ``theta3 = -a``, ``cos theta2 = -S / (d3 (S -
  r2))``: a crossing iff ``not P`` (``S < r2``) or ``d3 > 1`` and ``M``
  (``S > r2``).  With ``k`` the number of lines that cross (each at two points
  ``theta2 = +-phi``), ``generic = not (L and k > 0)``; ``z0_plus < z0_minus``
  makes this ``not L or (d3 < 1 and M)``;
* **aspects**: the curves are graphs over ``theta2`` (two ``F2``, ``2 L``
  lines), so without crossings the torus is cut into ``2 + 2 L`` bands; a
  line crossing a curve at ``+-phi`` pinches the band between them twice and
  cuts a lens off it: ``n_aspects = 2 + 2 L + k`` and, the lens joined through
  its crossings, ``n_aspects_merged = 2 + 2 L``;
* **homotopy** (generic and quaternary only, else None): each ``F2`` curve and
  each line winds once along ``theta2``, class ``(1, 0)``, so ``2(1,0)``
  without lines and ``4(1,0)`` with them;
* **regions** (``n_regions``, ``region_counts``): constant on each domain of
  :func:`cuspidal.criteria.topology_code` with ``lines=True`` (the chapter
  "After the paper"); the value of a domain is that of ``classify`` at the
  representative of :func:`cuspidal.criteria.topology_domains` (the paper's
  method: one test point per domain), computed once.  A point of a domain
  without a representative goes to ``classify``.  The region sweep of
  ``classify`` itself reports *more* regions than its domain has next to
  ``cusp_on_z0_minus``, ``cusp_on_z0_plus`` and ``disc_S`` (up to a relative
  distance of about 1e-4; along one normal, with no surface crossed, 10, 8,
  then 5 regions) and at large ratios of the lengths: with ``regions="sweep"``
  (the default) those points go to ``classify``, with ``regions="domain"``
  they get the domain's counts;
* ``degenerate`` is None (the degenerate points go to ``classify``).

Certification
-------------
A point goes to :func:`~cuspidal.classification.classify.classify` (and gets exactly its
answer, ``degenerate`` included) when ``r3 != 0``, when its normalised
distance to a surface of degeneracy (:data:`cuspidal.classification.degeneracy.SURFACES`),
widened by the rounding bound :data:`~cuspidal.base.tolerances.BATCH_ROUND_TOL`,
is below :data:`~cuspidal.base.tolerances.BATCH_DEGENERACY_FACTOR` times
:data:`~cuspidal.classification.degeneracy.DEGENERACY_TOL`, when the sign of
``nodes_on_z0`` or of ``F`` is within that rounding bound, when the closed forms of
:mod:`cuspidal.criteria` disagree with the signs, when its domain has no
representative, or when the largest of ``(1, d3, d4, r2)`` exceeds
:data:`~cuspidal.base.tolerances.BATCH_RATIO_MAX` times the smallest (there the node
count of ``classify`` departs from the closed form); with ``regions="sweep"``
also within :data:`~cuspidal.base.tolerances.BATCH_REGION_BAND` of the three surfaces
above or beyond the ratio :data:`~cuspidal.base.tolerances.BATCH_REGION_RATIO`.
Every other answer is a certified sign condition.  Those two bands and the
ratios are read from the seeded sample ``data/classify_sample.csv``
(:mod:`cuspidal.studies.classify_sample`), not proved: they mark where ``classify``
itself departs from the closed forms.

With ``cell=True`` the key ``cell`` is the CAD cell label of
:func:`cuspidal.cad.locate_cells`.
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np

from cuspidal import criteria
from cuspidal.base.budgets import BATCH_CHUNK
from cuspidal.base.validation import SUPPORTED_MAX, SUPPORTED_MIN, check_supported, positive_array, real_array
from cuspidal.cad import locate_cells
from cuspidal.classification.batch_signs import signs
from cuspidal.classification.classify import classify
from cuspidal.classification.classify_offset import check_offset_supported
from cuspidal.classification.result import UnresolvedError
from cuspidal.model.kinematics import Manipulator

__all__ = ["FIELDS", "classify_many"]

#: The keys of the result of :func:`classify_many`: the fields of
#: :class:`~cuspidal.classification.result.Classification` it computes, then ``fallback``.
FIELDS = ("n_cusps", "n_nodes", "n_aspects", "n_aspects_merged", "generic", "n_ik_max",
          "homotopy", "void", "n_regions", "region_counts", "cuspidal", "degenerate")

_INT_FIELDS = ("n_cusps", "n_nodes", "n_aspects", "n_aspects_merged", "n_ik_max", "n_regions")
_BOOL_FIELDS = ("generic", "void", "cuspidal")
_STR_FIELDS = ("homotopy", "region_counts", "degenerate")


@lru_cache(maxsize=None)
def region_table() -> dict[int, tuple[int, str]]:
    """``topology_code(lines=True) -> (n_regions, region_counts)`` from ``classify`` at
    the representative of each domain of :func:`cuspidal.criteria.topology_domains`."""
    out = {}
    for d in criteria.topology_domains(n=40, lines=True):
        c = classify(d.representative)
        if not c.surfaces_on:
            out[int(d.code)] = (c.n_regions, ";".join(map(str, c.region_counts)))
    return out


def _block(d3, d4, r2, sweep: bool = True) -> tuple[dict, np.ndarray]:
    """The fields of one block of ``r3 = 0`` points and the mask to hand to ``classify``."""
    s, hand = signs(d3, d4, r2, sweep)
    Q, P, M, V, F, L = (s[k] for k in "QPMVFL")
    below = d3 < 1.0
    n_cusps = np.where(Q, np.where(below, 4 - 2 * P - 2 * M, 4 - 2 * (P & ~M)), 0)
    n_nodes = 2 * ((Q & V) | F)
    code = criteria.topology_code(d3, d4, r2, lines=True)
    mine = 10000 * L + 1000 * Q + 100 * n_cusps + 10 * n_nodes + V
    hand |= code != mine  # the closed forms disagree with the signs: rounding, let classify decide
    k = L * (((d3 >= 1.0) | ~M).astype(int) + (~P | ((d3 > 1.0) & M)).astype(int))
    generic = ~L | (k == 0)
    table = region_table()
    codes = np.array(sorted(table), dtype=np.int64)
    pos = np.clip(np.searchsorted(codes, code), 0, max(len(codes) - 1, 0))
    known = codes[pos] == code if len(codes) else np.zeros(code.shape, dtype=bool)
    hand |= ~known
    n_reg = np.array([table[c][0] for c in codes] or [0], dtype=np.int64)
    counts = np.array([table[c][1] for c in codes] or [""], dtype=object)
    homotopy = np.full(d3.shape, None, dtype=object)
    homotopy[generic & Q & ~L] = "2(1,0)"
    homotopy[generic & Q & L] = "4(1,0)"
    out = {
        "n_cusps": n_cusps.astype(np.int64), "n_nodes": n_nodes.astype(np.int64),
        "n_aspects": (2 + 2 * L + k).astype(np.int64),
        "n_aspects_merged": (2 + 2 * L).astype(np.int64),
        "generic": generic, "n_ik_max": (2 + 2 * Q).astype(np.int64), "homotopy": homotopy,
        "void": V, "n_regions": n_reg[pos], "region_counts": counts[pos],
        "cuspidal": n_cusps > 0, "degenerate": np.full(d3.shape, None, dtype=object),
    }
    return out, hand


def _arguments(d3, d4, r2, r3):
    arrays = []
    for name, v in (("d3", d3), ("d4", d4), ("r2", r2)):
        a = positive_array(name, v)
        check_supported(name, a)
        arrays.append(a)
    off = real_array("r3", r3, "finite real numbers (signed offsets over d2; 0 is the paper's family)")
    bad = (off != 0.0) & ~((np.abs(off) >= SUPPORTED_MIN) & (np.abs(off) <= SUPPORTED_MAX))
    if np.any(bad):
        check_offset_supported(float(off[bad][0]))
    try:
        return np.broadcast_arrays(*arrays, off)
    except ValueError:
        shapes = ", ".join(f"{n} {np.shape(a)}" for n, a in zip(("d3", "d4", "r2", "r3"),
                                                               (*arrays, off)))
        raise ValueError(f"d3, d4, r2, r3 must broadcast to one shape; got {shapes}") from None


def classify_many(d3, d4, r2, r3=0.0, *, regions: str = "sweep", unresolved: str = "raise",
                  cell: bool = False) -> dict[str, np.ndarray]:
    """Classify many manipulators: every field of :func:`~cuspidal.classification.classify.classify`, vectorised.

    Parameters
    ----------
    d3, d4, r2 : array_like
        Lengths over ``d2``, broadcast together; each in the supported range
        ``[1e-5, 1e5]`` (:mod:`cuspidal.base.tolerances`).
    r3 : array_like, optional
        The offset (broadcast).  Where ``r3 != 0`` every point is classified by
        :func:`~cuspidal.classification.classify.classify` itself, one by one (no closed
        forms are known with an offset): slow.
    regions : {"sweep", "domain"}
        ``"sweep"`` (the default): ``n_regions`` and ``region_counts`` are
        those of the region sweep of :func:`~cuspidal.classification.classify.classify`,
        exactly; next to the surfaces ``cusp_on_z0_minus``,
        ``cusp_on_z0_plus``, ``disc_S`` and at large ratios of the lengths,
        where the sweep reports more regions than the point's domain has, the
        point is handed to ``classify``
        (:data:`~cuspidal.base.tolerances.BATCH_REGION_BAND`,
        :data:`~cuspidal.base.tolerances.BATCH_REGION_RATIO`): a few percent of a
        box reaching down to small lengths.  ``"domain"``: they are those of
        the point's topology domain (module docstring) there too, and only
        the points near a surface of degeneracy or at length ratios above
        :data:`~cuspidal.base.tolerances.BATCH_RATIO_MAX` go to ``classify``: much
        faster, and every other field is still ``classify``'s.
    unresolved : {"raise", "mark"}
        Where ``classify``, called on a point handed to it, raises
        :class:`~cuspidal.classification.result.UnresolvedError`: raise it
        (``"raise"``, the default), or mark the point (``"mark"``): its counts
        ``-1``, its booleans False, its strings None, and its message in the
        key ``unresolved`` (None at every other point).
    cell : bool
        Also the key ``cell``: the label ``(i, j, k)`` of the CAD cell of
        each point (``r3`` ignored), from :func:`cuspidal.cad.locate_cells`,
        ``(0, 0, 0)`` for a point on a cell boundary (its ``BOUNDARY_LABEL``).
        Off by default: on points drawn at random (each its own ``(d3, r2)``
        column) it costs far more than the classification.

    Returns
    -------
    dict of ndarray
        One array of the broadcast shape per field of
        :class:`~cuspidal.classification.result.Classification`, under its name
        (:data:`FIELDS`): ``int64`` for the counts, ``bool`` for ``generic``,
        ``void``, ``cuspidal``, and object arrays for ``homotopy`` and
        ``degenerate`` (a str or None, as in ``Classification``) and
        ``region_counts`` (the sorted counts joined by ``;``, e.g. ``'0;2;4'``
        for ``(0, 2, 4)``: ``';'.join(map(str, c.region_counts))``).  The
        key ``fallback`` (bool) marks the points classified by
        :func:`~cuspidal.classification.classify.classify` (module docstring), the key
        ``unresolved`` (object) the message of an unresolved point or None;
        with ``cell``, the key ``cell``: ``int64`` of shape ``(*shape, 3)``.

    Raises
    ------
    TypeError
        If a parameter is not real numbers (e.g. a string, a bool, complex).
    ValueError
        If a length is not finite and > 0, or outside ``[1e-5, 1e5]``; if
        ``r3`` is not finite, or nonzero with ``|r3|`` outside that range; if
        the shapes do not broadcast (the message names the parameter).
    UnresolvedError
        With ``unresolved="raise"``, where :func:`~cuspidal.classification.classify.classify`,
        called on a point handed to it, raises it.

    Examples
    --------
    Table 4 (a), (d) and (h) of the paper:

    >>> c = classify_many([0.21, 1.36, 1.97], [0.05, 0.75, 1.54], [0.1, 0.35, 1.0])
    >>> c["n_cusps"].tolist(), c["homotopy"].tolist(), c["region_counts"].tolist()
    ([0, 4, 4], [None, '2(1,0)', '2(1,0)'], ['0;0;2', '0;0;2;4;4', '0;2;4'])
    """
    if regions not in ("sweep", "domain"):
        raise ValueError(f"regions must be 'sweep' or 'domain'; got {regions!r}")
    if not isinstance(cell, (bool, np.bool_)):
        raise TypeError(f"cell must be True or False; got {cell!r}")
    if unresolved not in ("raise", "mark"):
        raise ValueError(f"unresolved must be 'raise' or 'mark'; got {unresolved!r}")
    a3, a4, a2, off = _arguments(d3, d4, r2, r3)
    shape = a3.shape
    f3, f4, f2, fo = (np.ascontiguousarray(a).ravel() for a in (a3, a4, a2, off))
    n = f3.size
    out = {k: np.zeros(n, dtype=np.int64) for k in _INT_FIELDS}
    out.update({k: np.zeros(n, dtype=bool) for k in _BOOL_FIELDS})
    out.update({k: np.full(n, None, dtype=object) for k in _STR_FIELDS})
    hand = fo != 0.0
    zero = np.flatnonzero(~hand)
    for start in range(0, zero.size, BATCH_CHUNK):
        idx = zero[start:start + BATCH_CHUNK]
        vals, h = _block(f3[idx], f4[idx], f2[idx], regions == "sweep")
        for k in FIELDS:
            out[k][idx] = vals[k]
        hand[idx] = h
    out["unresolved"] = np.full(n, None, dtype=object)
    for i in np.flatnonzero(hand):
        try:
            c = classify(Manipulator(float(f3[i]), float(f4[i]), float(f2[i]), float(fo[i])))
        except UnresolvedError as exc:
            if unresolved == "raise":
                raise
            for k in _INT_FIELDS:
                out[k][i] = -1
            for k in _BOOL_FIELDS:
                out[k][i] = False
            for k in _STR_FIELDS:
                out[k][i] = None
            out["unresolved"][i] = str(exc)
            continue
        for k in FIELDS:
            out[k][i] = getattr(c, k)
        out["region_counts"][i] = ";".join(map(str, c.region_counts))
    out["fallback"] = hand
    result = {k: v.reshape(shape) for k, v in out.items()}
    if cell:
        labels = locate_cells(d3=f3, d4=f4, r2=f2, on_boundary="mark")
        result["cell"] = labels.reshape((*shape, 3))
    return result
