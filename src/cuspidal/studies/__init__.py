"""Studies over parameter space: points drawn in every CAD cell and their
classification, the planar atlas slices, the examples of Table 4, the offset r3
on the atlas slices, the dense atlas on dask, the comparison with the paper's
printed tables and claims, and the book's status table and reports.
"""
