"""The comparison of the computed classes with the paper's Tables 1-3, and the
paper's claims (Sections 4 and 6) checked on the computed rows.

The transcription of the paper (``data/paper_tables.csv``) is read here
only, for the comparison: no computation of a property reads it.

Every difference gets a :class:`Reason`, a short code decided from the data;
:data:`REASON_TEXT` turns a code into the sentence written in
``data/comparison.csv`` and :data:`REASON_SHORT` into the word the book
uses.  Code reads codes, never the sentences.
"""
from __future__ import annotations

import enum
from collections import Counter
from dataclasses import dataclass
from typing import Callable, Iterable, Sequence

from cuspidal.base import paths, tables

__all__ = [
    "COMPARED", "COMPARISON_COLUMNS", "COMPUTED_NAME", "Reason", "REASON_TEXT", "REASON_SHORT",
    "reason_text", "normalise", "compare_with_paper", "compare_tables", "read_paper_tables",
    "write_comparison", "Claim", "CLAIMS", "check_claims",
]

#: Columns of the paper's tables that are compared.
COMPARED = ("n_cusps", "n_ik_max", "generic", "n_aspects", "homotopy")
COMPARISON_COLUMNS = ("i", "j", "k", "property", "paper", "computed", "agree", "reason")
#: The paper's aspect counts take regions touching only at a crossing point
#: as one (see :mod:`cuspidal.aspects`): for the count of agreeing cells
#: (:func:`compare_tables`) its ``n_aspects`` is the computed ``n_aspects_merged``.
COMPUTED_NAME = {"n_aspects": "n_aspects_merged"}


class Reason(str, enum.Enum):
    """Why a computed property differs from the paper's (decided in this order)."""

    AGREE = "agree"
    NOT_COMPUTED = "not-computed"
    CONVENTION = "convention"
    MERGED_IN_PART = "merged-in-part"
    FOLLOWS = "follows"
    NON_HOMOGENEOUS = "non-homogeneous"
    NOT_SEEN = "not-seen"
    PAPER_ERROR = "paper-error"
    NO_HOMOGENEITY = "no-homogeneity"


#: The sentence of each reason (``{n_samples}``: samples of the cell).
REASON_TEXT = {
    Reason.AGREE: "",
    Reason.NOT_COMPUTED: "cell not computed",
    Reason.CONVENTION: ("aspect-counting convention: the paper's count is the merged count "
                        "(regions touching at a crossing taken as one)"),
    Reason.MERGED_IN_PART: ("non-homogeneous cell: the paper's count is the merged count in part "
                            "of the cell only"),
    Reason.FOLLOWS: "follows from n_ik_max/generic (a class is given to generic quaternary cells only)",
    Reason.NON_HOMOGENEOUS: "non-homogeneous cell: the paper's value holds in part of the cell only",
    Reason.NOT_SEEN: ("non-homogeneous cell; the paper's value is not seen in it: probable error "
                      "in the paper"),
    Reason.PAPER_ERROR: ("probable error in the paper: the property is constant over the cell "
                         "({n_samples} samples and the representative)"),
    Reason.NO_HOMOGENEITY: "differs (no homogeneity data)",
}

#: The word of each reason in the book's tables.
REASON_SHORT = {
    Reason.AGREE: "agree", Reason.NOT_COMPUTED: "not computed", Reason.CONVENTION: "convention",
    Reason.MERGED_IN_PART: "non-homogeneous", Reason.FOLLOWS: "follows",
    Reason.NON_HOMOGENEOUS: "non-homogeneous", Reason.NOT_SEEN: "paper error (non-homogeneous cell)",
    Reason.PAPER_ERROR: "paper error", Reason.NO_HOMOGENEITY: "differs (no homogeneity data)",
}


def reason_text(code: Reason, n_samples: object = "") -> str:
    """The sentence of ``code`` as written in ``data/comparison.csv``."""
    return REASON_TEXT[Reason(code)].format(n_samples=n_samples)


