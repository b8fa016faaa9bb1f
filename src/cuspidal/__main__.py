"""``python -m cuspidal``: see :mod:`cuspidal.cli.command`."""
import sys

from cuspidal.cli.command import main

sys.exit(main())
