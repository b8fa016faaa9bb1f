"""The book's notation of the separating surfaces: for every surface of the
catalogue (:mod:`cuspidal.singular.surfaces`), its symbol, equation and
reading in TeX, as in the notation table of the Problem-formulation chapter,
and the symbols as HTML for the explorer's page.
"""
from __future__ import annotations

import re

__all__ = ["NOTATION", "tex_to_html"]


#: The book's notation of every surface: ``name -> (symbol, equation, reading)``
#: (TeX).  The level-2 curves and the zone planes are those of the
#: Problem-formulation chapter (``c_1 .. c_6``).
NOTATION = {
    "lead_S": (r"\mathrm{lead}_S", r"d_4\,(r_2^2 + 1) = d_3",
               r"the leading coefficient of the cusp sextic $S(t)$ vanishes: a root escapes to "
               r"$\theta_3 = \pi$ (an artefact of $t = \tan(\theta_3/2)$; the number of cusps does "
               r"not change)"),
    "cusp_on_z0_minus": ("G_-", r"(d_4^2 - d_3^2)(1 - d_3)^2 = r_2^2 d_3^2",
                         r"a cusp reaches $z = 0$ with $\cos\theta_2 = -1$, where the singular lines "
                         r"$F_1 = 0$ are tangent to the curves $F_2 = 0$ at $\theta_2 = \pi$"),
    "cusp_on_z0_plus": ("G_+", r"(d_4^2 - d_3^2)(1 + d_3)^2 = r_2^2 d_3^2",
                        r"a cusp reaches $z = 0$ with $\cos\theta_2 = +1$, where the singular lines "
                        r"$F_1 = 0$ are tangent to the curves $F_2 = 0$ at $\theta_2 = 0$"),
    "A_zero": ("A_0", r"d_3^2 - d_4^2 + r_2^2 = 0",
               r"the paper's first surface: a cusp has $d_3 + d_4\cos\theta_3 = 0$, where it meets "
               r"the image of a singular line (the number of cusps does not change)"),
    "disc_S": (r"\Delta_S", r"\Delta_S(d_3, d_4, r_2) = 0",
               r"the octic factor of the discriminant of $S(t)$, the paper's second surface: two "
               r"cusps merge (on one of its two branches in $d_4$)"),
    "lc_d4(cusp_on_z0_minus)": ("c_1", r"d_3 = 1",
                                r"the coefficient of $d_4^2$ in $G_-$ vanishes: a zone boundary"),
    "disc_d4(disc_S)": ("c_2", r"\operatorname{disc}_{d_4}\Delta_S = 0",
                        r"two $d_4$-sections of $\Delta_S$ meet (its fold)"),
    "res_d4(lead_S,disc_S)": ("c_3", r"\operatorname{res}_{d_4}(\mathrm{lead}_S, \Delta_S) = 0",
                              r"$\mathrm{lead}_S$ meets $\Delta_S$"),
    "res_d4(cusp_on_z0_plus,disc_S)": ("c_4", r"\operatorname{res}_{d_4}(G_+, \Delta_S) = 0",
                                       r"$G_+$ meets $\Delta_S$"),
    "res_d4(cusp_on_z0_minus,A_zero)": ("c_5", r"d_3 = 1/2",
                                        r"$G_-$ meets $A_0$: a zone boundary"),
    "res_d4(cusp_on_z0_minus,disc_S)": ("c_6", r"\operatorname{res}_{d_4}(G_-, \Delta_S) = 0",
                                        r"$G_-$ meets $\Delta_S$"),
    "2*d3**2 - 3": (r"d_3 = \sqrt{3/2}", r"2 d_3^2 = 3",
                    r"the number of $r_2$-sections of the level-2 curves changes: a zone boundary"),
    "2*d3 - 3": (r"d_3 = 3/2", r"2 d_3 = 3",
                 r"the number of $r_2$-sections of the level-2 curves changes: a zone boundary"),
    "d4_eq_d3": ("G_0", r"d_4 = d_3",
                 r"the singular lines $d_3 + d_4\cos\theta_3 = 0$ appear (for $d_4 > d_3$): "
                 r"genericity and the aspects may change; not a surface of the CAD"),
    "nodes_on_z0": ("N_0", r"r_2^2 d_4^2 = (d_4^2 - 1)(d_4^2 - d_3^2)",
                    r"a pair of nodes of the critical curves meets at $z = 0$ and disappears: the "
                    r"number of nodes and the void change; not a surface of the CAD"),
}


_HTML = {r"\mathrm{lead}": "lead", r"\Delta": "Δ", r"\sqrt{3/2}": "√(3/2)", "-": "−"}


def tex_to_html(tex: str) -> str:
    """TeX of :data:`NOTATION`'s symbols as HTML: ``X_y`` -> ``X<sub>y</sub>``."""
    for k, v in _HTML.items():
        tex = tex.replace(k, v)
    return re.sub(r"_(\S)", r"<sub>\1</sub>", tex)
