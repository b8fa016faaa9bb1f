"""The singular set of a manipulator and the surfaces of parameter space where it
changes: the singular curves on the torus (F1, F2 at r3 = 0; the folds and arcs
of the offset chart at r3 != 0), their images in the workspace section (the
critical curves), homotopy classes, and the one catalogue of separating
surfaces.
"""
