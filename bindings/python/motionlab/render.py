"""Offscreen figures drawn by motionlab's OpenGL renderer (OSMesa or EGL).

The drawing itself is C++ (``motionlab._core._render``); this module only
re-exports it and adds small conveniences (colour names, colour parsing,
saving by file name).

One figure description, two backends: ``render()``/``save_png()`` rasterise
it with OpenGL, ``svg()``/``save_svg()`` write the same primitives as vector
paths and text, and ``save_pdf()`` converts that SVG with ``rsvg-convert``
(Debian's ``librsvg2-bin``). ``save(path, dpi=...)`` picks the format from
the file name; a figure of W x H pixels is W/100 x H/100 inches, as in
matplotlib, so ``dpi=300`` draws a PNG three times larger.

>>> import motionlab.render as mr
>>> fig = mr.Figure(width=320, height=240)
>>> ax = fig.axes(xlim=(0, 1), ylim=(0, 1), title="path", xlabel="x", ylabel="y")
>>> ax.line([[0, 0], [0.5, 0.8], [1, 1]], color="C3", width=2.0, label="path")
>>> ax.legend()
>>> fig.render().shape
(240, 320, 3)
"""
import os
import shutil
import subprocess

from ._core import _render as _r

Figure = _r.Figure
Axes = _r.Axes
Axes3D = _r.Axes3D
to_rgba = _r.to_rgba
colormap = _r.colormap
named_colors = _r.named_colors

#: Colour maps the renderer tabulates.
COLORMAPS = tuple(_r.colormaps())
#: Every colour name the renderer understands, mapped to (r, g, b, a).
COLORS = dict(_r.named_colors())
#: The ten-colour cycle 'C0'..'C9' (matplotlib's tab10) as (r, g, b, a).
CYCLE = tuple(COLORS["C%d" % k] for k in range(10))


#: Pixels per inch of a figure at scale 1 (matplotlib's default dpi).
FIGURE_DPI = 100.0
#: File formats save() writes.
FORMATS = ("png", "svg", "pdf")


def _file_path(path) -> str:
    """The file name as str, checked (errors name ``path``)."""
    if not isinstance(path, (str, os.PathLike)):
        raise TypeError(f"path: expected a file name (str or os.PathLike), got {type(path).__name__}")
    p = os.fspath(path)
    if not isinstance(p, str):
        raise TypeError(f"path: expected a text file name, got {type(p).__name__}")
    if not p:
        raise ValueError("path: empty file name")
    if "\0" in p:
        raise ValueError("path: the file name contains a NUL character")
    folder = os.path.dirname(p) or "."
    if not os.path.isdir(folder):
        raise ValueError(f"path: no such folder {folder!r}")
    return p


def svg_to_pdf(svg: str, path) -> None:
    """Writes the SVG document ``svg`` as a PDF file (vector) at ``path``.

    >>> import motionlab.render as mr, tempfile, os
    >>> path = os.path.join(tempfile.mkdtemp(), "f.pdf")
    >>> mr.svg_to_pdf(mr.Figure(32, 16).svg(), path)
    >>> open(path, "rb").read(5)
    b'%PDF-'
    """
    if not isinstance(svg, str):
        raise TypeError(f"svg: expected the SVG document as str, got {type(svg).__name__}")
    path = _file_path(path)
    exe = shutil.which("rsvg-convert")
    if exe is None:
        raise RuntimeError("PDF output needs rsvg-convert: apt-get install librsvg2-bin "
                           "(bash tools/setup.sh installs it); PNG and SVG work without it")
    r = subprocess.run([exe, "--format", "pdf", "--output", path], input=svg.encode("utf-8"),
                       capture_output=True, timeout=300)
    if r.returncode != 0:
        raise RuntimeError(f"rsvg-convert failed for {path!r}: {r.stderr.decode(errors='replace').strip()}")


def _save_pdf(self, path) -> None:
    """Writes the figure as a PDF (vector paths and text; the SVG of svg() converted).

    >>> import motionlab.render as mr, tempfile, os
    >>> path = os.path.join(tempfile.mkdtemp(), "f.pdf")
    >>> mr.Figure(32, 16).save_pdf(path)
    """
    svg_to_pdf(self.svg(), path)


def _save(self, path, format=None, dpi=None) -> str:
    """Writes the figure as PNG, SVG or PDF, chosen by ``format`` or the file
    name's suffix; returns the format. ``dpi`` (PNG only) sets the resolution:
    the figure is ``width / 100`` inches wide, so ``dpi=300`` gives three times
    the pixels with everything scaled alike.

    >>> import motionlab.render as mr, tempfile, os
    >>> d = tempfile.mkdtemp()
    >>> fig = mr.Figure(64, 48)
    >>> [fig.save(os.path.join(d, "f." + ext)) for ext in ("png", "svg")]
    ['png', 'svg']
    """
    path = _file_path(path)
    if format is not None and not isinstance(format, str):
        raise TypeError(f"format: expected one of {FORMATS} or None, got {type(format).__name__}")
    if format is None:
        fmt = os.path.splitext(path)[1].lstrip(".").lower()
        if fmt not in FORMATS:
            raise ValueError(f"path: the file name must end in .png, .svg or .pdf (or give format=), got {path!r}")
    else:
        fmt = format.lower()
        if fmt not in FORMATS:
            raise ValueError(f"format: expected one of {FORMATS}, got {format!r}")
    if dpi is not None:
        if isinstance(dpi, bool) or not isinstance(dpi, (int, float)) or not (dpi > 0 and dpi < float("inf")):
            raise ValueError(f"dpi: expected a positive number, got {dpi!r}")
        if fmt != "png":
            raise ValueError(f"dpi: only PNG output has a resolution (SVG and PDF are vector), got format {fmt!r}")
    if fmt == "png":
        self.save_png(path, scale=1.0 if dpi is None else float(dpi) / FIGURE_DPI)
    elif fmt == "svg":
        self.save_svg(path)
    else:
        self.save_pdf(path)
    return fmt


Figure.save_pdf = _save_pdf
Figure.save = _save


def backends():
    """Names of the GL backends usable on this machine, in preference order.

    >>> set(backends()) <= {"osmesa", "egl"}
    True
    """
    return list(_r.backends())


def colormaps():
    """Names of the colour maps, e.g. for a selection widget.

    >>> "coolwarm" in colormaps()
    True
    """
    return list(COLORMAPS)


__all__ = ["Figure", "Axes", "Axes3D", "backends", "colormaps", "colormap", "to_rgba", "named_colors",
           "svg_to_pdf", "COLORS", "COLORMAPS", "CYCLE", "FORMATS", "FIGURE_DPI"]
