"""``python -m cuspidal.studies.dense_atlas``: see :func:`cuspidal.studies.dense_atlas.command.main`."""
from .command import main

if __name__ == "__main__":
    raise SystemExit(main())
