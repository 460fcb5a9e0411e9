"""`python -m sipline ARGS...` is the command line `sipline ARGS...` (plan, certify, evaluate,
models, inspect, plot, view): the executable this package carries (sipline.cli_path())."""

import sys

from ._cli import main

if __name__ == "__main__":
    sys.exit(main())
