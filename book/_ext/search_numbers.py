"""Equation and section numbers findable in the book's search: "13.26" finds Eq. (13.26).

Sphinx's search cuts text into runs of word characters, in the index and in the reader's
query alike, so "13.26" becomes the two words "13" and "26", and its search page then
drops every query word made only of digits. A search for an equation number found nothing.

This keeps a dotted number ("13.26", "13.2") as one word in both places, through the one
hook Sphinx gives for it: a search language (here English, otherwise unchanged) with its
own splitter in Python and in JavaScript. A number without a dot is still dropped from a
query, as before.
"""

import re

from sphinx.application import Sphinx
from sphinx.search.en import SearchEnglish

NUMBERED = r"\d+(?:\.\d+)+"


class EnglishWithNumbers(SearchEnglish):
    """Sphinx's English search, with dotted numbers kept whole (``split`` and ``splitQuery``)."""

    _word_re = re.compile(rf"{NUMBERED}|\w+")
    js_splitter_code = (
        "function splitQuery(query) {\n"
        f"  return query.match(/{NUMBERED}|"
        "[\\p{Letter}\\p{Number}_\\p{Emoji_Presentation}]+/gu) || [];\n"
        "}\n"
    )


def setup(app: Sphinx):
    app.add_search_language(EnglishWithNumbers)
    return {"version": "1.0", "parallel_read_safe": True, "parallel_write_safe": True}
