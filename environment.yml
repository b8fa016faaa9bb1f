# Conda environment for the cuspidal book: the same pinned lock as the Makefile.
#   conda env create -f environment.yml && conda activate cuspidal
name: cuspidal
channels:
  - conda-forge
dependencies:
  - python=3.11
  - pip
  - nodejs>=18
  - pip:
      - -r requirements.txt
      - -e .