def normalise(value: object) -> str:
    """A table value as compared: lower case, blanks removed, ``yes``/``no`` as
    ``true``/``false``, numbers as integers where they are whole."""
    v = (value if isinstance(value, str) else tables.format_value(value)).strip().lower()
    if v in ("true", "yes"):
        return "true"
    if v in ("false", "no"):
        return "false"
    v = v.replace(" ", "")
    try:
        f = float(v)
    except ValueError:
        return v
    return str(int(f)) if f.is_integer() else repr(f)


def _key(r: dict) -> tuple[int, int, int]:
    return (int(r["i"]), int(r["j"]), int(r["k"]))


def _seen(h: dict | None) -> set[str]:
    return {normalise("" if v == "-" else v) for v in h["values"].split(";")} if h else set()


def _reason(p: str, pv: str, prow: dict, crow: dict, hom_by: dict) -> Reason:
    """The reason of a difference in property ``p`` (``pv``: the paper's value)."""
    key = _key(prow)
    h = hom_by.get((key, p))
    hm = hom_by.get((key, "n_aspects_merged"))
    if p == "n_aspects" and pv == normalise(crow["n_aspects_merged"]):
        return Reason.CONVENTION
    if p == "n_aspects" and hm is not None and hm["constant"] == "false" and pv in _seen(hm):
        return Reason.MERGED_IN_PART
    if p == "homotopy" and any(normalise(crow[q]) != normalise(prow[q])
                               for q in ("n_ik_max", "generic")):
        return Reason.FOLLOWS
    if h is None:
        return Reason.NO_HOMOGENEITY
    if h["constant"] == "false":
        return Reason.NON_HOMOGENEOUS if pv in _seen(h) else Reason.NOT_SEEN
    return Reason.PAPER_ERROR


def compare_with_paper(classification: Iterable[dict], paper: Iterable[dict],
                       homog: Iterable[dict] | None = None) -> list[dict[str, object]]:
    """Per cell of the paper and compared property: the paper's value, the
    computed one, whether they agree, the reason of a difference.

    Each row holds ``code`` (a :class:`Reason`, :attr:`Reason.AGREE` when they
    agree) and ``reason`` (its sentence, :func:`reason_text`).  The reason
    is decided from the data, in the order of :class:`Reason`: the cell was
    not computed; the paper's aspect count is the merged count (the
    *convention*), or is the merged count in part of the cell; a homotopy
    difference *follows* from a different ``n_ik_max`` or ``generic``; the
    cell is not homogeneous in the property and the paper's value is seen in
    part of it, or not seen; otherwise the property is constant over the cell
    and the paper is probably in error.
    """
    crow_by = {_key(r): r for r in classification}
    hom_by = {(_key(h), h["property"]): h for h in homog or ()}
    out = []
    for prow in sorted(paper, key=_key):
        key = _key(prow)
        crow = crow_by.get(key)
        for p in COMPARED:
            pv = normalise(prow.get(p, ""))
            cv = normalise(crow[p]) if crow is not None else "missing"
            if crow is None:
                code = Reason.NOT_COMPUTED
            elif pv == cv:
                code = Reason.AGREE
            else:
                code = _reason(p, pv, prow, crow, hom_by)
            h = hom_by.get((key, p))
            out.append({"i": key[0], "j": key[1], "k": key[2], "property": p,
                        "paper": pv or "-", "computed": cv or "-",
                        "agree": "true" if pv == cv else "false", "code": code,
                        "reason": reason_text(code, h["n_samples"] if h else "")})
    return out


