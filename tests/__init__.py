"""The test suite. ``REPO_ROOT`` is the checkout (tests run from the source tree)."""

from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parent.parent
