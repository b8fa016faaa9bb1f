"""Every numerical tolerance of the library, named, each with its reason.

No other module of :mod:`cuspidal` writes a tolerance literal; where one is
unavoidable (a constant of a formula, not a tolerance) it is explained where
it stands.  Lengths are over ``d2``; caps and chunks: :mod:`cuspidal.base.budgets`.
"""

from __future__ import annotations

from fractions import Fraction

# --- kinematics, IK, singular curves, cusps, aspects, regions, posture --------

# polynomial roots (numerics, quartic_roots, ik, cusps)
#: A root ``r`` of the IK quartic is counted as real by :func:`cuspidal.n_ik`
#: when ``|Im r| <= REAL_ROOT_TOL (1 + |r|)``: the companion-matrix
#: eigenvalues of a well-conditioned quartic are accurate to ~1e-13, and a
#: pair of complex roots this close to the real axis is a double root to
#: rounding (the point is on a critical curve, where the count is undefined).
REAL_ROOT_TOL = 1e-9
#: The leading coefficient of the quartic is zero (a root ``t = inf``,
#: ``theta3 = pi``) for :func:`cuspidal.n_ik` when below this times the
#: largest coefficient: the cancellation error of ``m5 - m2 + m0``.
COUNT_LEAD_ZERO_TOL = 1e-14
#: A quartic has a *near double root* when a complex root has ``0 < |Im r| <=
#: AMBIGUOUS_ROOT_TOL (1 + |r|)^2`` or two real roots are closer than that
#: (``(1 + |t|)^2``: a distance ``dt`` is ``2 dt / (1 + t^2)`` in ``theta3 = 2
#: atan t``, so this is about two solutions within ``2e-5`` in ``theta3``).
#: The companion eigenvalues of a double root are accurate to only about
#: ``sqrt(eps)`` (errors up to 2e-7 in ``theta3`` were measured for solutions
#: 1e-9 apart), so they cannot tell two close real roots from a complex pair;
#: there :func:`cuspidal.n_ik` counts and :func:`cuspidal.ik` solves with the
#: roots isolated exactly (as :func:`cuspidal.model.ik.exact_n_ik`), so both agree
#: with the exact count of the point (a double root, exactly on the curve,
#: once).  Such points lie within about ``1e-10`` (relative) of a critical
#: curve: rare, and about 1 ms each.
AMBIGUOUS_ROOT_TOL = 1e-5
#: Newton's method on the quartic stops when a step exceeds this times
#: ``1 + |t|``: a larger step means the root is ill-conditioned (a near
#: double root) and polishing would jump to its neighbour.
ROOT_POLISH_MAX_STEP = 1e-3
#: Newton iterations on the quartic (each doubles the correct digits; three
#: take a companion eigenvalue to full precision).
ROOT_POLISH_ITERATIONS = 3

#: A point with ``|p|^2 > (1 + REACH_MARGIN) ((1 + d3 + d4)^2 + (r2 + d4)^2)``
#: is outside the workspace (that bound on ``|fk|^2 = (1 + A cos theta2)^2 +
#: B^2 + A^2 sin^2 theta2`` is exact, the margin absorbs rounding):
#: :func:`cuspidal.n_ik` and :func:`cuspidal.ik` give no solution there
#: without forming the quartic (whose coefficients overflow for huge points).
REACH_MARGIN = 1e-9

# the lift of a root to a configuration (ik, nodes, posture)
#: ``|A| = |d3 + d4 cos theta3|`` below this: the end point is on the axis of
#: joint 2 (an F1 line), every ``theta2`` works and ``theta2 = 0`` is taken.
SINGULAR_LINE_TOL = 1e-12
#: A configuration solves the IK of ``p`` when ``|fk(theta) - p| <=
#: IK_RESIDUAL_TOL (1 + |p|)``: about 1e4 roundings of the forward kinematics.
IK_RESIDUAL_TOL = 1e-9
#: ``rcond`` of the least-squares Newton step of :func:`cuspidal.ik`: singular
#: values below this (relative) are ignored, so a step near a singularity
#: stays bounded.
NEWTON_RCOND = 1e-12
#: A Newton step on ``fk(theta) = p`` longer than this (radians) is refused
#: by :func:`cuspidal.ik`: a correct lift is already within rounding.
NEWTON_MAX_STEP = 1e-3
#: The batched Newton polish of :func:`cuspidal.model.ik.section_ik` (every ``r3``) skips
#: configurations with ``|det J|`` below this (no step is defined there).
NEWTON_DET_TOL = 1e-14
#: ... and refuses steps longer than this (radians).
BATCH_NEWTON_MAX_STEP = 1e-2

