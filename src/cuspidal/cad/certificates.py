"""Certificates: definite signs on the open positive orthant, spurious critical values.

Each function either proves its claim exactly (integer coefficient signs,
exact stacks at rational points) or declines; declining is always safe (a
factor is kept, a critical value stays a zone boundary).
"""
from __future__ import annotations

import math
from fractions import Fraction

import flint

from cuspidal.base import tolerances

from .flintpoly import CTX, coeff, degree, vars_of
from .roots import Root, stack

__all__ = ["definite_sign", "box_definite", "certify_spurious"]


def definite_sign(f: flint.fmpz_mpoly, depth: int = 1) -> int:
    """+1/-1 if ``f`` certainly has that sign on the open positive orthant.

    Certificates: (a) every coefficient has the same sign; (b) ``f`` is of
    degree 2 in some variable ``x`` with a leading coefficient of definite
    sign and a discriminant of definite negative sign (recursively, ``depth``
    levels).  Returns 0 when no certificate is found (``f`` may still be
    definite).
    """
    coeffs = [int(c) for c in f.to_dict().values()]
    if coeffs and all(c > 0 for c in coeffs):
        return 1
    if coeffs and all(c < 0 for c in coeffs):
        return -1
    if depth <= 0:
        return 0
    for var in vars_of(f):
        if degree(f, var) == 2:
            a = coeff(f, var, 2)
            b = coeff(f, var, 1)
            c = coeff(f, var, 0)
            sa = definite_sign(a, depth - 1)
            if sa != 0 and definite_sign(b * b - 4 * a * c, depth - 1) == -1:
                return sa
    return 0


def box_definite(f: flint.fmpz_mpoly, lo: Fraction, hi: Fraction,
                 depth: int = tolerances.BOX_BISECTION_DEPTH) -> bool:
    """Certify that ``f(d3, r2)`` has no zero for ``d3`` in ``[lo, hi]``, ``r2 > 0``.

    ``d3 = (lo + hi s)/(1 + s)`` maps ``s in [0, oo]`` onto ``[lo, hi]``; if the
    numerator's coefficients in ``(s, r2)`` all have one sign, it has no zero
    there.  Bisect up to ``depth`` times.
    """
    q = math.lcm(lo.denominator, hi.denominator)
    a, b = int(lo * q), int(hi * q)
    n = degree(f, "d3")
    s_ = CTX.gens()[0]  # the slot of t serves as s
    num = CTX.from_dict({})
    for k in range(n + 1):
        ck = coeff(f, "d3", k)
        if ck.is_zero():
            continue
        num += ck * (a + b * s_) ** k * (1 + s_) ** (n - k) * q ** (n - k)
    coeffs = [int(c) for c in num.to_dict().values()]
    if all(c > 0 for c in coeffs) or all(c < 0 for c in coeffs):
        return True
    if depth == 0:
        return False
    mid = (lo + hi) / 2
    return box_definite(f, lo, mid, depth - 1) and box_definite(f, mid, hi, depth - 1)


def certify_spurious(level2: dict, c: Root, left: Fraction, right: Fraction) -> tuple[bool, str]:
    """Is nothing happening at ``d3 = c`` in the open quadrant?  ``(spurious, certificate)``.

    ``left`` and ``right`` are sample values of ``d3`` on either side of
    ``c`` (with no other critical value between).
    """
    sl = stack(level2, "r2", {"d3": left})
    sr = stack(level2, "r2", {"d3": right})
    sig_l = [r.name for r in sl]
    sig_r = [r.name for r in sr]
    if sig_l != sig_r:
        return False, "the stacks on the two sides differ"
    if c.lo == c.hi:  # rational critical value: the stack at c itself, exactly
        try:
            sc = stack(level2, "r2", {"d3": c.lo})
        except ValueError as exc:
            return False, f"at d3 = {c.lo}: {exc}"
        if [r.name for r in sc] != sig_l:
            return False, f"at d3 = {c.lo} the stack differs"
        return True, (f"d3 = {c.lo} is rational: at it, every level-2 polynomial keeps its degree, "
                      f"does not vanish at r2 = 0 and its {len(sc)} positive roots in r2 are simple and "
                      "distinct, as on both sides")
    if sig_l:
        return False, "irrational value with sections around it (no certificate implemented)"
    ok = all(box_definite(f, c.lo, c.hi) for f in level2.values())
    if ok:
        return True, (f"no level-2 polynomial vanishes for d3 in [{float(c.lo):.6g}, {float(c.hi):.6g}] "
                      "and r2 > 0 (sign certificate), and there are no r2-sections on either side")
    return False, "sign certificate failed"
