"""Foundations: the named tolerances, the numerical helpers (wrap, batched roots,
Sturm chains, union-find), the checks of public arguments, the one CSV writer
and reader, and the project's folders. Nothing here knows a manipulator.
"""
