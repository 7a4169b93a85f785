"""``python -m services ...``: the same command line as ``smmp`` (see services.cli)."""

from __future__ import annotations

import sys

from services.cli import main

if __name__ == "__main__":
    sys.exit(main(prog_name="python -m services"))