# singular curves, cusps, nodes
#: A cusp's ``theta3`` lies on an F2 branch when the wrapped difference is
#: below this (radians): the branch formula and the sextic root agree to
#: ~1e-12, the two branches differ by ``pi``.
BRANCH_MATCH_TOL = 1e-6
#: A root ``r`` of the cusp sextic is real when ``|Im r| <= CUSP_REAL_ROOT_TOL
#: (1 + |r|)`` (the fallback of :func:`cuspidal.count_cusps` and
#: :func:`cuspidal.cusp_points`; a sextic's roots are less accurate than a
#: quartic's, hence looser than :data:`REAL_ROOT_TOL`).
CUSP_REAL_ROOT_TOL = 1e-7
#: The sextic's leading coefficient is zero (``d3 = d4 (1 + r2^2)``, a root
#: ``t = inf``) when below this times its largest coefficient.
CUSP_LEAD_ZERO_TOL = 1e-13
#: Newton steps polishing a simple root found in doubles (of the cusp sextic,
#: of the offset's trigonometric polynomials): from about 1e-13 to the spacing of doubles.
POLISH_ITERATIONS = 4
#: A Sturm chain is well conditioned when the normalised leading coefficient
#: of every member exceeds this (else the degree might not drop by one and
#: the count falls back on eigenvalues).
STURM_LEAD_TOL = 1e-9
#: A Sturm remainder whose largest coefficient (relative to its divisor's
#: scale) is below this is taken as zero: the chain is ill conditioned.
STURM_ZERO_TOL = 1e-12
#: A node's ``Z = z^2`` slightly negative by rounding (above ``-NODE_TOL
#: max(1, R)``) is clamped to 0; and the two double roots must be distinct:
#: discriminant above ``NODE_TOL max(1, p^2)``.
NODE_TOL = 1e-9
#: Working precision (bits) of the interval evaluation that decides the sign
#: of a node's ``Z`` inside that clamping band (:mod:`cuspidal.features.nodes`): 212
#: bits (64 digits) leave room for the cancellation of a manipulator of size
#: 1e-5, the smallest supported, whose ``Z`` is of order 1e-18.
NODE_Z_PREC_BITS = 212
#: The second node condition ``4 a b c = b^3 + 8 a^2 d`` holds when its
#: residual is below this times the cube of the largest coefficient.
NODE_EQUATION_TOL = 1e-8

# aspects
#: Decimals to which the ``theta2`` of crossing points are rounded before
#: grouping (two crossings at one ``theta2``: a tangency).
CROSSING_DECIMALS = 13
#: Two singular curves meet at a crossing when their ``theta3`` differ by
#: less than this (radians) there.
PINCH_TOL = 1e-9
#: An F1 line is tangent to an F2 curve (:mod:`cuspidal.aspects`; the surfaces
#: ``cusp_on_z0_minus``/``cusp_on_z0_plus``) when its crossing condition
#: ``cos theta2 = c2`` has ``||c2| - 1| <= TANGENCY_C2_TOL``: ``c2`` is a ratio
#: of sines and cosines accurate to a few ulps (~1e-15), and ``arccos`` near
#: ``+-1`` turns an error of 1e-16 in ``c2`` into 1.5e-8 in ``theta2``, so the
#: two crossings ``+-arccos(c2)`` (or none) of a tangency to rounding are one
#: touching point.  ``1e-12`` (1e4 roundings; ``theta2`` within 1.4e-6 of 0 or
#: ``pi``) is reached only within about 1e-12 of those surfaces, far inside
#: :data:`DEGENERACY_TOL`, where the manipulator is reported degenerate.
TANGENCY_C2_TOL = 1e-12

