"""Rendering paper 001's fig. 6 (potential contour + path) at 1024x768 with
motionlab's offscreen renderer, beside matplotlib's Agg drawing the same
figure (same grid, levels, path, markers, legend, colour bar).

Also the cost of the constrained layout pass (docs/rendering.md): the pass
alone (forced by asking an axes for its rect after marking the layout
stale), and a 2 x 2 composite with titles, labels, a colour bar and a
figure title drawn with layout="constrained" and "none", beside matplotlib
Agg drawing the same composite with its own constrained layout.

Prints medians and the ratio; never fails on speed.
    .venv/bin/python bench/bench_render.py [--repeats 7]
"""
import argparse
import io
import statistics
import time

import numpy as np

import motionlab as ml
from motionlab.papers.p001 import figures as p001


def time_it(fn, repeats):
    ts = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t0)
    return statistics.median(ts)


def ours_once():
    fig, _ = p001.contour_figure(quick=False, width=1024, height=768)
    fig.render()


def mpl_once():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    sc = ml.scenarios.p001.load()["field"]
    f = ml.scenarios.p001.field()
    path = ml.plan_gradient(f, sc["start"], step=sc["step"], goal_tol=sc["goal_tol"])
    x0, x1, y0, y1 = sc["domain"]
    xs, ys = np.linspace(x0, x1, 241), np.linspace(y0, y1, 241)
    U, _, _ = f.grid(xs, ys)
    fig, ax = plt.subplots(figsize=(10.24, 7.68), dpi=100)
    cs = ax.contour(xs, ys, np.minimum(U, p001.U_CAP), levels=np.linspace(50, p001.U_CAP, 30), cmap="viridis")
    fig.colorbar(cs, ax=ax, label="U")
    ax.plot(path.path[:, 0], path.path[:, 1], color="C3", lw=2.5, label="path")
    obs = np.asarray(sc["obstacles"])
    ax.plot(obs[:, 0], obs[:, 1], "kx", ms=11, label="obstacles")
    ax.plot(*sc["start"], "o", color="C2", ms=11, label="start")
    ax.plot(*sc["goal"], "*", color="C1", ms=14, label="goal")
    ax.set_aspect("equal")
    ax.set_title("Equipotential lines and the collision-free path")
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.legend(loc="lower right")
    buf = io.BytesIO()
    fig.canvas.draw()
    np.asarray(fig.canvas.buffer_rgba())  # the pixels, as our renderer returns them
    plt.close(fig)


def composite(layout="constrained"):
    """Our 2 x 2 composite (long labels, titles, colour bar, figure title)."""
    fig = ml.render.Figure(1024, 768, layout=layout)
    fig.suptitle("a made-up composite")
    t = np.linspace(0, 10, 400)
    axes = []
    for r in range(2):
        for c in range(2):
            ax = fig.axes(rect=(0.05 + 0.48 * c, 0.53 - 0.46 * r, 0.42, 0.4), title=f"panel {2 * r + c}",
                          xlabel="a rather long x label [units]", ylabel="displacement [mm]")
            ax.line(np.c_[t, 1000 * np.sin(t + r + c)], color="C0", label="signal")
            ax.legend()
            axes.append(ax)
    axes[1].colorbar("viridis", 0.0, 12.5, label="potential U")
    return fig, axes


def mpl_composite():
    from matplotlib.figure import Figure

    fig = Figure(figsize=(10.24, 7.68), dpi=100, layout="constrained")
    fig.suptitle("a made-up composite")
    t = np.linspace(0, 10, 400)
    axs = fig.subplots(2, 2)
    for k, ax in enumerate(axs.ravel()):
        ax.plot(t, 1000 * np.sin(t + k // 2 + k % 2), color="C0", label="signal")
        ax.set_title(f"panel {k}")
        ax.set_xlabel("a rather long x label [units]")
        ax.set_ylabel("displacement [mm]")
        ax.legend()
    import matplotlib.cm as cm
    import matplotlib.colors as mc

    fig.colorbar(cm.ScalarMappable(mc.Normalize(0, 12.5), "viridis"), ax=axs[0, 1], label="potential U")
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    FigureCanvasAgg(fig)
    fig.canvas.draw()
    np.asarray(fig.canvas.buffer_rgba())


def layout_pass(fig, axes, repeats):
    """Median seconds of the layout pass alone (suptitle marks it stale, rect runs it)."""
    def once():
        fig.suptitle("a made-up composite")
        axes[0].rect
    return time_it(once, max(repeats, 50))


def layout_bench(repeats):
    fig, axes = composite()
    t_pass = layout_pass(fig, axes, repeats)
    one = ml.render.Figure(1024, 768)
    ax = one.axes(title="one axes: contour, colour bar, outside legend", xlabel="x", ylabel="y")
    xs = np.linspace(-3, 3, 121)
    ax.contour(xs, xs, np.add.outer(xs ** 2, xs ** 2), levels=20)
    ax.line(np.c_[xs, np.sin(xs)], label="path")
    ax.colorbar("viridis", 0.0, 18.0, label="U")
    ax.legend("outside")
    t_pass1 = layout_pass(one, [ax], repeats)
    t_on = time_it(lambda: composite("constrained")[0].render(), repeats)
    t_off = time_it(lambda: composite("none")[0].render(), repeats)
    t_mpl = time_it(mpl_composite, repeats)
    print(f"layout pass alone, 2x2 composite          : {t_pass * 1e6:8.0f} us median")
    print(f"layout pass alone, one axes + colour bar  : {t_pass1 * 1e6:8.0f} us median")
    print(f"2x2 composite 1024x768, layout=constrained: {t_on * 1e3:8.1f} ms median")
    print(f"2x2 composite 1024x768, layout=none       : {t_off * 1e3:8.1f} ms median")
    print(f"2x2 composite 1024x768, matplotlib Agg constrained: {t_mpl * 1e3:8.1f} ms median")
    print(f"ratio matplotlib / motionlab constrained: {t_mpl / t_on:.2f}x  (target: >= 1, ours no slower)")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=7)
    a = ap.parse_args()
    print(f"renderer backends usable: {ml.render.backends()}")
    ours_once(); mpl_once()  # warm up (context creation, font cache)
    res = {}
    for backend in ml.render.backends():
        import os

        os.environ["MOTIONLAB_GL_BACKEND"] = backend
        res[backend] = time_it(ours_once, a.repeats)
    t_mpl = time_it(mpl_once, a.repeats)
    for backend, t in res.items():
        print(f"fig 6 (contour + path) 1024x768, motionlab/{backend:6s}: {t * 1e3:8.1f} ms median "
              f"(includes field grid 241x241 and planning)")
    print(f"fig 6 (contour + path) 1024x768, matplotlib Agg   : {t_mpl * 1e3:8.1f} ms median")
    for backend, t in res.items():
        print(f"ratio matplotlib / motionlab-{backend}: {t_mpl / t:.2f}x  (target: >= 1, ours no slower)")
    layout_bench(a.repeats)


if __name__ == "__main__":
    main()
