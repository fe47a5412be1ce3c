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
import io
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


#: Animation formats animation() writes: animated PNG (APNG) or GIF.
ANIMATION_FORMATS = ("png", "gif")


def _frame_rgb(frame):
    """One frame as an (h, w, 3) uint8 array: a renderer Figure (rendered), a
    matplotlib Figure (drawn on its canvas), a PIL image or an array."""
    import numpy as np

    if isinstance(frame, Figure):
        return frame.render()
    if hasattr(frame, "savefig") and hasattr(frame, "canvas"):   # a matplotlib figure
        if not hasattr(frame.canvas, "buffer_rgba"):   # a bare matplotlib.figure.Figure: draw it with Agg
            from matplotlib.backends.backend_agg import FigureCanvasAgg
            FigureCanvasAgg(frame)
        frame.canvas.draw()
        return np.asarray(frame.canvas.buffer_rgba())[..., :3].copy()
    if hasattr(frame, "convert") and hasattr(frame, "size"):    # a PIL image
        frame = frame.convert("RGB")
    a = np.asarray(frame)
    if a.ndim == 2:
        a = np.repeat(a[..., None], 3, axis=2)
    if a.ndim != 3 or a.shape[2] not in (3, 4) or a.shape[0] < 1 or a.shape[1] < 1:
        raise ValueError(f"frames: a frame must be a Figure, a matplotlib figure, a PIL image or an "
                         f"(h, w, 3) array, got shape {a.shape}")
    if a.dtype != np.uint8:
        if a.dtype.kind == "f":
            if not np.isfinite(a).all():
                raise ValueError("frames: a float frame has NaN or infinite values")
            a = np.clip(np.round(a * 255.0), 0, 255)
        a = a.astype(np.uint8)
    return np.ascontiguousarray(a[..., :3])


class Animation:
    """An encoded animation (APNG or GIF bytes) that Jupyter shows as a plain
    image: an ``image/png`` or ``image/gif`` output, which notebooks display
    without being trusted, and which nbconvert and the documentation site
    embed as an ``<img>`` that needs no script and no network.

    Attributes: ``data`` (the file's bytes), ``format`` (``'png'`` or
    ``'gif'``), ``n_frames`` (frames given: the encoder stores a run of
    identical frames once, shown for their summed time, so repeating a frame
    holds it at no cost), ``size`` (width, height), ``fps``.

    >>> import numpy as np, motionlab.render as mr
    >>> a = mr.animation([np.zeros((8, 8, 3), np.uint8), np.ones((8, 8, 3))], fps=2, format="gif")
    >>> a.mimetype, a.n_frames, list(a._repr_mimebundle_())
    ('image/gif', 2, ['image/gif', 'text/plain'])
    """

    def __init__(self, data, format, n_frames, size, fps):
        self.data, self.format, self.n_frames, self.size, self.fps = data, format, n_frames, size, fps

    @property
    def mimetype(self):
        return "image/" + self.format

    def save(self, path):
        """Writes the animation's bytes to ``path`` (e.g. ``anim.png`` or ``anim.gif``)."""
        path = _file_path(path)
        with open(path, "wb") as f:
            f.write(self.data)

    def _repr_mimebundle_(self, include=None, exclude=None):
        import base64

        return {self.mimetype: base64.b64encode(self.data).decode("ascii"), "text/plain": repr(self)}

    def __repr__(self):
        w, h = self.size
        return (f"<Animation {self.format.upper()} {w}x{h}, {self.n_frames} frames at {self.fps:g} fps, "
                f"{len(self.data) / 1024:.0f} KiB>")


