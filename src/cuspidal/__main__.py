"""``python -m cuspidal``: see :mod:`cuspidal.cli`."""
import sys

from .cli import main

sys.exit(main())
