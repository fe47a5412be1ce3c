"""Shared helpers of the peer benchmarks: optional imports, alternating
timing, medians, the printed format and the machine-readable result.

Every benchmark module has ``run(quick=False) -> dict`` and a ``main()`` that
prints and returns 0. The dict (see :func:`result`) is what
``bench/peers/run_all.py`` collects into ``bench/results.md``:

    {"name": ..., "title": ..., "skipped": None or "why",
     "agreement": [{"check": ..., "tolerance": ..., "value": ..., "ok": bool}],
     "rows": [{"case": ..., "tool": ..., "median_ms": ..., ...}],
     "notes": [...], "versions": {"lib": "1.2"}}
"""
from __future__ import annotations

import argparse
import importlib
import statistics
import sys
import time
from pathlib import Path

import numpy as np

# Let `python bench/peers/bench_x.py` find motionlab from a checkout (the
# run_all runner and tools/bench.sh also set PYTHONPATH).
_root = Path(__file__).resolve().parents[2]
if str(_root / "bindings" / "python") not in sys.path:
    sys.path.insert(0, str(_root / "bindings" / "python"))


def optional(module: str):
    """The module, or None when it is not installed (or fails to import)."""
    try:
        return importlib.import_module(module)
    except Exception:  # a broken install must skip too, not crash the run
        return None


def version(module) -> str:
    v = getattr(module, "__version__", None)
    if v is None:
        try:
            from importlib.metadata import version as dist_version

            v = dist_version(module.__name__.split(".")[0])
        except Exception:
            v = "?"
    return str(v)


def result(name: str, title: str) -> dict:
    return {"name": name, "title": title, "skipped": None, "agreement": [], "rows": [],
            "notes": [], "versions": {}}


def skip(res: dict, why: str) -> dict:
    res["skipped"] = why
    print(f"[{res['name']}] SKIPPED: {why}")
    return res


def agree(res: dict, check: str, value: float | None, tolerance: float | None = None,
          ok: bool | None = None) -> bool:
    """Records an agreement check; ok defaults to value <= tolerance. A
    yes/no check passes value=None and ok."""
    ok = bool(value <= tolerance) if ok is None else bool(ok)
    res["agreement"].append({"check": check, "value": None if value is None else float(value),
                             "tolerance": None if tolerance is None else float(tolerance), "ok": ok})
    print(f"  agreement: {agree_text(res['agreement'][-1])}")
    return ok


def agree_text(a: dict) -> str:
    verdict = "OK" if a["ok"] else "DIFFERENT"
    if a["value"] is None:
        return f"{verdict}: {a['check']}"
    return f"{verdict}: {a['check']}: {a['value']:.3g} (tolerance {a['tolerance']:.3g})"


def time_once(fn) -> float:
    t0 = time.perf_counter()
    fn()
    return time.perf_counter() - t0


def alternate(fns: dict, repeats: int, warmup: int = 1, inner: int = 1) -> dict:
    """Times every callable `repeats` times, interleaved (A B C, B C A, ...)
    so that a change in the machine's load hits all tools alike. Each sample
    is one call of fn repeated `inner` times, divided by `inner`. Returns
    {name: [seconds per call, ...]}."""
    names = list(fns)
    for _ in range(warmup):
        for n in names:
            fns[n]()
    times = {n: [] for n in names}
    for r in range(repeats):
        k = r % len(names)
        for n in names[k:] + names[:k]:
            fn = fns[n]
            t0 = time.perf_counter()
            for _ in range(inner):
                fn()
            times[n].append((time.perf_counter() - t0) / inner)
    return times


def median(xs) -> float:
    return float(statistics.median(xs))


def iqr(xs) -> tuple:
    q1, q3 = np.percentile(np.asarray(xs, float), [25, 75])
    return float(q1), float(q3)


def fmt_time(s: float) -> str:
    if s < 1e-6:
        return f"{s * 1e9:.0f} ns"
    if s < 1e-3:
        return f"{s * 1e6:.2f} µs"
    if s < 1.0:
        return f"{s * 1e3:.2f} ms"
    return f"{s:.2f} s"


def row(res: dict, case: str, tool: str, seconds=None, **extra) -> dict:
    """One table row. `seconds` is the time of one unit of work: either one
    number, or the samples of :func:`alternate` (one per interleaved round),
    of which the row keeps the median and states the spread (interquartile
    range) and which :func:`ratios` pairs round by round."""
    r = {"case": case, "tool": tool}
    if seconds is not None:
        xs = np.atleast_1d(np.asarray(seconds, float))
        med = float(np.median(xs))
        r["median"] = fmt_time(med)
        r["median_s"] = med
        if xs.size > 1:
            q1, q3 = iqr(xs)
            r["spread"] = f"{fmt_time(q1)} – {fmt_time(q3)}"
            r["rounds"] = str(xs.size)
            r["_samples"] = xs.tolist()
    r.update(extra)
    res["rows"].append(r)
    tail = "  ".join(f"{k} {v}" for k, v in extra.items())
    print(f"  {case:34s} {tool:28s} {r.get('median', ''):>11s}  {r.get('spread', '')}  {tail}")
    return r


def ratios(res: dict, baseline_tool_prefix: str = "motionlab") -> None:
    """Adds 'ratio' = time / time of our row of the same case (> 1: slower
    than ours). When both rows carry samples of the same interleaved rounds,
    the ratio is the median of the per-round ratios and 'ratio spread' their
    interquartile range, so that one noisy round cannot decide it; otherwise
    it is the ratio of the medians."""
    base = {}
    for r in res["rows"]:
        if r["tool"].startswith(baseline_tool_prefix) and "median_s" in r:
            base.setdefault(r["case"], r)
    for r in res["rows"]:
        b = base.get(r["case"])
        if not b or "median_s" not in r or b["median_s"] <= 0:
            continue
        a, o = r.get("_samples"), b.get("_samples")
        if a is not None and o is not None and len(a) == len(o) and r is not b:
            per = np.asarray(a) / np.asarray(o)
            r["ratio"] = f"{float(np.median(per)):.3g}"
            q1, q3 = iqr(per)
            r["ratio spread"] = f"{q1:.3g} – {q3:.3g}"
        else:
            r["ratio"] = f"{r['median_s'] / b['median_s']:.3g}"
        if r is not b:
            print(f"  ratio {r['case']}: {r['tool']} / {b['tool']} = {r['ratio']} {r.get('ratio spread', '')}")


def note(res: dict, text: str) -> None:
    res["notes"].append(text)
    print(f"  note: {text}")


def header(res: dict) -> None:
    print(f"== {res['name']}: {res['title']}")


def cli(run) -> int:
    """`python bench_x.py [--quick]`: runs, prints; exit code 0 even on skip."""
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="small sizes, few repeats (smoke run)")
    a = ap.parse_args()
    run(quick=a.quick)
    return 0
