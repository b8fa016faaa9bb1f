"""The result of :func:`cuspidal.classification.classify.classify`: ``Classification`` and ``UnresolvedError``."""
from __future__ import annotations

import json
import textwrap
from dataclasses import asdict, dataclass

from cuspidal.model.kinematics import PAPER_ALPHA2, PAPER_ALPHA3

__all__ = ["Classification", "UnresolvedError"]

#: Width of the text of :meth:`Classification.__str__` (a layout choice, not a tolerance).
_TEXT_WIDTH = 96


class UnresolvedError(RuntimeError):
    """The regions of a manipulator's workspace could not be resolved.

    An internal safety net, not an expected outcome: raised by
    :func:`~cuspidal.classification.classify.classify` only when the sweep of the section fails its own
    consistency checks (two samples of one region with different numbers of
    solutions, or cusps without a region of four solutions) in doubles *and*
    at every raised precision of :data:`cuspidal.base.tolerances.PRECISE_DPS`.  No
    manipulator of the seeded near-surface scans (2,040 points at distances 0
    and 1e-12 ... 1e-3 of every surface) nor of the cell sweep of ``make
    data`` raises it.  The message names the nearest separating surface; such
    a manipulator is not put in a class.  With an offset ``r3 != 0`` there is
    no raised-precision route yet, and it is raised where the sweep in doubles
    fails: on an event (``surfaces_on`` not empty) with the sides given where
    they were found; off every event at ``|r3|`` or a length near ``1e5``, and
    rarely within about ``1e-7`` of ``d4^2 = d3^2 + r2^2`` (the seeded offset
    scan of ``tests/test_robustness.py``).

    Attributes
    ----------
    surfaces_on : tuple of str
        The surfaces within :data:`~cuspidal.classification.degeneracy.DEGENERACY_TOL` of the manipulator (as in
        :attr:`Classification.surfaces_on`); empty if none.
    sides : tuple of two Classification, or None
        For a manipulator on a surface, the classifications just off it on
        each side (as :attr:`Classification.sides`), which the message also
        summarises: what lies on both sides is known even where the point
        itself is not resolved.
    """

    def __init__(self, message: str, surfaces_on: tuple[str, ...] = (),
                 sides: tuple | None = None):
        super().__init__(message)
        self.surfaces_on = surfaces_on
        self.sides = sides


