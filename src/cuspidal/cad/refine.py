"""The cells of the CAD that a further surface cuts, exactly.

The CAD of :mod:`.decomposition` is built on the surfaces where the number of
cusps may change.  A surface ``q = 0`` that is not among them (``d4 = d3``,
where the singular lines ``d3 + d4 cos theta3 = 0`` appear; ``nodes_on_z0``,
where the nodes reach ``z = 0``) may still cut a cell into pieces that differ
in another property (genericity, aspects; the number of nodes, the void).
:func:`cut_cells` decides which cells ``q = 0`` meets, without sampling:

1. ``q`` is added to the level-3 polynomials and the whole projection is
   recomputed (:func:`.projection.project` in ``d4``, then ``r2``): this is
   the CAD of the surfaces *and* ``q``, a refinement of the original one
   (every polynomial of the original CAD is among its polynomials);
2. every open cell of the refinement is built, with its exact rational
   sample point (exact root isolation at every level, :func:`.roots.stack`);
3. each sample is located in the original CAD (:func:`.locate.locate_cell`,
   exact) and the sign of ``q`` is evaluated there exactly (rationals).

A cell of the original CAD is open and connected, and the refinement is
sign-invariant for ``q``: the cell minus ``q = 0`` is, up to a set of lower
dimension, the union of the refined open cells it contains.  So ``q = 0``
cuts it exactly when these refined cells carry both signs of ``q``.  No
critical value of the refinement is dropped as spurious (a finer CAD is
still a CAD), so nothing here needs a certificate.
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from functools import lru_cache

import sympy as sp

from cuspidal.model import symbolic_family
from cuspidal.singular import surfaces

from .decomposition import cad
from .flintpoly import to_flint, univariate
from .locate import locate_cell
from .projection import project
from .roots import positive_roots, samples, stack

__all__ = ["PROPERTY_SURFACES", "RefinedCell", "refined_cells", "cut_cells", "split_cells"]

#: The catalogue's surfaces that are not surfaces of the CAD but across which
#: a property of the classification changes (roles ``"genericity"``: aspects,
#: genericity, homotopy class; ``"nodes"``: the number of nodes, the void).
PROPERTY_SURFACES = tuple(s.name for s in surfaces.CATALOGUE if s.role in ("genericity", "nodes"))


def _levels_with(name: str):
    """Levels 3, 2, 1 (flint polynomials by name) of the CAD with surface ``name`` added."""
    c = cad()
    level3 = dict(c.level3_flint)
    level3[name] = to_flint(surfaces.surface(name).polynomial)
    level2 = {n: e["poly"] for n, e in project(level3, "d4").items() if e["kept"]}
    level1 = {str(n): e["poly"] for n, e in project(level2, "r2").items() if e["kept"]}
    return level3, level2, level1


@dataclass(frozen=True)
class RefinedCell:
    """An open cell of the refined CAD.

    Attributes
    ----------
    label : tuple of int
        ``(i, j, k)`` of the cell of the original CAD that holds it.
    sign : int
        The sign (``+1`` or ``-1``) of the added surface's polynomial in it.
    sample : tuple of Fraction
        Its exact sample point ``(d3, r2, d4)`` (the CAD's order).
    """

    label: tuple[int, int, int]
    sign: int
    sample: tuple[Fraction, Fraction, Fraction]


@lru_cache(maxsize=None)
def refined_cells(name: str) -> tuple[RefinedCell, ...]:
    """The open cells of the CAD refined by the surface ``name``.

    Parameters
    ----------
    name : str
        A surface of :data:`cuspidal.singular.surfaces.CATALOGUE` (name or alias).

    Returns
    -------
    tuple of RefinedCell
        For every open cell of the refinement, in the order of its own
        labels: the label of the original cell holding it, the sign of the
        surface's polynomial there, and its exact sample point.
    """
    poly = surfaces.surface(name).polynomial
    level3, level2, level1 = _levels_with(name)
    crit = positive_roots({n: univariate(f, "d3") for n, f in level1.items()}, "d3")
    d3, d4, r2 = symbolic_family.SYM.d3, symbolic_family.SYM.d4, symbolic_family.SYM.r2
    out = []
    for x3 in samples(crit):
        for x2 in samples(stack(level2, "r2", {"d3": x3})):
            for x4 in samples(stack(level3, "d4", {"d3": x3, "r2": x2})):
                label = locate_cell(d3=x3, r2=x2, d4=x4)
                v = poly.subs({d3: sp.Rational(x3.numerator, x3.denominator),
                               d4: sp.Rational(x4.numerator, x4.denominator),
                               r2: sp.Rational(x2.numerator, x2.denominator)})
                if v == 0:  # cannot happen: the sample is in an open cell of the refinement
                    raise RuntimeError(f"the sample {(x3, x2, x4)} lies on {name}")
                out.append(RefinedCell(label, 1 if v > 0 else -1, (x3, x2, x4)))
    return tuple(out)


@lru_cache(maxsize=None)
def cut_cells(name: str) -> tuple[tuple[int, int, int], ...]:
    """Labels of the cells of the CAD that the surface ``name`` cuts, sorted.

    A cell is cut when the refined cells inside it carry both signs of the
    surface's polynomial (module docstring).
    """
    signs: dict = {}
    for rc in refined_cells(name):
        signs.setdefault(rc.label, set()).add(rc.sign)
    return tuple(sorted(lab for lab, s in signs.items() if len(s) == 2))


def split_cells(names: tuple[str, ...] = PROPERTY_SURFACES) -> list[dict[str, object]]:
    """Rows ``{i, j, k, surface}`` of ``data/split_cells.csv``: one per cut cell and surface.

    Sorted by cell, then by the surfaces' order in ``names``.
    """
    rows = [{"i": i, "j": j, "k": k, "surface": surfaces.surface(n).name}
            for n in names for (i, j, k) in cut_cells(n)]
    order = {surfaces.surface(n).name: p for p, n in enumerate(names)}
    return sorted(rows, key=lambda r: (r["i"], r["j"], r["k"], order[r["surface"]]))
