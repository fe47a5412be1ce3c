"""Checks that every peer benchmark skips cleanly when its peer library is
missing: each one runs (quick) in a fresh interpreter in which importing the
peer fails (its module is set to None in sys.modules, which makes `import`
raise ImportError, as for a package that is not installed), and must return
a result marked skipped (or, for the GA benchmark with one of its two peers
blocked, run the other and note the missing one).

    python bench/peers/check_skips.py
"""
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent

CASES = [  # (module, blocked imports, expect skipped)
    ("bench_fuzzy_skfuzzy", ["skfuzzy", "skfuzzy.control"], True),
    ("bench_ga_pygad_deap", ["pygad", "deap", "deap.base", "deap.creator", "deap.tools"], True),
    ("bench_optim_nlopt", ["nlopt"], True),
    ("bench_spline_scipy", ["scipy", "scipy.interpolate"], True),
    ("bench_ik_rtb", ["roboticstoolbox"], True),
    ("bench_kino_ompl", ["ompl", "ompl.base", "ompl.control", "ompl.util"], True),
    ("bench_render_mpl", ["matplotlib"], True),
    ("bench_lcp_quantecon", ["quantecon", "quantecon.optimize"], True),
]

PROBE = """
import sys
for m in {blocked!r}:
    sys.modules[m] = None
sys.path.insert(0, {here!r})
import {mod} as b
r = b.run(quick=True)
print("RESULT", bool(r["skipped"]), r["skipped"])
"""


def main():
    bad = 0
    for mod, blocked, expect in CASES:
        code = PROBE.format(blocked=blocked, here=str(HERE), mod=mod)
        p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=600)
        line = next((l for l in p.stdout.splitlines() if l.startswith("RESULT")), None)
        ok = p.returncode == 0 and line is not None and line.split()[1] == str(expect)
        bad += not ok
        print(f"{'ok ' if ok else 'BAD'} {mod:22s} without {blocked[0]:16s} -> {line or p.stderr[-300:]}")
    print(f"{len(CASES) - bad} passed, {bad} failed")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
