"""Peer benchmark (optional): paper 001's figures 5 (3-D potential mesh with
the path), 6 (contour lines, path, colour bar) and 7 (force quiver) at
1024 x 768, drawn by our offscreen renderer (``motionlab.papers.p001.figures``) and
by matplotlib's Agg backend drawing the same content (same grids, levels,
arrows, markers, legend; figure 5 with mplot3d's plot_surface).

Both sides include computing the figure's data (field grid, planning) with
the same motionlab calls, and end with the pixels in memory. Agreement: both
images are 1024 x 768 and both contain the drawing (more than 5 % of their
pixels differ from the background). Our renderer is timed on each backend
it can open (MOTIONLAB_GL_BACKEND); skips when matplotlib is missing.

    python bench/peers/bench_render_mpl.py [--quick]
"""
import os
import sys

import numpy as np

import _common as C
import motionlab as ml
from motionlab.papers.p001 import figures as p001

W, H = 1024, 768


def _scene(ax, sc, path=None, z=None):
    obs = np.asarray(sc["obstacles"], float)
    if path is not None:
        P = path.path
        if z is None:
            ax.plot(P[:, 0], P[:, 1], color="C3", lw=2.5, label="path")
        else:
            ax.plot(P[:, 0], P[:, 1], z, color="r", lw=3.0, label="path")
    if z is None:
        ax.plot(obs[:, 0], obs[:, 1], "kx", ms=11, label="obstacles")
        ax.plot(*sc["start"], "o", color="C2", ms=11, label="start")
        ax.plot(*sc["goal"], "*", color="C1", ms=14, label="goal")


def mpl_fig(n):
    from matplotlib.figure import Figure

    sc, f, start, path = p001.field_setup()
    fig = Figure(figsize=(W / 100, H / 100), dpi=100)
    x0, x1, y0, y1 = sc["domain"]
    if n == 5:
        xs, ys, U, _, _ = p001.field_grid(f, sc, 121)
        Z = np.minimum(U, p001.U_CAP)
        ax = fig.add_subplot(projection="3d")
        X, Y = np.meshgrid(xs, ys)
        ax.plot_surface(X, Y, Z, cmap="viridis", vmin=0, vmax=p001.U_CAP, edgecolor="k", linewidth=0.1)
        P = path.path
        ax.plot(P[:, 0], P[:, 1], np.minimum(f.potential(P), p001.U_CAP) + 30.0, color="r", lw=3.0, label="path")
        obs = np.asarray(sc["obstacles"], float)
        ix = np.abs(xs[None, :] - obs[:, :1]).argmin(axis=1)
        iy = np.abs(ys[None, :] - obs[:, 1:2]).argmin(axis=1)
        ax.scatter(obs[:, 0], obs[:, 1], Z[iy, ix], c="k", marker="x", s=100, label="obstacles")
        ax.scatter([start[0]], [start[1]], [min(f.potential(start), p001.U_CAP)], c="C2", s=110, label="start")
        ax.scatter([sc["goal"][0]], [sc["goal"][1]], [0.0], c="C1", marker="*", s=190, label="goal")
        ax.view_init(elev=35.0, azim=-125.0)
        ax.set_zlim(0, p001.U_CAP)
        ax.set_title(f"Potential U = U_att + U_rep (clipped at {p001.U_CAP:g})")
        ax.set_xlabel("x"), ax.set_ylabel("y"), ax.set_zlabel("U")
        ax.legend(loc="upper right")
    elif n == 6:
        xs, ys, U, _, _ = p001.field_grid(f, sc, 241)
        ax = fig.add_subplot()
        cs = ax.contour(xs, ys, np.minimum(U, p001.U_CAP), levels=np.linspace(50.0, p001.U_CAP, 30),
                        cmap="viridis", vmin=0, vmax=p001.U_CAP, linewidths=1.2)
        fig.colorbar(cs, ax=ax, label="U")
        _scene(ax, sc, path)
        ax.set_aspect("equal")
        ax.set_title("Equipotential lines and the collision-free path")
        ax.set_xlabel("x"), ax.set_ylabel("y")
        ax.legend(loc="lower right")
    else:
        xs, ys, U, Fx, Fy = p001.field_grid(f, sc, 31)
        X, Y = np.meshgrid(xs, ys)
        mag = np.hypot(Fx, Fy)
        ok = np.isfinite(mag) & (mag > 0)
        Vx = np.where(ok, Fx / np.where(ok, mag, 1.0), 0.0)
        Vy = np.where(ok, Fy / np.where(ok, mag, 1.0), 0.0)
        ax = fig.add_subplot()
        sp = xs[1] - xs[0]
        ax.quiver(X[ok], Y[ok], 0.8 * sp * Vx[ok], 0.8 * sp * Vy[ok], color="C0", angles="xy",
                  scale_units="xy", scale=1.0, width=0.0015)
        _scene(ax, sc, None)
        ax.set_aspect("equal")
        ax.set_xlim(x0, x1), ax.set_ylim(y0, y1)
        ax.set_title("Force field F = -grad U (unit arrows)")
        ax.set_xlabel("x"), ax.set_ylabel("y")
        ax.legend(loc="lower right")
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    return np.asarray(canvas.buffer_rgba())[:, :, :3]