def animation(frames, fps=10.0, format="png", colors=256, loop=0):
    """Encodes a sequence of frames as an animated PNG (APNG) or GIF.

    ``frames`` is an iterable of renderer Figures, matplotlib figures, PIL
    images or (h, w, 3) arrays, all of one size; each is converted when it is
    reached, so a generator that redraws one figure and yields it works.
    ``fps`` frames per second; ``format`` ``'png'`` (APNG: every browser and
    Jupyter front end animates it, and tools that do not show the first
    frame) or ``'gif'``; ``colors`` (2..256) quantises all frames to one
    shared palette, which makes the files several times smaller (plots have
    few colours), or ``None`` keeps full RGB (PNG only); ``loop`` is the
    number of repeats, 0 for forever. Returns an Animation, which a notebook
    displays as an image (no JavaScript, no trust, no network needed).

    >>> import motionlab.render as mr
    >>> def frames():
    ...     for k in range(3):
    ...         fig = mr.Figure(width=96, height=64)
    ...         fig.axes(xlim=(0, 2), ylim=(0, 1)).markers([[k, 0.5]], size=10)
    ...         yield fig
    >>> a = mr.animation(frames(), fps=5)
    >>> a.n_frames, a.size, a.data[:8] == b"\\x89PNG\\r\\n\\x1a\\n"
    (3, (96, 64), True)
    """
    import numbers

    import numpy as np
    from PIL import Image

    if isinstance(fps, bool) or not isinstance(fps, numbers.Real) or not (0 < fps <= 100):
        raise ValueError(f"fps: expected a number in (0, 100], got {fps!r}")
    if not isinstance(format, str) or format.lower() not in ANIMATION_FORMATS:
        raise ValueError(f"format: expected one of {ANIMATION_FORMATS}, got {format!r}")
    format = format.lower()
    if colors is None:
        if format == "gif":
            raise ValueError("colors: a GIF has at most 256 colours; give 2..256")
    elif isinstance(colors, bool) or not isinstance(colors, numbers.Integral) or not (2 <= colors <= 256):
        raise ValueError(f"colors: expected an integer in [2, 256] or None, got {colors!r}")
    if isinstance(loop, bool) or not isinstance(loop, numbers.Integral) or loop < 0:
        raise ValueError(f"loop: expected a count >= 0 (0: forever), got {loop!r}")
    if isinstance(frames, (str, bytes)) or not hasattr(frames, "__iter__"):
        raise TypeError(f"frames: expected an iterable of frames, got {type(frames).__name__}")
    rgb = []
    for frame in frames:
        a = _frame_rgb(frame)
        if rgb and a.shape != rgb[0].shape:
            raise ValueError(f"frames: frame {len(rgb)} is {a.shape[1]}x{a.shape[0]} pixels, "
                             f"the first is {rgb[0].shape[1]}x{rgb[0].shape[0]}")
        rgb.append(a)
    if not rgb:
        raise ValueError("frames: no frames")
    images = [Image.fromarray(a, "RGB") for a in rgb]
    if colors is not None:
        # One palette for all frames (APNG has a single palette; a shared one
        # also keeps unchanged pixels identical, so the encoder stores only
        # the changed rectangle of each frame). It is taken from a strip of up
        # to 8 frames spread over the animation (every other pixel: it is
        # 4x faster and plots' flat colours survive); no dithering, whose
        # noise would differ from frame to frame.
        picks = sorted({round(i * (len(images) - 1) / 7) for i in range(8)})
        strip = Image.fromarray(np.concatenate([rgb[i][::2, ::2] for i in picks], axis=0), "RGB")
        palette = strip.quantize(colors=colors, method=Image.Quantize.MEDIANCUT)
        images = [im.quantize(palette=palette, dither=Image.Dither.NONE) for im in images]
    buf = io.BytesIO()
    duration = 1000.0 / float(fps)
    if format == "png":
        images[0].save(buf, format="PNG", save_all=True, append_images=images[1:], duration=duration,
                       loop=int(loop), disposal=0, blend=0, optimize=True)
    else:
        images[0].save(buf, format="GIF", save_all=True, append_images=images[1:], duration=round(duration),
                       loop=int(loop), disposal=1, optimize=False)
    h, w = rgb[0].shape[:2]
    return Animation(buf.getvalue(), format, len(rgb), (w, h), float(fps))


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
           "svg_to_pdf", "animation", "Animation", "ANIMATION_FORMATS", "COLORS", "COLORMAPS", "CYCLE", "FORMATS", "FIGURE_DPI"]