# the offset r3 != 0 (offset, offset_ik)
#: The root of the fold polynomial at the singular line of the degenerate
#: family ``d4^2 = d3^2 + r2^2`` (``A = D = 0``) is recognised when within
#: this (radians) of the line's exact ``theta3``: the certified root is
#: accurate to ~1e-15 and the other roots are isolated away from it.
OFFSET_LINE_MATCH_TOL = 1e-9

# a general 3R (singular/general_set, workspace/general_pieces)
#: A singular line ``theta3 = const`` of a general 3R maps to one point of the
#: section when the end point lies on axis 2 there: ``|(v1, v2)|`` below this
#: (relative to the lengths); ``v1 = d3 + d4 cos theta3`` at the rounded root
#: of the exact line factor is about 1e-16.
GENERAL_AXIS_TOL = 1e-12
#: Samples of ``theta3`` on which the winding of ``phi = atan2(b, a)`` along a
#: loop of a general 3R is read (``np.unwrap``: a step of ``phi`` above ``pi``
#: between samples would be misread; ``W = |(a, b)|`` stays away from 0 on a loop).
GENERAL_WINDING_SAMPLES = 65537
#: Samples of ``theta3`` per half of the singular set among which the nodes of
#: a general 3R are looked for (crossings of the image polylines): two nodes of
#: one pair of curves closer than about 1/400 of a half are not separated.
GENERAL_NODE_SAMPLES = 401
#: A polished node: the two image points agree to this (relative to the size
#: of the point); Newton converges quadratically to ~1e-15.
GENERAL_NODE_TOL = 1e-10
#: Two singular configurations of a polished node closer than this (radians,
#: wrapped) are one point, a fold where two halves meet (sampled polylines of
#: mirror halves cross next to it): not a node.
GENERAL_SAME_POINT_TOL = 1e-6
#: The step (radians of ``theta3``) of the central differences of the Newton
#: polish of a node: about the cube root of the rounding, for an error ~1e-11
#: in the slope (the iteration converges regardless; the residual is checked).
GENERAL_NODE_FD_STEP = 1e-7
#: Nodes found from several polyline crossings are one when their points agree
#: to this many decimals (polished nodes agree to ~1e-14).
GENERAL_NODE_DECIMALS = 9

