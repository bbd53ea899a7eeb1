"""A clearly wrong answer to an exercise part, for the tests that check it is refused."""


def wrong_answer(part, value):
    """``value`` moved well outside ``part``'s tolerance: a count off by one, seven absolute
    tolerances away, or 13 % off (every relative tolerance of the course is at most 5 %)."""
    if part.integer:
        return value + 1
    if part.abs_tol:
        return value + 7 * part.abs_tol
    return value * 1.13
