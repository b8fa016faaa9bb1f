"""The workspace regions and their numbers of IK solutions: the critical curves
cut into pieces of monotone height, the sweep between levels in one arithmetic
(floats, or raised precision with mpmath where floats fail), and the near-
coincident events of the offset curves.
"""