# regions of the section
#: Levels of the sweep closer than this (relative to the height of the
#: section) are one level, and the end of a curve piece that close to a level
#: lies on it.
LEVEL_TOL = 1e-13
#: A curve piece shorter than this in ``theta2`` (radians) is dropped: two
#: breakpoints that close are one.
PIECE_MIN_LENGTH = 1e-13
#: Bisection steps locating a piece's crossing with a level: 54 halvings of
#: an interval of length <= pi reach the spacing of doubles.
CROSS_BISECTIONS = 54
#: (offset r3 != 0, :mod:`cuspidal.workspace.offset_pieces`) A root ``w`` of the
#: polynomial of a trigonometric polynomial is taken for a real zero
#: ``theta = arg w`` when ``||w| - 1|`` is below this: simple real zeros lie on
#: the circle to rounding (about 1e-13), a near-double one may be a complex
#: pair off it by the square root of its separation; an extra zero is
#: harmless (one more curve piece, or a fold whose sign test drops it).
OFFSET_UNIT_CIRCLE_TOL = 1e-4
#: Interior points of each offset curve piece at which the monotonicity of
#: ``|z|`` is checked (a missed turning point raises instead of ordering wrongly).
OFFSET_MONOTONE_CHECKS = 16
#: Steps of ``|z|`` smaller than this (relative to ``max(1, |z|)``) count as
#: flat in that check: rounding of ``sqrt(F) / |D|`` near a turning point.
OFFSET_FOLD_VALUE_TOL = 1e-12
#: Levels of the grid on which the crossings of the offset curve pieces are
#: looked for (:func:`cuspidal.workspace.offset_crossings.crossing_levels`): two crossings
#: of one pair closer than 1/200 of the section's height (a near-tangency of
#: two critical curves) are not separated there.
OFFSET_CROSSING_GRID = 201
#: At most this many steps of regula falsi (Illinois) locate such a crossing
#: from its grid bracket (superlinear: about ten reach 1e-15 of the height).
OFFSET_CROSSING_ITERATIONS = 30
#: Bisection steps locating a crossing of two pieces inside a slab.
SWAP_BISECTIONS = 50
#: The ``rho`` of curve points on one event line are rounded to this many
#: decimals, then merged when closer than :data:`EVENT_MERGE_TOL` (relative):
#: they are one point (a cusp, a node or a curve's end) to rounding.
EVENT_DECIMALS = 12
EVENT_MERGE_TOL = 1e-9
#: The certified route of the sweep (:class:`cuspidal.workspace.precise_sweep.PrecisePieces`),
#: taken where the floating-point sweep fails its own checks: the working
#: precisions tried in turn (decimal digits).  Next to a separating surface, at
#: normalised distance ``eps``, the regions that vanish on it are about
#: ``eps^(3/2)`` wide (a swallowtail at ``disc_S``), so ``eps = 1e-18`` needs
#: about 27 digits; 40 then 80 leave room, and a point that even 80 digits do not
#: resolve is reported degenerate (with its sides) by :func:`cuspidal.classify`.
PRECISE_DPS = (40, 80)
#: At ``dps`` digits, breakpoints, levels and crossings are resolved to
#: ``10^(PRECISE_GUARD_DIGITS - dps)`` (relative): the digits kept in reserve
#: for the cancellation in ``|z| = |A sin theta2|`` and ``rho``.
PRECISE_GUARD_DIGITS = 6
#: ``rho`` values on one event line closer than ``10^(-dps / 2)`` (relative) are
#: one point at ``dps`` digits (the square root of the resolution: two pieces
#: meeting at a node at a near tangency).
PRECISE_MERGE_DIGITS_FRACTION = 0.5
#: A crossing at raised precision starts from its value in doubles, bracketed
#: by this (radians, relative to ``1 + |theta2|``: a thousand times the error
#: of the bisection in doubles); the bracket is kept only when the signs at its
#: ends confirm it, else the whole piece is the bracket.
PRECISE_SEED_BRACKET = 1e-13
#: With an offset, a breakpoint in doubles (radians) and its root at raised precision
#: (:class:`cuspidal.workspace.precise_offset.PreciseOffsetPieces`) differ by at most this.
PRECISE_BREAKPOINT_MATCH = 1e-9
#: Beyond this ``|r3|`` (over ``d2``) the offset's sweep is done at raised precision
#: directly: next to ``D = 0``, ``rho ~ c / |D|`` and an ulp of ``theta3`` moves ``rho``
#: more than the pieces' gaps (seeded: doubles right at 3e3 in 6 of 6, wrong at 1e4 in 5).
OFFSET_FLOAT_SWEEP_MAX_R3 = 1e3
#: The heights ``z`` used to weigh a band's width when choosing a region's
#: sample point are capped at this (the top slab is unbounded).
SAMPLE_HEIGHT_CAP = 1e3

# posture changes
#: ``theta0`` reaches ``path[0]`` when the section distance is below this
#: times ``1 + |path[0]|`` (the residual of an IK solution).
PATH_START_TOL = 1e-8
#: An end of a lift is matched to an IK solution when within this (radians).
SOLUTION_MATCH_TOL = 1e-6
#: The rounding of the 15 coefficients of ``det J`` as a trigonometric
#: polynomial (:mod:`cuspidal.motion.general_certify`), relative to the largest
#: product of the Jacobian's column norms (Hadamard's bound of ``|det J|``): each
#: coefficient is a mean of 15 determinants of 3 x 3 matrices, each rounded to
#: a few ``eps`` (2.2e-16) of that product (LU with pivoting); 1e-12 leaves a
#: margin of about 100.
DET_COEFF_TOL = 1e-12
#: A section point farther than this times ``1 + rho`` from a cusp is another
#: point (not the cusp itself).
SAME_POINT_TOL = 1e-9

# figures
#: Two inset positions whose costs differ by less than this are equal; the
#: first candidate is kept.
INSET_COST_TOL = 1e-12
#: A tick value closer to 0 than this fraction of the axis width is labelled
#: ``0``: rounding of the tick locator, not a value (no "0.0000" or "-0.0").
TICK_ZERO_TOL = 1e-9
#: :func:`cuspidal.plotting.save_figure` runs a figure's layout engine again
#: until no axes moves by more than this (pixels at the figure's 100 dpi):
#: constrained layout converges geometrically over a few passes (a panel of
#: fixed aspect moved 28, 5, 2.4, 1.1, 0.56, 0.31 px in the passes of Table 4
#: (a)), and half a pixel is below what the inline image can show.
LAYOUT_SETTLED_PX = 0.5