def compare_tables(computed: list[dict], paper: list[dict],
                   n_cusps: int | None = None) -> dict[str, int]:
    """Count the paper's cells (optionally those printed with ``n_cusps``)
    whose compared columns agree with the computed classification, the
    paper's ``n_aspects`` compared with the computed ``n_aspects_merged``
    (:data:`COMPUTED_NAME`).

    Returns ``{"cells": n, "agree": a, "differ": d, "missing": m}`` where
    ``missing`` counts paper cells absent from ``computed``.
    """
    by_key = {tuple(normalise(r[c]) for c in "ijk"): r for r in computed}
    cells = agree = missing = 0
    for prow in paper:
        if n_cusps is not None and normalise(prow.get("n_cusps", "")) != str(n_cusps):
            continue
        cells += 1
        crow = by_key.get(tuple(normalise(prow[c]) for c in "ijk"))
        if crow is None:
            missing += 1
            continue
        pairs = [(c, COMPUTED_NAME.get(c, c)) for c in COMPARED]
        if all(normalise(prow[p]) == normalise(crow[q]) for p, q in pairs
               if p in prow and q in crow):
            agree += 1
    return {"cells": cells, "agree": agree, "differ": cells - agree - missing, "missing": missing}


def read_paper_tables() -> list[dict[str, str]]:
    """The transcription of the paper's Tables 1-3, ``data/paper_tables.csv``."""
    return tables.read_csv(paths.data_file("paper_tables.csv"))


def write_comparison():
    """Write ``data/comparison.csv`` from ``classification.csv`` and
    ``homogeneity.csv`` (as written) and the paper's tables; returns its path."""
    cls = tables.read_csv(paths.data_file("classification.csv"))
    hom = tables.read_csv(paths.data_file("homogeneity.csv"))
    rows = compare_with_paper(cls, read_paper_tables(), hom)
    return tables.write_csv(paths.data_file("comparison.csv"), rows, COMPARISON_COLUMNS)


# --- the paper's claims ---------------------------------------------------------

@dataclass(frozen=True)
class Claim:
    """A statement of the paper, as a premise and a conclusion on one manipulator.

    Both are functions of the properties of a row (:func:`check_claims`):
    ``nc`` cusps, ``nik`` maximal number of IK solutions, ``gen`` generic,
    ``asp`` aspects (in the column chosen), ``hom`` homotopy class.
    ``alternatives`` are the cases the claim says occur ("can have 2 or 4
    aspects"), as ``(name, test)`` pairs: a claim whose conclusion never fails
    but one of whose alternatives never occurs *holds in part*.
    """

    key: str
    section: str
    text: str
    premise: Callable[[dict], bool]
    conclusion: Callable[[dict], bool]
    alternatives: tuple[tuple[str, Callable[[dict], bool]], ...] = ()


def _v(r: dict, aspect_col: str) -> dict:
    return {"nc": int(r["n_cusps"]), "nik": int(r["n_ik_max"]),
            "gen": normalise(r["generic"]) == "true", "asp": int(r[aspect_col]),
            "hom": normalise(r["homotopy"])}


#: The claims of Sections 4 and 6, in the paper's order, each once (``section``: where the
#: paper states it; the class 2(1,0) as the only one is also in the abstract and Section 6).
CLAIMS: tuple[Claim, ...] = (
    Claim("S4-0cusps", "4", "All non-cuspidal manipulators (0 cusp points) are binary and generic; "
          "they may have 2 or 4 aspects",
          lambda v: v["nc"] == 0, lambda v: v["nik"] == 2 and v["gen"] and v["asp"] in (2, 4),
          (("2 aspects", lambda v: v["asp"] == 2), ("4 aspects", lambda v: v["asp"] == 4))),
    Claim("S4-2cusps", "4", "All manipulators having two cusp points are quaternary, non-generic "
          "and have 4 aspects",
          lambda v: v["nc"] == 2, lambda v: v["nik"] == 4 and not v["gen"] and v["asp"] == 4),
    Claim("S4-4cusps", "4", "Manipulators with four cusp points are all quaternary and either generic "
          "with homotopy class 2(1,0) and 2 aspects, or non-generic with 4 aspects",
          lambda v: v["nc"] == 4,
          lambda v: v["nik"] == 4 and ((v["gen"] and v["hom"] == "2(1,0)" and v["asp"] == 2)
                                       or (not v["gen"] and v["asp"] == 4)),
          (("generic", lambda v: v["gen"]), ("non-generic", lambda v: not v["gen"]))),
    Claim("S4-one-class", "abstract, 4, 6", "Only one homotopy class, 2(1,0), is found among the eight possible",
          lambda v: v["gen"] and v["nik"] == 4, lambda v: v["hom"] == "2(1,0)"),
    Claim("S6-binary", "6", "All binary manipulators are generic and non-cuspidal and can have "
          "2 or 4 aspects",
          lambda v: v["nik"] == 2, lambda v: v["gen"] and v["nc"] == 0 and v["asp"] in (2, 4),
          (("2 aspects", lambda v: v["asp"] == 2), ("4 aspects", lambda v: v["asp"] == 4))),
    Claim("S6-quaternary-non-generic", "6", "All quaternary non-generic manipulators are cuspidal, "
          "have 4 aspects and can have 2 or 4 cusp points",
          lambda v: v["nik"] == 4 and not v["gen"], lambda v: v["nc"] in (2, 4) and v["asp"] == 4,
          (("2 cusps", lambda v: v["nc"] == 2), ("4 cusps", lambda v: v["nc"] == 4))),
    Claim("S6-quaternary-generic", "6", "Quaternary generic manipulators have 2 aspects and belong "
          "to the homotopy class 2(1,0)",
          lambda v: v["nik"] == 4 and v["gen"], lambda v: v["asp"] == 2 and v["hom"] == "2(1,0)"),
)