@dataclass(frozen=True)
class Classification:
    """The classification of one manipulator (paper, Sections 2 and 4).

    On a separating surface (``surfaces_on`` not empty) a property changes:
    the counts of the point itself are those of the limit configuration, and
    are not a class of the paper.  Two conventions follow and are the same
    throughout the book:

    * ``n_cusps`` on a surface is the certified count of the point itself
      (:func:`cuspidal.workspace.precise_sweep.certified_cusp_count`: the sextic's real
      roots isolated exactly), which for a float point within rounding of
      ``cusp_on_z0_minus``/``cusp_on_z0_plus`` (a cusp on ``z = 0``) or
      ``lead_S`` is one side's count; exactly on ``disc_S`` two cusps merge
      into one point.  :attr:`sides` gives both sides.
    * On ``d4 = d3`` the F1 lines are tangent to F2 and ``n_aspects_merged``
      counts the torus of the point itself (3 for Table 4 (c), ``d3 = d4 =
      0.21``), while the paper prints 4, the count of the side ``d4 > d3``
      (``sides[1]``: the non-generic side; ``sides[0]``, ``d4 < d3``, has 2).
      The paper's Table 4 (c) is thus read as the limit from ``d4 > d3``.

    Attributes
    ----------
    d3, d4, r2 : float
        The manipulator.
    n_cusps : int
        Cusp points in the half-plane section ``(rho >= 0, z)``.
    n_nodes : int
        Nodes (two distinct double roots) in the section.
    n_aspects : int
        Components of the torus minus the singular set (the definition).
    n_aspects_merged : int
        The same with regions touching only at a crossing point taken as one;
        the paper's counts agree with this convention.
    generic : bool
        No crossing of singular curves (paper, Section 2.3).
    n_ik_max : int
        2 (binary) or 4 (quaternary).
    homotopy : str or None
        ``'n(n2,n3)'`` for generic quaternary manipulators, else None.
    void : bool
        A region with no solution enclosed inside the workspace section.
    n_regions : int
        Regions of the section bounded by the critical curves.
    region_counts : tuple of int
        Their numbers of IK solutions, sorted.
    cuspidal : bool
        ``n_cusps > 0`` (the characterisation of the paper's reference [9]).
    degenerate : str or None
        The separating surface the manipulator lies on (within
        :data:`~cuspidal.classification.degeneracy.DEGENERACY_TOL`; the first of :attr:`surfaces_on`), or
        ``'tangency of singular curves'``, or None.
    surfaces_on : tuple of str
        The labels of *every* separating surface of the catalogue within
        :data:`~cuspidal.classification.degeneracy.DEGENERACY_TOL` (empty for a non-degenerate manipulator; a
        point where surfaces meet is on several).
    sides : tuple of two Classification, or None
        For a manipulator on a surface (``surfaces_on`` not empty): the
        classifications of the manipulators just off the first surface on
        each side, ``(p < 0 side, p > 0 side)``, at a distance along its
        normal where both are non-degenerate, with the side of every
        surface certified by exact rational signs (:func:`~cuspidal.classification.degeneracy.side_points`).
        None when not on a surface, or when no such pair was found (then
        :attr:`sides_note` says why).
    sides_note : str or None
        How the sides were found (distance along the normal) or why not.
    r3 : float
        The offset (0 for the paper's family).  With ``r3 != 0`` (the paper's
        future work) ``generic`` and ``homotopy`` are read from the singular
        arcs (:mod:`cuspidal.singular.offset`), and ``surfaces_on`` / ``degenerate``
        name the near-coincident events of the manipulator's own critical
        curves (:func:`cuspidal.workspace.offset_degeneracy.offset_events`: the
        separating surfaces of the four-parameter family are not known in
        closed form); ``sides`` are then the classifications just off the
        event along its normal, or along a coordinate axis where no normal is
        known, certified on its two sides by an exact sign or by a count the
        event changes (:func:`cuspidal.classification.classify_offset.offset_sides`;
        other events between them are not excluded).  ``as_dict`` (and the JSON)
        has the key ``r3``, after ``r2``, only when ``r3 != 0``, so the
        output of ``r3 = 0`` is unchanged.
    alpha2, alpha3, r4 : float
        The twists and ``r4`` of a general 3R
        (:mod:`cuspidal.classification.classify_general`; the paper's by
        default).  ``as_dict`` has them, after ``r3``, only for a general 3R;
        ``homotopy`` is then read from its singular set, ``surfaces_on`` is
        empty (no catalogue of separating surfaces is known) and ``sides`` None.
    """

    d3: float
    d4: float
    r2: float
    n_cusps: int
    n_nodes: int
    n_aspects: int
    n_aspects_merged: int
    generic: bool
    n_ik_max: int
    homotopy: str | None
    void: bool
    n_regions: int
    region_counts: tuple[int, ...]
    cuspidal: bool
    degenerate: str | None
    surfaces_on: tuple[str, ...] = ()
    sides: tuple[Classification, Classification] | None = None
    sides_note: str | None = None
    r3: float = 0.0
    alpha2: float = PAPER_ALPHA2
    alpha3: float = PAPER_ALPHA3
    r4: float = 0.0

    @classmethod
    def from_parts(cls, m, *, n_cusps: int, regions, asp, generic: bool, homotopy: str | None,
                   surfaces_on: tuple[str, ...] = (), **extra) -> Classification:
        """The classification assembled from its computed parts.

        Parameters
        ----------
        m : Manipulator
        n_cusps : int
        regions : cuspidal.workspace.regions.Regions
            The workspace regions (nodes, counts, ``n_ik_max``, void).
        asp : cuspidal.features.aspects.Aspects
            The aspects (strict and merged counts, tangency).
        generic : bool
        homotopy : str or None
        surfaces_on : tuple of str
            The surfaces (or, with ``r3 != 0``, the events) the manipulator lies
            on; the first is reported as ``degenerate``, else a tangency of the
            singular curves if ``asp`` found one.
        **extra
            The remaining fields (``sides``, ``sides_note``, ``r3``).
        """
        degenerate = surfaces_on[0] if surfaces_on else None
        if degenerate is None and asp.tangency:
            degenerate = "tangency of singular curves"
        return cls(
            d3=m.d3, d4=m.d4, r2=m.r2,
            n_cusps=n_cusps,
            n_nodes=len(regions.nodes),
            n_aspects=asp.n_aspects,
            n_aspects_merged=asp.n_aspects_merged,
            generic=generic,
            n_ik_max=regions.n_ik_max,
            homotopy=homotopy,
            void=regions.void,
            n_regions=regions.n_regions,
            region_counts=tuple(regions.counts()),
            cuspidal=n_cusps > 0,
            degenerate=degenerate,
            surfaces_on=surfaces_on,
            **extra,
        )

    @property
    def general(self) -> bool:
        """Whether the manipulator is a general 3R (twists other than the paper's, or ``r4 != 0``)."""
        return (self.alpha2, self.alpha3, self.r4) != (PAPER_ALPHA2, PAPER_ALPHA3, 0.0)

    def _twists_text(self, fmt: str) -> str:
        if not self.general:
            return ""
        return (f", alpha2 = {self.alpha2:{fmt}}, alpha3 = {self.alpha3:{fmt}}, "
                f"r4 = {self.r4:{fmt}}")

    @property
    def kind(self) -> str:
        """``'binary'`` or ``'quaternary'``."""
        return "quaternary" if self.n_ik_max == 4 else "binary"

    def as_dict(self) -> dict:
        """A JSON-ready dictionary."""
        d = asdict(self)
        r3 = d.pop("r3")
        twists = {k: d.pop(k) for k in ("alpha2", "alpha3", "r4")}
        after = [("r3", r3)] if r3 != 0.0 or self.general else []
        after += list(twists.items()) if self.general else []
        if after:  # the keys only with an offset or a general 3R, after r2: r3 = 0 unchanged
            d = {k: v for key, val in d.items()
                 for k, v in ([(key, val), *after] if key == "r2" else [(key, val)])}
        d["region_counts"] = list(self.region_counts)
        d["surfaces_on"] = list(self.surfaces_on)
        d["sides"] = None if self.sides is None else [s.as_dict() for s in self.sides]
        d["kind"] = self.kind
        return d

    def to_json(self) -> str:
        return json.dumps(self.as_dict(), indent=2, sort_keys=False)

    def __str__(self) -> str:
        cls = self.homotopy if self.homotopy else ("n.g." if not self.generic else "-")
        lines = [
            f"manipulator   d3 = {self.d3:g}, d4 = {self.d4:g}, r2 = {self.r2:g}"
            + (f", r3 = {self.r3:g}" if self.r3 != 0.0 else "") + self._twists_text("g") + " (d2 = 1)",
            f"cuspidal      {'yes' if self.cuspidal else 'no'} ({self.n_cusps} cusp points)",
            f"IK solutions  {self.kind} (at most {self.n_ik_max})",
            f"generic       {'yes' if self.generic else 'no'}",
            f"aspects       {self.n_aspects_merged} (merged at crossings), {self.n_aspects} (strict)",
            f"homotopy      {cls}",
            f"nodes         {self.n_nodes}",
            f"regions       {self.n_regions} with {list(self.region_counts)} solutions",
            f"void          {'yes' if self.void else 'no'}",
            f"degenerate    {self.degenerate if self.degenerate else 'no'}",
        ]
        for name in self.surfaces_on[1:]:
            lines.append(f"              also on {name}")
        if self.surfaces_on:
            if self.sides is None:
                lines.append(f"sides         not found ({self.sides_note})")
            else:
                lines.append(textwrap.fill(f"sides         {self.sides_note}", _TEXT_WIDTH,
                                           subsequent_indent=" " * 14))
                for label, side in zip(("p < 0", "p > 0"), self.sides):
                    lines.append(textwrap.fill(f"  {label}: " + side.summary(), _TEXT_WIDTH,
                                               subsequent_indent=" " * 9))
        return "\n".join(lines)

    def summary(self) -> str:
        """One line: the manipulator and its class."""
        cls = self.homotopy if self.homotopy else ("n.g." if not self.generic else "-")
        r3 = (f", r3 = {self.r3:.12g}" if self.r3 != 0.0 else "") + self._twists_text(".12g")
        return (f"d3 = {self.d3:.12g}, d4 = {self.d4:.12g}, r2 = {self.r2:.12g}{r3}: "
                f"{self.n_cusps} cusps, {self.kind}, {'generic' if self.generic else 'non-generic'}, "
                f"aspects {self.n_aspects_merged} ({self.n_aspects} strict), homotopy {cls}, "
                f"{self.n_nodes} nodes, regions {list(self.region_counts)}, "
                f"void {'yes' if self.void else 'no'}")