# --- separating surfaces, CAD, degeneracy --------------------------------------

#: A manipulator whose normalised distance ``|p| / |grad p|`` to a separating
#: surface ``p = 0`` of the catalogue (:mod:`cuspidal.singular.surfaces`) is below this
#: value is reported as degenerate: far below the ``1e-6`` at which the
#: floating-point region sweep starts to fail (and the raised-precision route
#: of :func:`cuspidal.workspace_regions` takes over), far above the rounding error of
#: evaluating the polynomials (about ``1e-15`` relative).
DEGENERACY_TOL = 1e-9
#: (offset r3 != 0, :mod:`cuspidal.workspace.offset_degeneracy`) Two nodes or two cusps
#: closer than this (relative to the section's height) are about to merge: two
#: points merging on a separating surface separate like the square root of
#: the distance to it, so this is about the square root of
#: :data:`DEGENERACY_TOL`.
OFFSET_MERGE_TOL = 3e-5
#: A curve piece whose end is within this (relative) of a cusp's level ends at
#: the cusp (the cusp and the breakpoint are two roundings of one root).
OFFSET_CUSP_LEVEL_TOL = 1e-10

#: Width of the rational interval, around an isolated real root of a CAD
#: polynomial, whose midpoint is reported as the root's float value.  The
#: floats are for display and floating-point use only (cells, labels and sample
#: points are exact); the roots are of order 1, so this gives about 13 correct
#: digits, more than the 12 significant digits ``data/cells.csv`` prints.
ROOT_VALUE_WIDTH = Fraction(1, 10**13)

#: :func:`cuspidal.cad.locate_cells` bounds the rounding errors of its float
#: roots a priori (Higham's ``gamma_k = k u / (1 - k u)`` for ``k`` roundings:
#: the coefficients of the CAD's polynomials evaluated at the point, Horner's
#: rule at a complex root, the product of Smith's inclusion radius) and
#: multiplies each bound by this factor: the bounds are themselves computed in
#: doubles (relative errors below ``100 u``, ``u = 2^-53``), so doubling them
#: keeps them upper bounds with room to spare.  A point whose roots the bound
#: does not separate goes to the exact :func:`cuspidal.cad.locate_cell`: the
#: factor costs speed (more fallbacks), never a wrong label.
LOCATE_ERROR_INFLATION = 2.0

#: Bisections of a ``d3``-interval tried by the sign certificate of a spurious
#: irrational critical value before giving up (the interval is then not
#: certified and the critical value is kept as a zone boundary: safe).
BOX_BISECTION_DEPTH = 8

#: Distances (relative to ``min(1, |(d3, d4, r2)|)``) along the normal of a
#: surface at which :func:`cuspidal.classify` looks for the manipulators just
#: off it on each side, in the order tried: far enough (>= 100 times
#: :data:`REPRESENTATIVE_TOL`) that the floating-point sweep resolves them,
#: near enough that no other surface lies between (checked exactly).
SIDE_DISTANCES = (1e-3, 3e-4, 3e-3, 1e-4, 1e-2)

# --- studies (cell sweep, atlas, comparisons, tables) -----------------------------
#: (explorer slices) A ``d4`` sample closer than this to a float root of a CAD
#: polynomial is dropped: float roots cannot tell its side.
LABEL_GAP = 1e-9

#: (dense atlas) Relative size of the imaginary part below which a root of a CAD
#: polynomial is taken as real (the polynomials have double coefficients).
IMAG_TOL = 1e-7

#: (explorer) A cell interval narrower than this (in r2 or d4) is taken as a double root
#: of float root finding, not as a cell, and gets no midpoint.
MIN_GAP = 1e-6

#: (explorer) A frame of the sweep closer than this to a surface is dropped (its
#: manipulator would be degenerate, and its regions unresolvable).
SWEEP_GAP = 1e-7

#: Where the joint-space samples of :func:`cuspidal.criteria.design_criteria`
#: give a Jacobian with smallest singular value below this fraction of the
#: largest, the point is taken as singular (1/kappa = 0): rounding of the
#: eigenvalue computation, not a design choice.
SINGULAR_RATIO = 1e-12

