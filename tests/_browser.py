"""A browser context that stays on this machine, for the browser tests."""

from __future__ import annotations

from urllib.parse import urlparse

#: The narrowest a figure is shown on a 390 px screen [CSS px]; the book's column there is
#: 342 px (Chromium). tests/test_book.py checks it, tests/test_figure_text.py counts on it.
PHONE_COLUMN_PX = 330


def offline_context(browser, width: int, blocked: list):
    """A new context ``width`` px wide in which only 127.0.0.1 answers.

    Every other request is aborted and its URL appended to ``blocked``.
    """
    context = browser.new_context(viewport={"width": width, "height": 900})

    def route(request_route):
        if urlparse(request_route.request.url).hostname == "127.0.0.1":
            request_route.continue_()
        else:
            blocked.append(request_route.request.url)
            request_route.abort()

    context.route("**/*", route)
    return context
