"""Features of the critical curves, counted once per manipulator: cusps (the
sextic and its admissible roots, Section 4.1 of the paper), nodes (Section
4.2), and the aspects of the torus with the number of solutions in each.
"""
