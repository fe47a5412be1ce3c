"""Cost of checkpointing a sweep: the paper-003 table-3 sweep (``p003_global_plan``
on ``u_shape`` with EMCOA, MCOA, GA and A*, 30 seeds, the grid of
papers/p003/figures.py's table 3) run in-process with and without ``checkpoint=``.

Prints, per repeat and as medians: the sweep's wall time either way, the
time spent inside the checkpoint writer per row (encode, checksum, one
append), the bytes per row, and the wall time of a rerun that resumes
every row from the file (reading and checking it).

    PYTHONPATH=bindings/python python bench/bench_sweep_checkpoint.py [--seeds 30] [--repeats 3]
"""
import argparse
import os
import statistics
import tempfile
import time

import motionlab.experiments as ex


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, default=30)
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    g = ex.grid(scenario=["u_shape"], algorithm=["emcoa", "mcoa", "ga", "astar"])
    plain, with_ck, per_row, resume, size = [], [], [], [], []
    with tempfile.TemporaryDirectory() as d:
        for r in range(args.repeats):
            t0 = time.perf_counter()
            ref = ex.run(ex.p003_global_plan, g, seeds=args.seeds, progress=False)
            plain.append(time.perf_counter() - t0)
            path = os.path.join(d, f"t3-{r}.jsonl")
            t0 = time.perf_counter()
            df = ex.run(ex.p003_global_plan, g, seeds=args.seeds, progress=False, checkpoint=path)
            with_ck.append(time.perf_counter() - t0)
            per_row.append(df.attrs["checkpoint_seconds"] / len(df))
            size.append(os.path.getsize(path) / len(df))
            t0 = time.perf_counter()
            again = ex.run(ex.p003_global_plan, g, seeds=args.seeds, progress=False, checkpoint=path)
            resume.append(time.perf_counter() - t0)
            assert ex.summary(again)["executed"] == 0
            same = again.drop(columns=["wall_time", "cpu_time"]).equals(ref.drop(columns=["wall_time", "cpu_time"]))
            print(f"repeat {r}: {len(df)} rows; sweep {plain[-1]:.2f} s plain, {with_ck[-1]:.2f} s checkpointed; "
                  f"writer {1e6 * per_row[-1]:.1f} us/row; {size[-1]:.0f} B/row; full resume {resume[-1]:.3f} s; "
                  f"resumed table equals the plain run's: {same}")
    m = statistics.median
    print(f"median over {args.repeats}: sweep {m(plain):.2f} s plain vs {m(with_ck):.2f} s checkpointed "
          f"({100 * (m(with_ck) - m(plain)) / m(plain):+.1f} %, machine noise included); checkpoint writer "
          f"{1e6 * m(per_row):.1f} us per row = {100 * m(per_row) * len(df) / m(plain):.3f} % of the sweep; "
          f"{m(size):.0f} bytes per row; resuming all {len(df)} rows {1e3 * m(resume):.1f} ms "
          f"({1e6 * m(resume) / len(df):.0f} us per row)")


if __name__ == "__main__":
    main()
