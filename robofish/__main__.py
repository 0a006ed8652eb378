"""``python -m robofish``: the ``robofish`` command (robofish.runtime.cli)."""

import sys

from robofish.runtime.cli import main

sys.exit(main())
