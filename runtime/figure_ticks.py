"""Cheaper tick layout for the study's figures (imports matplotlib: load it only where figures are drawn).

matplotlib builds one ``Tick`` (three lines and two texts, about 0.5 ms of CPU) for every location its locator
returns, and the default locator returns, besides at most 10 ticks in view, one just outside each end of the
axis, built and then not drawn. Tick construction was the largest single cost of the study's figures
(``make bench-runtime``). ``in_view_ticks`` gives every axis of a figure a locator that returns only the ticks in
view, at most ``nbins + 1`` of them.
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from matplotlib.ticker import MaxNLocator

STEPS = (1, 2, 2.5, 5, 10)  # matplotlib's default "nice" tick steps


class InViewLocator(MaxNLocator):
    """``MaxNLocator`` that drops the locations outside the axis' view interval (within matplotlib's own
    tolerance, 1e-10 of the interval, in the axis' scale), which matplotlib would build a tick for and not draw."""

    def __call__(self):
        lo, hi = sorted(self.axis.get_view_interval())
        locs = np.asarray(super().__call__(), dtype=float)
        scale = self.axis.get_transform()
        a, b = sorted(scale.transform([lo, hi]))
        tol = (b - a) * 1e-10
        where = scale.transform(locs) if locs.size else locs
        return locs[(where >= a - tol) & (where <= b + tol)]


def in_view_ticks(fig, nbins: int | Literal["auto"] = "auto", nbins_x: int | Literal["auto"] | None = None) -> None:
    """Give every x and y axis of ``fig`` an ``InViewLocator`` with at most ``nbins`` intervals (``nbins_x`` for
    the x axes if given; "auto": matplotlib's default count from the axis length). Axes sharing an axis share
    its locator."""
    for ax in fig.axes:
        ax.xaxis.set_major_locator(InViewLocator(nbins=nbins if nbins_x is None else nbins_x, steps=list(STEPS)))
        ax.yaxis.set_major_locator(InViewLocator(nbins=nbins, steps=list(STEPS)))
