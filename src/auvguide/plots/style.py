"""Shared look of the figures and the one way they are written (PNG, PDF or SVG, atomically)."""

from pathlib import Path

import matplotlib
import numpy as np
from matplotlib.figure import Figure

from ..io import atomic_file

DPI = 120
COLORS = ("tab:blue", "tab:orange", "tab:green")
FORMATS = ("png", "pdf", "svg")
"""The formats a figure is written in: raster PNG, vector PDF and SVG."""


def check_formats(formats):
    """The formats as a tuple of lower-case names; ValueError naming the first unknown one."""
    if isinstance(formats, str):
        formats = [f for f in formats.split(",")]
    out = tuple(str(f).strip().lower().lstrip(".") for f in formats)
    for f in out:
        if f not in FORMATS:
            raise ValueError(f"unknown figure format {f!r} (known: {', '.join(FORMATS)})")
    if not out:
        raise ValueError(f"no figure format given (known: {', '.join(FORMATS)})")
    return out


def save(fig, path, dpi=DPI, tight=False):
    """Write fig to path (PNG, PDF or SVG, by the suffix) through a temporary file renamed into
    place. Returns the Path.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure.
    path : str or Path
        The file; its suffix (.png, .pdf, .svg) chooses the format.
    dpi : float
        Resolution of PNGs and of any raster part of a vector file (dots per inch).
    tight : bool
        Crop the page to what is drawn (used when the title above the panels is left out).
    """
    path = Path(path)
    fmt = check_formats([path.suffix or ".png"])[0]
    extra = dict(bbox_inches="tight", pad_inches=0.04) if tight else {}
    # text stays text in the vector formats (TrueType in PDF), so a journal's editor can change it
    with matplotlib.rc_context({"pdf.fonttype": 42, "svg.fonttype": "none"}):
        with atomic_file(path, "wb") as f:
            fig.savefig(f, format=fmt, dpi=dpi, **extra)
    return path


def scaled(*series):
    """(factor, label prefix) that bring tiny (or huge) values to readable tick labels.

    Millimetre errors would otherwise need tick labels like -0.00075, too wide for the
    fixed margins; they are drawn as -7.5 with the unit "10^-4 m" instead.
    """
    peak = 0.0
    for y in series:
        y = np.asarray(y, dtype=float)
        y = np.abs(y[np.isfinite(y)])
        if len(y):
            peak = max(peak, float(y.max()))
    if peak == 0.0 or 1e-2 <= peak < 1e5:
        return 1.0, ""
    exp = int(np.floor(np.log10(peak)))
    return 10.0**-exp, f"$10^{{{exp}}}$ "


def stacked(n_panels, height=2.3, width=8.0):
    """Figure with n stacked panels sharing the time axis.

    Fixed margins (in inches) instead of a layout engine: constrained layout costs
    about as much as drawing the figure, and these figures all look alike.
    """
    top_in, bottom_in, left_in, right_in, gap_in = 0.95, 0.55, 0.95, 0.2, 0.12
    fig_h = top_in + bottom_in + height * n_panels
    fig = Figure(figsize=(width, fig_h), dpi=DPI)
    fig.subplots_adjust(
        left=left_in / width, right=1 - right_in / width, bottom=bottom_in / fig_h, top=1 - top_in / fig_h
    )
    axes_h = (height * n_panels - gap_in * (n_panels - 1)) / n_panels
    fig.subplots_adjust(hspace=gap_in / axes_h)
    axes = fig.subplots(n_panels, 1, sharex=True, squeeze=False)[:, 0]
    for ax in axes:
        ax.grid(True, lw=0.4, alpha=0.5)
        ax.ticklabel_format(axis="y", useOffset=False)  # no "+6.89e1" offsets; see scaled
    axes[-1].set_xlabel("time t (s)")
    return fig, axes