def ours_fig(n):
    if n == 6:
        fig, _ = p001.contour_figure(quick=False, width=W, height=H)
    else:
        fig, _ = (p001.fig05_potential_mesh if n == 5 else p001.fig07_force_quiver)(quick=False)
    return fig.render()


def drawn(img):
    bg = img[0, 0].astype(int)
    return float(np.mean(np.any(np.abs(img.astype(int) - bg) > 8, axis=2)))


def run(quick=False):
    res = C.result("render", "paper 001 figures 5-7 at 1024x768: our renderer vs matplotlib Agg")
    C.header(res)
    mpl = C.optional("matplotlib")
    if mpl is None:
        return C.skip(res, "matplotlib is not installed: bash tools/bench_setup.sh")
    res["versions"] = {"matplotlib": C.version(mpl)}
    backends = list(ml.render.backends())
    if not backends:
        return C.skip(res, "no OpenGL backend of our renderer can be opened here")
    old = os.environ.get("MOTIONLAB_GL_BACKEND")
    reps = 3 if quick else 7
    try:
        for n in (5, 6, 7):
            a, b = ours_fig(n), mpl_fig(n)
            C.agree(res, f"fig {n}: both {W}x{H} with a drawing (ours {a.shape[1]}x{a.shape[0]}, "
                         f"{100 * drawn(a):.0f} % drawn; matplotlib {b.shape[1]}x{b.shape[0]}, {100 * drawn(b):.0f} % drawn)",
                    None, ok=a.shape[:2] == (H, W) == b.shape[:2] and drawn(a) > 0.05 and drawn(b) > 0.05)
            fns = {}
            for be in backends:
                def ours(be=be, n=n):
                    os.environ["MOTIONLAB_GL_BACKEND"] = be
                    ours_fig(n)
                fns[be] = ours
            fns["mpl"] = lambda n=n: mpl_fig(n)
            t = C.alternate(fns, reps)
            for be in backends:
                C.row(res, f"fig {n}", f"motionlab/{be}", t[be])
            C.row(res, f"fig {n}", "matplotlib Agg", t["mpl"])
    finally:
        if old is None:
            os.environ.pop("MOTIONLAB_GL_BACKEND", None)
        else:
            os.environ["MOTIONLAB_GL_BACKEND"] = old
    C.ratios(res)
    C.note(res, "ratio = time / our first backend's. Times include the figure's data (grid, plan), the same "
                "calls on both sides; fig 5's mesh is 121 x 121 (wireframe on), fig 6's grid 241 x 241, fig 7's "
                "31 x 31 arrows.")
    return res


def main():
    return C.cli(run)


if __name__ == "__main__":
    sys.exit(main())
