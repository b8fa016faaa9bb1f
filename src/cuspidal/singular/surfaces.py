"""The one catalogue of the surfaces that separate parameter space.

Every surface ``p(d3, d4, r2) = 0`` across which a property of the
classification, or the cell structure of the CAD, can change is one
:class:`Surface` of :data:`CATALOGUE`, with its name, its meaning in one
sentence, its polynomial (a sympy expression in ``SYM.d3, SYM.d4, SYM.r2``),
its value, its analytic gradient and the normalised distance
``|p| / |grad p|`` to it, all vectorised over numpy arrays and taking the
arguments in the public order ``(d3, d4, r2)``.

The CAD (:mod:`cuspidal.cad`) *derives* the polynomials of levels 3, 2 and 1
by elimination and projection; this module only holds them, exactly as the
CAD writes them (same expanded form, same sign; ``tests/test_surfaces.py``
proves that the two agree), so that evaluating a surface needs no CAD.
Levels (the CAD's order ``d3, r2, d4``):

* level 3, role ``"cusps"``: the five surfaces where the number of cusps may
  change (:func:`cuspidal.cad.elimination`);
* level 2, role ``"projection"``: cylinders over curves of the ``(d3, r2)``
  plane where the ``d4``-sections of level 3 meet or escape;
* level 1, role ``"projection"``: the planes ``d3 = c`` that bound the CAD's
  five zones (the spurious critical values are not surfaces of anything);
* role ``"genericity"``: ``d4 = d3``, where the singular lines
  ``d3 + d4 cos theta3 = 0`` appear (not a surface of the CAD);
* role ``"nodes"``: ``r2^2 d4^2 = (d4^2 - 1)(d4^2 - d3^2)``, where the nodes
  reach ``z = 0`` (the resultant, with the spheres of :mod:`cuspidal.features.nodes`,
  of ``Z = 0``; not a surface of the CAD, and not a degeneracy).

A polynomial met twice (``d3 - 1`` is both a level-2 cylinder and a level-1
plane) is one entry; its other names are aliases.  The tangency of the
singular lines F1 with the curves F2 is the surface ``cusp_on_z0_minus``
(resp. ``cusp_on_z0_plus``) of the CAD, so its former names (``G-``,
``lines_tangent``, ...) are aliases of that entry; :func:`surface` accepts a
name, an alias or a label.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction
from functools import lru_cache

import numpy as np
import sympy as sp

from cuspidal.model import symbolic_family
from cuspidal.singular.surface_notation import NOTATION, tex_to_html

__all__ = [
    "Surface",
    "CATALOGUE",
    "DEGENERACY_ROLES",
    "surface",
    "names",
    "symbol",
    "notation",
    "surface_distances",
    "nearest_surface",
]

_D3, _D4, _R2 = symbolic_family.SYM.d3, symbolic_family.SYM.d4, symbolic_family.SYM.r2
_LOCALS = {"d3": _D3, "d4": _D4, "r2": _R2}

#: Roles whose surfaces make a manipulator degenerate (a property of the
#: classification changes across them); ``"projection"`` surfaces only bound
#: cells of the CAD.
DEGENERACY_ROLES = ("cusps", "genericity")


@dataclass(frozen=True)
class Surface:
    """One separating surface ``p(d3, d4, r2) = 0``.

    Attributes
    ----------
    name : str
        Its name (the CAD's name for a CAD polynomial).
    paper_name : str or None
        Its name in ``data/paper_formulas.json`` if the paper prints it.
    meaning : str
        What happens across it, in one sentence.
    polynomial : sympy.Expr
        ``p`` in ``SYM.d3, SYM.d4, SYM.r2``, with integer coefficients.
    role : str
        ``"cusps"``, ``"projection"`` or ``"genericity"`` (module docstring).
    levels : tuple of int
        The CAD levels it is a polynomial of (empty if not in the CAD).
    label : str
        The text :func:`cuspidal.classify` reports for a manipulator on it.
    aliases : tuple of str
        Other names of the same polynomial (possibly of the opposite sign).
    symbol : str
        Its name in the book's notation, as TeX (``G_-``, ``\\Delta_S``): the
        one name that prose, captions, legends, tables and the explorer use
        (:func:`symbol`, :func:`notation`).
    equation : str
        ``p = 0`` as the reader reads it, TeX.
    reading : str
        What happens across it, for the reader (TeX in ``$...$``, no code names).
    """

    name: str
    paper_name: str | None
    meaning: str
    polynomial: sp.Expr
    role: str
    levels: tuple[int, ...]
    label: str
    aliases: tuple[str, ...] = ()
    symbol: str = ""
    equation: str = ""
    reading: str = ""

    def value(self, d3, d4, r2):
        """``p(d3, d4, r2)``: a float, an array for array arguments (broadcast),
        or a sympy expression for sympy arguments."""
        if any(isinstance(v, sp.Basic) for v in (d3, d4, r2)):
            return _compiled(self.name)[0](d3, d4, r2)
        return _evaluate(_compiled(self.name)[0], d3, d4, r2)

    def exact_sign(self, d3, d4, r2) -> int:
        """The sign (-1, 0 or 1) of ``p`` at the point, exactly.

        The coordinates are taken as exact rationals (a float ``v`` as
        ``Fraction(v)``) and the integer polynomial is evaluated in rational
        arithmetic: no rounding, so the sign certifies the side of the surface.
        """
        q = [v if isinstance(v, Fraction) else Fraction(float(v)) for v in (d3, d4, r2)]
        value = _compiled_exact(self.name)(*q)
        return (value > 0) - (value < 0)

    def gradient(self, d3, d4, r2) -> np.ndarray:
        """The analytic gradient ``(dp/dd3, dp/dd4, dp/dr2)``, shape ``(3, *shape)``."""
        return np.asarray(_evaluate(_compiled(self.name)[1], d3, d4, r2), dtype=float)

    def distance(self, d3, d4, r2):
        """Normalised distance ``|p| / |grad p|`` from the point(s) to the surface.

        A first-order estimate of the Euclidean distance to ``p = 0`` in
        ``(d3, d4, r2)``: ``0`` where ``p = 0``, ``inf`` where the gradient
        vanishes and ``p != 0``.  A float for scalar arguments, else an array.
        """
        if all(isinstance(v, (float, int, np.floating, np.integer)) for v in (d3, d4, r2)):
            return self._scalar_distance(d3, d4, r2)
        p = np.asarray(self.value(d3, d4, r2), dtype=float)
        g3, g4, g2 = self.gradient(d3, d4, r2)
        # the squares are summed in the CAD's order (d3, r2, d4), as the CAD's
        # former evaluator did, so the distances are the same to the last bit
        gn = np.sqrt(g3 * g3 + g2 * g2 + g4 * g4)
        with np.errstate(divide="ignore", invalid="ignore"):
            dist = np.abs(p) / gn
        dist = np.where(gn == 0, np.where(p == 0, 0.0, np.inf), dist)
        return float(dist) if dist.ndim == 0 else dist


    def _scalar_distance(self, d3, d4, r2) -> float:
        """:meth:`distance` at one point, in Python floats (the same operations)."""
        value, grad = _compiled(self.name)
        d3, d4, r2 = float(d3), float(d4), float(r2)
        p = float(value(d3, d4, r2))
        g3, g4, g2 = (float(g) for g in grad(d3, d4, r2))
        gn = math.sqrt(g3 * g3 + g2 * g2 + g4 * g4)  # in the CAD's order, as below
        if gn == 0.0:
            return 0.0 if p == 0.0 else math.inf
        return abs(p) / gn


def _evaluate(fun, d3, d4, r2):
    """``fun`` (lambdified) at Python floats, point by point over broadcast arrays.

    Python's float power is the C library's ``pow``; numpy's array power may
    use other (SIMD) implementations that differ in the last bit from machine
    to machine.  Evaluating every point as Python floats makes the values the
    same for scalars and arrays, on every machine, and the same as the CAD's
    former scalar evaluator.  Returns a float / list for scalars, else an
    array of shape ``(*shape)`` / ``(k, *shape)``.
    """
    args = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (d3, d4, r2)))
    if args[0].ndim == 0:
        return fun(*(float(a) for a in args))
    vals = [fun(*p) for p in zip(*(a.ravel().tolist() for a in args))]
    out = np.array(vals, dtype=float)  # (n,) or (n, k)
    if not vals and isinstance(fun(1.0, 1.0, 1.0), list):  # no points: the gradient's shape
        out = np.zeros((0, 3))
    if out.ndim == 2:
        return out.T.reshape((out.shape[1], *args[0].shape))
    return out.reshape(args[0].shape)


def _entry(name, levels, role, poly, meaning, label=None, aliases=(), paper_name=None) -> Surface:
    symbol, equation, reading = NOTATION[name]
    return Surface(name, paper_name, meaning, sp.sympify(poly, locals=_LOCALS), role,
                   tuple(levels), label or name, tuple(aliases), symbol, equation, reading)


_TANGENCY_MINUS = "(d4^2 - d3^2)(1 - d3)^2 = r2^2 d3^2"
_TANGENCY_PLUS = "(d4^2 - d3^2)(1 + d3)^2 = r2^2 d3^2"

#: The catalogue: levels 3, 2, 1 of the CAD, then ``d4 = d3``.  Level 3 is in
#: the order of :func:`cuspidal.cad.elimination` except that the tangency at
#: ``theta2 = pi`` comes before the one at ``theta2 = 0``: where a point is on
#: several surfaces, :func:`cuspidal.classification.classify.degenerate_surface` names the
#: first, and this order keeps the names it gave before the catalogue.
CATALOGUE: tuple[Surface, ...] = (
    _entry("lead_S", (3,), "cusps", "d3 - d4*r2**2 - d4",
           "d4 (r2^2 + 1) = d3: the leading coefficient of the cusp sextic S(t) vanishes, "
           "so a cusp escapes to t = oo (theta3 = pi).",
           label="lead_S: d4 (r2^2 + 1) = d3 (a cusp at theta3 = pi)"),
    _entry("cusp_on_z0_minus", (3,), "cusps",
           "d3**4 - 2*d3**3 - d3**2*d4**2 + d3**2*r2**2 + d3**2 + 2*d3*d4**2 - d4**2",
           f"{_TANGENCY_MINUS}: a cusp reaches z = 0 with cos theta2 = -1, where the singular lines "
           "d3 + d4 cos theta3 = 0 (F1) are tangent to the curves F2 at theta2 = pi.",
           label="cusp_on_z0_minus: F1 line tangent to F2 at theta2 = pi",
           aliases=("G-", f"G-: {_TANGENCY_MINUS}", "lines_tangent")),
    _entry("cusp_on_z0_plus", (3,), "cusps",
           "d3**4 + 2*d3**3 - d3**2*d4**2 + d3**2*r2**2 + d3**2 - 2*d3*d4**2 - d4**2",
           f"{_TANGENCY_PLUS}: a cusp reaches z = 0 with cos theta2 = +1, where the singular lines "
           "d3 + d4 cos theta3 = 0 (F1) are tangent to the curves F2 at theta2 = 0.",
           label="cusp_on_z0_plus: F1 line tangent to F2 at theta2 = 0",
           aliases=("G+", f"G+: {_TANGENCY_PLUS}")),
    _entry("A_zero", (3,), "cusps", "d3**2 - d4**2 + r2**2",
           "d3^2 - d4^2 + r2^2 = 0 (the paper's first surface): a cusp of the critical curve has A = 0, "
           "where it meets the image of a singular line.",
           label="A_zero: d3^2 - d4^2 + r2^2 = 0 (a cusp meets a singular line's image)",
           paper_name="paper_surface_1"),
    _entry("disc_S", (3,), "cusps",
           "d3**6*d4**2 - d3**4*d4**4 + 3*d3**4*d4**2*r2**2 - 2*d3**4*d4**2 - 2*d3**2*d4**4*r2**2"
           " + 2*d3**2*d4**4 + 3*d3**2*d4**2*r2**4 + d3**2*d4**2 - d3**2*r2**2 - d4**4*r2**4"
           " - 2*d4**4*r2**2 - d4**4 + d4**2*r2**6 + 2*d4**2*r2**4 + d4**2*r2**2",
           "The octic factor of the discriminant of the cusp sextic (the paper's second surface, "
           "printed without its term -d4^4 r2^4): two cusps merge.",
           label="disc_S (two cusps merge)", paper_name="paper_surface_2"),
    _entry("lc_d4(cusp_on_z0_minus)", (2, 1), "projection", "d3 - 1",
           "d3 = 1: the coefficient (1 - d3)^2 of d4^2 in cusp_on_z0_minus vanishes, its d4-section "
           "escapes to infinity (a zone boundary).", aliases=("d3 - 1",)),
    _entry("disc_d4(disc_S)", (2,), "projection", "d3**4 + 2*d3**2*r2**2 - d3**2 + r2**4 + r2**2",
           "The curve of the (d3, r2) plane over which two d4-sections of disc_S meet (its fold)."),
    _entry("res_d4(lead_S,disc_S)", (2,), "projection",
           "d3**4*r2**2 + 2*d3**4 + 3*d3**2*r2**4 + 4*d3**2*r2**2 - 3*d3**2 + 3*r2**6 + 6*r2**4 + 3*r2**2",
           "The curve of the (d3, r2) plane over which lead_S meets disc_S."),
    _entry("res_d4(cusp_on_z0_plus,disc_S)", (2,), "projection",
           "2*d3**7 + 5*d3**6 + 6*d3**5*r2**2 + 11*d3**4*r2**2 - 10*d3**4 + 6*d3**3*r2**4"
           " + 8*d3**3*r2**2 - 10*d3**3 + 7*d3**2*r2**4 + 10*d3**2*r2**2 - 3*d3**2 + 2*d3*r2**6"
           " + 8*d3*r2**4 + 10*d3*r2**2 + r2**6 + 3*r2**4 + 3*r2**2",
           "The curve of the (d3, r2) plane over which cusp_on_z0_plus meets disc_S."),
    _entry("res_d4(cusp_on_z0_minus,A_zero)", (2, 1), "projection", "2*d3 - 1",
           "d3 = 1/2: cusp_on_z0_minus meets A_zero (on A_zero it reduces to r2^2 (1 - 2 d3)), "
           "a zone boundary.", aliases=("2*d3 - 1",)),
    _entry("res_d4(cusp_on_z0_minus,disc_S)", (2,), "projection",
           "2*d3**7 - 5*d3**6 + 6*d3**5*r2**2 - 11*d3**4*r2**2 + 10*d3**4 + 6*d3**3*r2**4"
           " + 8*d3**3*r2**2 - 10*d3**3 - 7*d3**2*r2**4 - 10*d3**2*r2**2 + 3*d3**2 + 2*d3*r2**6"
           " + 8*d3*r2**4 + 10*d3*r2**2 - r2**6 - 3*r2**4 - 3*r2**2",
           "The curve of the (d3, r2) plane over which cusp_on_z0_minus meets disc_S."),
    _entry("2*d3**2 - 3", (1,), "projection", "2*d3**2 - 3",
           "d3 = sqrt(3/2): the number of r2-sections of the level-2 curves changes (a zone boundary)."),
    _entry("2*d3 - 3", (1,), "projection", "2*d3 - 3",
           "d3 = 3/2: the number of r2-sections of the level-2 curves changes (a zone boundary)."),
    _entry("d4_eq_d3", (), "genericity", "-d3 + d4",
           "d4 = d3: the lines d3 + d4 cos theta3 = 0 of singular points appear (for d4 > d3), "
           "so aspects and genericity may change.",
           label="d3 = d4 (the F1 lines appear)", aliases=("G0", "G0: d4 = d3", "d3 = d4")),
    _entry("nodes_on_z0", (), "nodes", "d3**2*d4**2 - d3**2 - d4**4 + d4**2*r2**2 + d4**2",
           "r2^2 d4^2 = (d4^2 - 1)(d4^2 - d3^2): the nodes of the critical curves reach z = 0, where a "
           "pair of nodes (rho, +-z) meets and disappears, so the number of nodes and the void change.",
           label="nodes_on_z0: r2^2 d4^2 = (d4^2 - 1)(d4^2 - d3^2) (nodes reach z = 0)"),
)

_BY_NAME = {s.name: s for s in CATALOGUE}
_LOOKUP = {k: s for s in CATALOGUE for k in (s.name, s.label, *s.aliases)}


def surface(name: str) -> Surface:
    """The surface called ``name`` (a name, an alias or a label).

    Raises
    ------
    KeyError
        Naming the known names, if there is no such surface.

    Examples
    --------
    The tangency of the F1 lines with F2 at ``theta2 = pi`` is one surface:

    >>> surface("G-").name, surface("lines_tangent").name
    ('cusp_on_z0_minus', 'cusp_on_z0_minus')

    On ``A_zero`` at ``(d3, d4, r2) = (3/4, 5/4, 1)``, since
    ``9/16 - 25/16 + 1 = 0``:

    >>> surface("A_zero").distance(0.75, 1.25, 1.0)
    0.0
    """
    try:
        return _LOOKUP[name]
    except KeyError:
        raise KeyError(f"no surface {name!r}; the catalogue has {', '.join(_BY_NAME)}") from None


def symbol(name: str, fmt: str = "tex") -> str:
    """The book's name of the surface ``name`` (a name, an alias or a label).

    Parameters
    ----------
    name : str
    fmt : {"tex", "math", "html"}
        TeX (``G_-``), TeX in ``$...$`` (for matplotlib and MyST), or HTML
        (``G<sub>−</sub>``, for the explorer's page).

    Examples
    --------
    >>> symbol("cusp_on_z0_minus"), symbol("disc_S", "math"), symbol("A_zero", "html")
    ('G_-', '$\\\\Delta_S$', 'A<sub>0</sub>')
    """
    tex = surface(name).symbol
    if fmt == "tex":
        return tex
    if fmt == "math":
        return f"${tex}$"
    if fmt == "html":
        return tex_to_html(tex)
    raise ValueError(f"fmt must be 'tex', 'math' or 'html'; got {fmt!r}")


def notation(roles: tuple[str, ...] | None = None) -> tuple[tuple[str, str, str], ...]:
    """The rows ``(symbol, equation, reading)`` of the book's notation table (TeX),
    one per surface of ``roles`` (all if None), in catalogue order.

    Examples
    --------
    >>> notation(("genericity",))[0][:2]
    ('G_0', 'd_4 = d_3')
    """
    return tuple((s.symbol, s.equation, s.reading) for s in _select(roles))


def names(roles: tuple[str, ...] | None = None) -> tuple[str, ...]:
    """Names of the surfaces of the given roles (all if None), in catalogue order."""
    return tuple(s.name for s in _select(roles))


def _select(roles) -> tuple[Surface, ...]:
    if roles is None:
        return CATALOGUE
    known = {s.role for s in CATALOGUE}
    bad = set(roles) - known
    if bad:
        raise ValueError(f"roles must be among {sorted(known)}, got {sorted(bad)}")
    return tuple(s for s in CATALOGUE if s.role in roles)


@lru_cache(maxsize=None)
def _compiled(name: str):
    """``(p, grad p)`` of a surface, lambdified once (gradient in d3, d4, r2)."""
    e = _BY_NAME[name].polynomial
    args = (_D3, _D4, _R2)
    grad = [sp.diff(e, v) for v in args]
    return sp.lambdify(args, e, "numpy"), sp.lambdify(args, grad, "numpy")


@lru_cache(maxsize=None)
def _compiled_exact(name: str):
    """``p`` as a Python function of exact rationals (integer coefficients only)."""
    e = sp.expand(_BY_NAME[name].polynomial)
    return sp.lambdify((_D3, _D4, _R2), e, modules=[{}])


def surface_distances(d3, d4, r2, *, roles: tuple[str, ...] | None = None) -> dict:
    """Normalised distances ``|p| / |grad p|`` to every surface (of ``roles``).

    Parameters
    ----------
    d3, d4, r2 : float or array_like
        The point(s), in the public order.
    roles : tuple of str, optional
        Only the surfaces of these roles (e.g. :data:`DEGENERACY_ROLES`).

    Returns
    -------
    dict
        ``name -> distance`` (floats, or arrays for array arguments), in
        catalogue order.
    """
    return {s.name: s.distance(d3, d4, r2) for s in _select(roles)}


def nearest_surface(d3, d4, r2, *, roles: tuple[str, ...] | None = None):
    """``(name, distance)`` of the surface (of ``roles``) nearest to the point.

    Ties go to the first surface in catalogue order.  For array arguments,
    an array of names and an array of distances.
    """
    dist = surface_distances(d3, d4, r2, roles=roles)
    keys = list(dist)
    stacked = np.array(np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in dist.values())))
    best = np.argmin(stacked, axis=0)
    if stacked.ndim == 1:
        return keys[int(best)], float(stacked[int(best)])
    return np.array(keys, dtype=object)[best], np.take_along_axis(stacked, best[None], 0)[0]
