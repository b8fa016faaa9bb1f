"""What the explorer shows for one manipulator (:func:`point_record`)."""
from __future__ import annotations

import numpy as np

from cuspidal import cad
from cuspidal.classification.classify import classify
from cuspidal.features.aspects import aspects
from cuspidal.features.cusps import cusp_points
from cuspidal.features.nodes import node_points
from cuspidal.model.kinematics import Manipulator
from cuspidal.singular.singularities import critical_curves, singular_curves
from cuspidal.studies.dense_atlas.summary import family
from cuspidal.workspace.regions import workspace_regions

from .polylines import SIMPLIFY_JOINT, SIMPLIFY_SECTION, encode_polyline, round4, simplify, wrap_angle

__all__ = ["point_record", "record"]


def point_record(d3: float, r2: float, d4: float) -> dict:
    """What the explorer shows for the manipulator ``(d3, r2, d4)``: a JSON-ready dict."""
    m = Manipulator(d3=d3, d4=d4, r2=r2)
    rec: dict = {"p": [d3, r2, d4]}
    try:
        rec["cell"] = list(cad.locate_cell(d3=d3, d4=d4, r2=r2))
    except ValueError:
        rec["cell"] = None
    try:
        c = classify(m)
        rec["c"] = {
            "n_cusps": c.n_cusps, "n_nodes": c.n_nodes, "n_aspects": c.n_aspects,
            "n_aspects_merged": c.n_aspects_merged, "generic": c.generic, "n_ik_max": c.n_ik_max,
            "homotopy": c.homotopy, "void": c.void, "n_regions": c.n_regions,
            "region_counts": list(c.region_counts), "degenerate": c.degenerate,
        }
        rec["family"] = family(c.n_cusps, c.n_ik_max, c.generic)
        rec["status"] = "ok"
    except Exception as exc:  # noqa: BLE001 - shown on the page as such
        rec["c"] = None
        rec["family"] = "unresolved"
        rec["status"] = f"{type(exc).__name__}: {exc}"[:200]
    # joint space
    joint = []
    for s in singular_curves(m):
        for seg in s.segments():
            joint.append({"f": s.factor, "b": s.branch,
                          "xy": encode_polyline(simplify(seg, SIMPLIFY_JOINT))})
    rec["joint"] = joint
    a = aspects(m)
    rec["crossings"] = [[round4(x), round4(y)] for x, y in wrap_angle(a.crossings).reshape(-1, 2)]
    rec["aspects"] = [[round4(x), round4(y)] for x, y in wrap_angle(a.samples).reshape(-1, 2)]
    cp = cusp_points(m)
    rec["cusps"] = [[round4(r), round4(z)] for r, z in cp.points.reshape(-1, 2)]
    rec["cusp_conf"] = [[round4(t2), round4(t3)] for t2, t3 in wrap_angle(cp.theta.reshape(-1, 3)[:, 1:3])]
    nd = node_points(m)
    rec["nodes"] = [[round4(r), round4(z)] for r, z in nd.points.reshape(-1, 2)]
    # section
    sec = []
    for b, cc in enumerate(critical_curves(m)):
        cc = np.asarray(cc)
        span = float(np.ptp(cc, axis=0).max()) or 1.0
        sec.append({"b": b, "xy": encode_polyline(simplify(cc, SIMPLIFY_SECTION * max(span, 1.0) / 4))})
    rec["section"] = sec
    try:
        wr = workspace_regions(m)
        labels = []
        for reg in wr.regions:
            if not reg.bounded:
                continue
            rho, z = reg.sample
            labels.append([round4(rho), round4(z), reg.n_ik])
            if not reg.symmetric:
                labels.append([round4(rho), round4(-z), reg.n_ik])
        rec["regions"] = labels
    except Exception:  # noqa: BLE001 - the classification's status says why
        rec["regions"] = []
    return rec


def record(args) -> dict:
    """:func:`point_record` of ``args = (d3, r2, d4)`` (for ``ProcessPoolExecutor.map``)."""
    return point_record(*args)