def _example(r: dict, aspect_col: str) -> str:
    v = _v(r, aspect_col)
    return (f"d3={float(r['d3']):.4g}, r2={float(r['r2']):.4g}, d4={float(r['d4']):.4g}: "
            f"{v['nc']} cusps, {'quaternary' if v['nik'] == 4 else 'binary'}, "
            f"{'generic' if v['gen'] else 'non-generic'}, {v['asp']} aspects"
            + (f", {v['hom']}" if v["hom"] else ""))


def check_claims(rows: Iterable[dict], aspect_col: str = "n_aspects_merged",
                 claims: Sequence[Claim] = CLAIMS, max_examples: int = 6) -> list[dict[str, object]]:
    """Verdict of every claim over ``rows`` (rows with ``status`` other than
    ``ok`` are skipped).

    Returns one dict per claim: ``key, section, text, n_premise`` (rows the
    claim is about), ``n_fail`` (counter-examples), ``verdict`` (``holds``,
    ``holds in part``, ``fails`` or ``vacuous``), ``not_seen`` (the
    alternatives of the claim that never occur, comma-separated), ``cells``
    (cells holding a counter-example, with their numbers of counter-examples)
    and ``example`` (the first counter-example's ``d3, r2, d4`` and
    properties).
    """
    if aspect_col not in ("n_aspects_merged", "n_aspects"):
        raise ValueError(f"aspect_col must be 'n_aspects_merged' or 'n_aspects'; got {aspect_col!r}")
    rows = [r for r in rows if r.get("status", "ok") == "ok"]
    out = []
    for c in claims:
        concerned = [r for r in rows if c.premise(_v(r, aspect_col))]
        failing = [r for r in concerned if not c.conclusion(_v(r, aspect_col))]
        fails = Counter(_key(r) for r in failing)
        not_seen = [name for name, test in c.alternatives
                    if not any(test(_v(r, aspect_col)) for r in concerned)]
        verdict = ("vacuous" if not concerned else "fails" if failing
                   else "holds in part" if not_seen else "holds")
        cells = ", ".join(f"({i},{j},{k})" + (f"x{fails[(i, j, k)]}" if fails[(i, j, k)] > 1 else "")
                          for (i, j, k) in sorted(fails)[:max_examples])
        if len(fails) > max_examples:
            cells += f", ... ({len(fails)} cells)"
        out.append({"key": c.key, "section": c.section, "text": c.text,
                    "n_premise": len(concerned), "n_fail": len(failing), "verdict": verdict,
                    "not_seen": ", ".join(not_seen),
                    "cells": cells, "example": _example(failing[0], aspect_col) if failing else ""})
    return out
