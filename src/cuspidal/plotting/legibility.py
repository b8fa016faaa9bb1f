"""How large a figure's text is where the book shows it (the column of the HTML).

A figure of width ``w`` inches is shown inline as a PNG of ``w * dpi`` pixels;
the page scales an image wider than its column down to the column.  A text of
``s`` points is then ``s / 72 * dpi * shown / natural`` CSS pixels high, that
is ``s / 72 * min(dpi, column / w)``.  :func:`text_record` measures ``s``
(the smallest visible text of the figure) and ``w`` (the saved, tight width);
:func:`save_figure <cuspidal.plotting.style.save_figure>` writes them into the
PNG download, where the browser check of the built book reads them and the
width at which the page really shows the figure.
"""
from __future__ import annotations

from contextlib import contextmanager
from dataclasses import dataclass
from unittest import mock

import matplotlib as mpl
from matplotlib.figure import Figure
from matplotlib.text import Text
from matplotlib.transforms import Bbox

__all__ = [
    "COLUMN_PX",
    "MIN_TEXT_PX",
    "PNG_KEYS",
    "TextRecord",
    "displayed_text_px",
    "text_record",
]

#: Width of the content column of the HTML book (CSS px, pydata-sphinx-theme
#: at the screenshots' window of 1280 px), measured in the built page.
COLUMN_PX = 676
#: Smallest text height a reader is asked to read (CSS px), issue 20.
MIN_TEXT_PX = 9.0
#: PNG text keys under which :func:`save_figure` records a :class:`TextRecord`.
PNG_KEYS = {"min_font_pt": "cuspidal:min-font-pt", "width_in": "cuspidal:width-in",
            "smallest_text": "cuspidal:smallest-text"}


@dataclass(frozen=True)
class TextRecord:
    """The smallest visible text of a figure and the width of the saved figure.

    Attributes
    ----------
    min_font_pt : float
        Font size (points) of the smallest visible, non-empty text.
    width_in : float
        Width of the saved figure (inches, after ``bbox_inches="tight"``).
    smallest_text : str
        That text (its first 40 characters), to name it in a failure.
    """

    min_font_pt: float
    width_in: float
    smallest_text: str

    def as_png_text(self) -> dict[str, str]:
        """The record as PNG text chunks (:data:`PNG_KEYS`)."""
        return {PNG_KEYS["min_font_pt"]: f"{self.min_font_pt:.2f}",
                PNG_KEYS["width_in"]: f"{self.width_in:.3f}",
                PNG_KEYS["smallest_text"]: self.smallest_text}

    @classmethod
    def from_png_text(cls, text: dict[str, str]) -> TextRecord:
        """Read a record back from a PNG's text chunks (``PIL.Image.text``)."""
        missing = [k for k in PNG_KEYS.values() if k not in text]
        if missing:
            raise ValueError(f"PNG without the text record {missing}: not written by save_figure")
        return cls(float(text[PNG_KEYS["min_font_pt"]]), float(text[PNG_KEYS["width_in"]]),
                   text[PNG_KEYS["smallest_text"]])


def displayed_text_px(font_pt: float, width_in: float, shown_px: float) -> float:
    """Height (CSS px) of a ``font_pt`` text in a figure ``width_in`` wide shown ``shown_px`` wide.

    >>> round(displayed_text_px(8, 13.0, 676), 2)    # an 8 pt legend, 13 in wide
    5.78
    >>> round(displayed_text_px(8, 6.5, 650), 2)     # the same at the column width
    11.11
    """
    if font_pt <= 0 or width_in <= 0 or shown_px <= 0:
        raise ValueError(f"font_pt, width_in and shown_px must be > 0; got "
                         f"{font_pt}, {width_in}, {shown_px}")
    return font_pt / 72.0 * shown_px / width_in


@contextmanager
def _drawn_texts():
    """Collect every :class:`~matplotlib.text.Text` that a draw really draws."""
    drawn: list[Text] = []
    draw = Text.draw

    def recording(self, renderer):
        if self.get_visible() and self.get_text().strip():
            drawn.append(self)
        return draw(self, renderer)

    with mock.patch.object(Text, "draw", recording):
        yield drawn


def text_record(fig: Figure) -> TextRecord:
    """The smallest visible text of ``fig`` and the width it is saved at.

    Draws the figure without rendering pixels (``draw_without_rendering``: the
    layout and every artist's draw, not the rasterisation); a text counts when
    the draw draws it (visible, non-empty,
    its axes on) and it lies at
    least partly inside the saved area and inside its clip box (an aspect label
    outside the view is not drawn).  The width is that of
    ``savefig(bbox_inches="tight")`` with the current ``savefig.pad_inches``.

    Raises
    ------
    ValueError
        If the figure has no visible text (a figure with no label is not legible).
    """
    with _drawn_texts() as drawn:
        fig.draw_without_rendering()
    renderer = fig.canvas.get_renderer()
    tight = fig.get_tightbbox(renderer)  # inches
    pad = float(mpl.rcParams["savefig.pad_inches"])
    width_in = float(tight.width) + 2 * pad
    area = Bbox(tight.get_points() * fig.dpi)
    smallest: tuple[float, str] | None = None
    for t in drawn:
        box = t.get_window_extent(renderer)
        if box.width <= 0 or not box.overlaps(area):
            continue
        clip = t.get_clip_box() if t.get_clip_on() else None
        if clip is not None and not box.overlaps(clip):
            continue
        size = float(t.get_fontsize())
        if smallest is None or size < smallest[0]:
            smallest = (size, t.get_text().strip()[:40])
    if smallest is None:
        raise ValueError("the figure has no visible text (no axis label, no legend)")
    return TextRecord(smallest[0], width_in, smallest[1])
