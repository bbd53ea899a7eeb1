"""Shared test set-up.

- The independent references beside the tests (e.g. gravity_turn_reference.py) are importable.
- Hypothesis draws the same examples on every run and machine, so a property test cannot pass
  here and fail in CI by chance (seed anything random).
"""

import sys
from pathlib import Path

from hypothesis import settings

sys.path.insert(0, str(Path(__file__).parent))

settings.register_profile("repeatable", derandomize=True, deadline=None, database=None)
settings.load_profile("repeatable")