#: A cell's representative must be farther than this (normalised distance
#: ``|p| / |grad p|``) from every surface where a property may change, so that
#: one test point stands for its cell (paper, Section 4).
REPRESENTATIVE_TOL = 1e-6

#: A floating-point root of a fibre polynomial of the CAD (sampling inside a
#: cell) is real when its imaginary part is below this, relative to ``1 + |root|``.
FIBRE_ROOT_IMAG_TOL = 1e-9

#: Points drawn inside a cell keep this relative margin from the ends of each
#: floating-point fibre, so that rounding of the fibre's ends does not put them
#: outside (membership is then checked exactly).
SAMPLE_MARGIN = 1e-6

#: Floor of a gradient norm, an interval length or a distance between IK
#: solutions before dividing by it (a guard against 0/0, far below any length
#: of the problem).
TINY = 1e-300

#: An atlas grid point closer than this to a root of the CAD's polynomials
#: along its column is on a cell boundary (label 0).
ATLAS_BOUNDARY_TOL = 1e-12

# --- classify_many (the vectorised classification) -------------------------------
#: Bound, relative to the sum of the absolute values of its terms, on the
#: rounding error of evaluating a polynomial of the catalogue
#: (:mod:`cuspidal.singular.surfaces`; at most 15 terms of degree <= 8, positive
#: arguments): :func:`cuspidal.classify_many` evaluates them with numpy
#: products of powers, :func:`cuspidal.classify` with Python floats, and each
#: is within about 30 roundings (~1e-14) of that sum; ``1e-12`` leaves a
#: factor 100.  A sign is taken as certain only when ``|p|`` exceeds this
#: times the sum, and the two evaluations of a distance differ by less.
BATCH_ROUND_TOL = 1e-12
#: :func:`cuspidal.classify_many` hands a point to :func:`cuspidal.classify`
#: when its normalised distance to a surface of degeneracy, computed in numpy
#: (and widened by :data:`BATCH_ROUND_TOL`), is below this times
#: :data:`DEGENERACY_TOL`: a margin over the relative difference of the two
#: evaluations of ``|grad p|`` (about 1e-14 away from a singular point of the
#: surface), so every point that ``classify`` calls degenerate goes to it.
BATCH_DEGENERACY_FACTOR = 2.0
#: Where the largest of ``(1, d3, d4, r2)`` exceeds this times the smallest,
#: :func:`cuspidal.classify_many` hands the point to :func:`cuspidal.classify`:
#: on the seeded sample ``data/classify_sample.csv`` the node count of
#: ``classify`` differs from the closed form at 260 of its log-uniform points,
#: all at ratios above 2.6e3 (none of the points below; ``classify``'s sweep
#: also fails, ``UnresolvedError``, on some points above 6e3), so the closed
#: forms are used only below ``1e3``.
BATCH_RATIO_MAX = 1e3
#: (``regions="sweep"``, the default) the region sweep of :func:`cuspidal.classify`
#: reports more regions than the point's topology domain has next to the
#: surfaces ``cusp_on_z0_minus``, ``cusp_on_z0_plus`` and ``disc_S`` (along one
#: normal of ``cusp_on_z0_plus``, with no surface crossed: 10 regions at
#: normalised distance 1e-7, 8 at 1e-6, 5 from 1e-5 on), on the sample at
#: normalised distances up to 1e-4 times ``|(d3, d4, r2)|`` (65 of the 1,500
#: near-surface points; none of the 117 between 1e-4 and 1e-3).  Within this
#: band (relative to ``|(d3, d4, r2)|``) :func:`cuspidal.classify_many` hands
#: the point to ``classify``, so that its counts are the sweep's.
BATCH_REGION_BAND = 1e-3
#: (``regions="sweep"``) ... and so at length ratios (as :data:`BATCH_RATIO_MAX`)
#: above this: the sweep's counts differ from the domain's on the sample from
#: ratio 100 on (11 of 231 log-uniform points between 100 and 1000; none of
#: the 129 below 100, nor of the 7,000 points of the atlas box below it).
BATCH_REGION_RATIO = 1e2
