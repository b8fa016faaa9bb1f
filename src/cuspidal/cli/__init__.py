"""The `cuspidal` command: one manipulator classified (text or JSON), a CSV file
of designs classified row by row, and the `data` targets that recompute
`data/`.
"""
