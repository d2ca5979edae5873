"""The numbers of book/intro.md: only the markers of its reading list.

The intro states no quantity. Its numbered reading list is written as a Markdown ordered
list, but the prose is read with its line breaks normalised, so STRUCTURAL's list-marker
pattern (anchored at a line start) does not see the markers: they are claimed here, each
with the start of its item, numbered in order.
"""

from __future__ import annotations

from prose import claim

#: The start of each item of "How to read this book", in order.
READING_LIST = (
    "{{doc}}`theory` derives the model",
    "*The paper's tables and figures* has one notebook",
    "*Beyond the paper* goes where the note stops",
    "{{doc}}`../notebooks/own_test` runs the same calculations",
    "*Reference*: {{doc}}`symbols` lists every symbol",
)


def claims():
    return [claim("{}. " + start, number) for number, start in enumerate(READING_LIST, 1)]
