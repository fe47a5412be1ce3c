"""Rendering paper 001's fig. 6 (potential contour + path) at 1024x768 with
motionlab's offscreen renderer, beside matplotlib's Agg drawing the same
figure (same grid, levels, path, markers, legend, colour bar).

Prints medians and the ratio; never fails on speed.
    .venv/bin/python bench/bench_render.py [--repeats 7]
"""
import argparse
import io
import statistics
import time

import numpy as np

import motionlab as ml
from motionlab.figures import p001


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


if __name__ == "__main__":
    main()
