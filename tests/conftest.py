"""Shared test set-up.

- The independent references beside the tests (e.g. gravity_turn_reference.py) are importable:
  tests/ is on pytest's ``pythonpath`` (pyproject.toml).
- Hypothesis draws the same examples on every run and machine, so a property test cannot pass
  here and fail in CI by chance (seed anything random).
"""

import pytest
from hypothesis import settings

from rocketlib import examples

settings.register_profile("repeatable", derandomize=True, deadline=None, database=None)
settings.load_profile("repeatable")


# The chapter's vehicles and data sets, from rocketlib.examples (never retyped in a test).
# Module-level constants of a test file import rocketlib.examples directly; tests take these.


@pytest.fixture
def example_13_3_vehicle():
    """Example 13.3's vehicle as the text states it, as simulate_gravity_turn keywords."""
    return examples.EXAMPLE_13_3.vehicle_inputs()


@pytest.fixture
def example_13_3_program_vehicle():
    """Example 13.3's vehicle as the chapter's program had it (68,000.08 kg, 4.99999 m)."""
    return examples.EXAMPLE_13_3_PROGRAM.vehicle_inputs()


@pytest.fixture
def example_13_7():
    """Example 13.7's stages and requirement, as optimal_staging keywords."""
    return examples.EXAMPLE_13_7.optimal_staging_inputs()


@pytest.fixture
def problem_13_2():
    """Problem 13.2's launch vehicle (stages, orbit, site, losses)."""
    return examples.PROBLEM_13_2
