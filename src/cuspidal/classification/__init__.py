"""The classification of one manipulator (`classify`): every criterion of the
paper, the result (`Classification`, `UnresolvedError`), its degeneracy read
from the catalogue of surfaces, the classifications on both sides of a surface,
and the vectorised `classify_many`.
"""
