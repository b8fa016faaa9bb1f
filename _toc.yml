# Table of contents (jb-book format), in reading order.
# To add a chapter, append one line under `chapters:`, e.g.
#   - file: book/03_problem_formulation
# (path from the repository root, no .ipynb extension). While there is no
# chapter yet the `chapters:` key must be absent: JB rejects an empty list.
format: jb-book
root: book/01_introduction
# chapters numbered as in the PDF edition (figures "Book fig. 4.3" in both)
options:
  numbered: true
chapters:
  - file: book/02_preliminaries
  - file: book/03_problem_formulation
  - file: book/04_analysis
  - file: book/05_examples
  - file: book/06_conclusions
  - file: book/07_parameter_atlas
  - file: book/08_your_manipulator
  - file: book/09_after_the_paper
  - file: book/10_relaxing_r3
  - file: book/12_any_3r
  - file: book/11_explorer
  - file: book/how_to_cite
  - file: book/reproducing
