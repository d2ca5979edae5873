"""A slider figure drawn the long way, for the tests of its shortcuts."""

import numpy as np

from crashmodel.book import sliders


def drawn_whole(slider_figure) -> bytes:
    """The figure drawn from scratch, the moving artists over the rest, as PNG: what
    ``render_png`` must give whatever backgrounds it keeps."""
    canvas = slider_figure.figure.canvas
    canvas.draw()
    for artist in slider_figure.animated:
        artist.axes.draw_artist(artist)
    return sliders.encode_png(np.asarray(canvas.buffer_rgba()))
