"""``python -m pendulum``: see :mod:`pendulum.cli`."""

import sys

try:
    from .cli import main
except KeyboardInterrupt:  # Ctrl-C while the package loads: one line, no traceback
    print("pendulum: interrupted", file=sys.stderr)
    sys.exit(130)

sys.exit(main())
