"""motionlab.experiments under faults, with real processes and a real Dask
LocalCluster: a checkpointed sweep killed (SIGKILL, SIGINT, SIGTERM, a
segfault in-process) resumes to the table an uninterrupted run gives; pool
workers that die, segfault or hang cost only their own row; a Dask worker
that dies costs nothing; a truncated checkpoint is read up to its last
complete row or refused; a mismatched resume is an error naming
``checkpoint``. The tasks are in _sweep_tasks.py (importable by workers)."""
import math
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import motionlab.experiments as ex
import _sweep_tasks as tasks

HERE = Path(__file__).resolve().parent
PYPATH = os.pathsep.join([str(HERE.parents[1] / "bindings" / "python"), str(HERE)])
CLOCKS = ["wall_time"]


def _env(**extra):
    env = dict(os.environ, PYTHONPATH=PYPATH, **extra)
    env.pop(tasks.LOG_ENV, None)
    return env


def _expected_y(df):
    return [tasks.value(x, s)["y"] for x, s in zip(df["x"], df["seed"])]


def _rows_in(path):
    """Complete row records on disk (the header line excluded)."""
    data = Path(path).read_bytes()
    return max(data.count(b"\n") - 1, 0)


def _sweep_script(ckpt, xs, seeds, delay, task="square", extra=""):
    return (f"import motionlab.experiments as ex, _sweep_tasks as t\n"
            f"ex.run(t.{task}, ex.grid(x={xs!r}, delay={delay!r}{extra}), seeds={seeds!r}, progress=False, "
            f"checkpoint={str(ckpt)!r})\n")


def _start(script):
    return subprocess.Popen([sys.executable, "-c", script], env=_env(), stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)


def _wait_rows(proc, path, n, limit=60.0):
    t0 = time.monotonic()
    while time.monotonic() - t0 < limit:
        if os.path.exists(path) and _rows_in(path) >= n:
            return
        if proc.poll() is not None:
            raise AssertionError(f"the sweep ended early: {proc.communicate()}")
        time.sleep(0.02)
    proc.kill()
    raise AssertionError("the sweep wrote too few rows in time")


def _counted_resume(monkeypatch, tmp_path, *args, **kw):
    """Resumes in this process, logging every run the task makes."""
    log = tmp_path / "runs.log"
    monkeypatch.setenv(tasks.LOG_ENV, str(log))
    df = ex.run(*args, progress=False, **kw)
    runs = log.read_text().split("\n")[:-1] if log.exists() else []
    return df, [tuple(int(v) for v in r.split()) for r in runs]


# ------------------------------------------------------------ kill, resume
XS, SEEDS = list(range(10)), [0, 1, 2, 3]


def test_a_sweep_killed_with_sigkill_resumes_to_the_uninterrupted_table(tmp_path, monkeypatch):
    ckpt = tmp_path / "sweep.jsonl"
    proc = _start(_sweep_script(ckpt, XS, SEEDS, 0.03))
    _wait_rows(proc, ckpt, 9)
    proc.send_signal(signal.SIGKILL)
    proc.communicate()
    assert proc.returncode == -signal.SIGKILL
    kept = ex.read_checkpoint(ckpt)
    assert 9 <= len(kept) < len(XS) * len(SEEDS)
    df, runs = _counted_resume(monkeypatch, tmp_path, tasks.square, ex.grid(x=XS, delay=0.03), seeds=SEEDS,
                               checkpoint=ckpt)
    missing = {(x, s) for x in XS for s in SEEDS} - set(zip(kept["x"], kept["seed"]))
    assert sorted(runs) == sorted(missing)  # only the missing keys ran, each once
    s = ex.summary(df)
    assert (s["resumed"], s["executed"], s["failed"]) == (len(kept), len(missing), 0)
    whole = ex.run(tasks.square, ex.grid(x=XS, delay=0.0), seeds=SEEDS, progress=False)
    pd.testing.assert_frame_equal(df.drop(columns=CLOCKS + ["delay"]), whole.drop(columns=CLOCKS + ["delay"]),
                                  check_exact=True)
    assert df["y"].tolist() == _expected_y(df)
    # the resumed rows are the stored ones, bit for bit (their clocks too)
    back = df.set_index(["x", "seed"]).loc[list(zip(kept["x"], kept["seed"]))]
    assert back["wall_time"].tolist() == kept["wall_time"].tolist()


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_ctrl_c_and_sigterm_keep_the_rows_and_say_how_to_resume(tmp_path, sig):
    ckpt = tmp_path / "sweep.jsonl"
    proc = _start(_sweep_script(ckpt, XS, SEEDS, 0.05))
    _wait_rows(proc, ckpt, 4)
    # a second sweep on the same file is refused while the first one runs
    with pytest.raises(ValueError, match="^checkpoint:.*in use"):
        ex.run(tasks.square, ex.grid(x=XS, delay=0.05), seeds=SEEDS, progress=False, checkpoint=ckpt)
    proc.send_signal(sig)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode != 0
    notes = [line for line in err.splitlines() if line.startswith("motionlab.experiments.run: interrupted")]
    assert len(notes) == 1 and f"checkpoint={str(ckpt)!r}" in notes[0]
    kept = ex.read_checkpoint(ckpt)
    assert kept.attrs["dropped_bytes"] == 0  # the file was closed between records
    assert f"{len(kept)} of {len(XS) * len(SEEDS)} rows" in notes[0]
    df = ex.run(tasks.square, ex.grid(x=XS, delay=0.05), seeds=SEEDS, progress=False, checkpoint=ckpt)
    assert ex.summary(df)["resumed"] == len(kept) and df["y"].tolist() == _expected_y(df)


def test_a_segfault_in_process_kills_the_sweep_but_not_its_rows(tmp_path, monkeypatch):
    ckpt, marker = tmp_path / "sweep.jsonl", tmp_path / "crashed-once"
    g = ex.grid(x=[0, 1, 2, 3, 4], mode="segv_once", marker=str(marker))
    script = (f"import motionlab.experiments as ex, _sweep_tasks as t\n"
              f"ex.run(t.fault, ex.grid(x=[0, 1, 2, 3, 4], mode='segv_once', marker={str(marker)!r}), seeds=2, "
              f"progress=False, checkpoint={str(ckpt)!r})\n")
    proc = _start(script)
    proc.communicate(timeout=60)
    assert proc.returncode == -signal.SIGSEGV
    kept = ex.read_checkpoint(ckpt)
    assert kept[["x", "seed"]].values.tolist() == [[x, s] for x in (0, 1, 2) for s in (0, 1)]  # all before x=3
    df, runs = _counted_resume(monkeypatch, tmp_path, tasks.fault, g, seeds=2, checkpoint=ckpt)
    assert sorted(runs) == [(3, 0), (3, 1), (4, 0), (4, 1)]
    assert (df["status"] == "ok").all() and df["y"].tolist() == _expected_y(df)


# --------------------------------------------------------- pool faults
def test_pool_workers_that_die_segfault_or_hang_cost_only_their_own_rows(tmp_path):
    # one sweep, four faults at x = BAD: a SIGKILL, a segfault, a hang past the timeout, a raise
    g = ex.grid(mode=["kill", "segv", "hang", "raise"], x=[1, tasks.BAD, 5])
    ckpt = tmp_path / "pool.jsonl"
    t0 = time.monotonic()
    df = ex.run(tasks.fault, g, seeds=1, n_workers=2, timeout=3.0, progress=False, checkpoint=ckpt)
    assert time.monotonic() - t0 < 60
    bad = df["x"] == tasks.BAD
    assert df.loc[bad, "status"].tolist() == ["crashed", "crashed", "timeout", "error"]
    err = df.loc[bad, "error"].tolist()
    assert "SIGKILL" in err[0] and "SIGSEGV" in err[1] and "timeout=3 s" in err[2] and "planned failure" in err[3]
    good = df[~bad]
    assert (good["status"] == "ok").all() and (good["error"] == "").all() and len(good) == 8
    assert good["y"].tolist() == _expected_y(good) and good["n"].tolist() == [x * 100 for x in good["x"]]
    s = ex.summary(df)
    assert (s["failed"], s["crashed"], s["timeouts"], s["ok"]) == (4, 2, 1, 8)
    # every row, faults included, is in the checkpoint: a rerun runs nothing
    again = ex.run(tasks.fault, g, seeds=1, n_workers=2, timeout=3.0, progress=False, checkpoint=ckpt)
    assert ex.summary(again)["executed"] == 0
    pd.testing.assert_frame_equal(again, df, check_exact=True)
    # raise_errors stops at a crash as at an exception
    with pytest.raises(RuntimeError, match="^crashed: WorkerDied.*SIGSEGV"):
        ex.run(tasks.fault, ex.grid(mode="segv", x=[tasks.BAD]), n_workers=1, raise_errors=True, progress=False)


# ------------------------------------------------------------ dask faults
def test_a_dask_worker_that_dies_mid_sweep_loses_nothing(tmp_path):
    distributed = pytest.importorskip("distributed")
    import dask

    once = ex.grid(mode="kill_once", x=list(range(8)), marker=str(tmp_path / "killed-once"), delay=0.05)
    (tmp_path / "killed-once").touch()  # the reference runs in-process with the fault disarmed
    ref = ex.run(tasks.fault, once, seeds=1, progress=False)
    os.remove(tmp_path / "killed-once")
    # Three faults: a task that kills its worker once (Dask reruns it elsewhere) and one that hangs past
    # the timeout, in one sweep; then, alone (its deaths would count against the tasks queued beside it),
    # a task that kills every worker it runs on: with allowed-failures 1 it ends as KilledWorker, a
    # "crashed" row.
    g = once + ex.Grid([{"mode": "hang", "x": tasks.BAD}])
    with dask.config.set({"distributed.scheduler.allowed-failures": 1}):
        with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                      dashboard_address=None) as cluster, distributed.Client(cluster) as client:
            df = ex.run(tasks.fault, g, seeds=1, client=client, progress=False, timeout=4.0,
                        checkpoint=tmp_path / "d.jsonl")
            killer = ex.run(tasks.fault, ex.grid(mode="kill", x=tasks.BAD), seeds=1, client=client,
                            progress=False)
    head = df.iloc[:len(ref)]
    pd.testing.assert_frame_equal(head.drop(columns=CLOCKS), ref.drop(columns=CLOCKS), check_exact=True,
                                  check_dtype=False)  # n is float in df: the timeout row has none
    assert head["y"].tolist() == _expected_y(head) and (head["status"] == "ok").all()
    assert df["status"].iloc[-1] == "timeout" and "timeout=4 s" in df["error"].iloc[-1]
    s = ex.summary(df)  # the scheduler rescheduled the kill_once task (and any task queued beside it)
    assert s["retried"] >= 1 and (s["failed"], s["crashed"], s["timeouts"]) == (1, 0, 1)
    assert killer["status"].tolist() == ["crashed"] and "KilledWorker" in killer["error"][0]
    assert ex.summary(killer)["retried"] == 2


# --------------------------------------------------------------- damage
def test_a_truncated_checkpoint_is_read_to_its_last_complete_row_or_refused(tmp_path):
    ckpt = tmp_path / "sweep.jsonl"
    full = ex.run(tasks.odd_values, ex.grid(x=[1, 2, 3]), seeds=2, progress=False, checkpoint=ckpt)
    data = ckpt.read_bytes()
    ends = [i + 1 for i, b in enumerate(data) if b == ord("\n")]  # record boundaries
    cut = tmp_path / "cut.jsonl"
    read = refused = 0
    # 150 random cut points, plus every record boundary and the bytes either side of it
    rng = np.random.default_rng(18)
    cuts = sorted(set(rng.integers(0, len(data) + 1, 150).tolist())
                  | {n + d for e in [0] + ends for d in (-1, 0, 1) if 0 <= (n := e) + d <= len(data)})
    for n in cuts:
        cut.write_bytes(data[:n])
        try:
            back = ex.read_checkpoint(cut)
        except ValueError as e:
            assert str(e).startswith("checkpoint:") and n < ends[0]  # only a cut inside the header is refused
            refused += 1
            continue
        k = sum(e <= n for e in ends) - 1  # complete rows before the cut
        assert len(back) == k and back.attrs["dropped_bytes"] == n - ends[k]
        if k:  # (an empty table has no output columns to compare)
            pd.testing.assert_frame_equal(back.reset_index(drop=True), full.iloc[:k].reset_index(drop=True),
                                          check_exact=True)
        read += 1
    assert refused == sum(n < ends[0] for n in cuts) > 0 and read == len(cuts) - refused
    # resuming from a cut in the middle of a record finishes the table, bit for bit for the kept rows
    cut.write_bytes(data[:(ends[2] + ends[3]) // 2])
    df = ex.run(tasks.odd_values, ex.grid(x=[1, 2, 3]), seeds=2, progress=False, checkpoint=cut)
    assert ex.summary(df)["resumed"] == 2 and ex.summary(df)["executed"] == 4
    pd.testing.assert_frame_equal(df.drop(columns=CLOCKS), full.drop(columns=CLOCKS), check_exact=True)
    assert cut.read_bytes().count(b"\n") == 7  # the cut record was dropped, not glued to a new one


def test_values_survive_the_checkpoint_exactly(tmp_path):
    ckpt = tmp_path / "v.jsonl"
    first = ex.run(tasks.odd_values, ex.grid(x=[1, 2]), seeds=2, progress=False, checkpoint=ckpt)
    again = ex.run(tasks.odd_values, ex.grid(x=[1, 2]), seeds=2, progress=False, checkpoint=ckpt)
    pd.testing.assert_frame_equal(again, first, check_exact=True)  # wall_time too: the stored one
    assert again["a"].tolist() == [0.1 + 0.2 * x for x in (1, 1, 2, 2)]
    assert again["tiny"].tolist() == [5e-324, 1e-323] * 2
    assert all(math.copysign(1.0, v) == -1.0 for v in again["neg0"])
    assert again["big"].tolist() == [2 ** 70, 2 ** 70 + 1] * 2 and again["pair"][3] == (2, "b")
    assert again["flag"].tolist() == [False, True] * 2 and again["none"].isna().all()
    assert again["text"][0] == "tab\there\nnewline \u00e9" and again["inf"][0] == -math.inf


def test_a_damaged_or_foreign_file_is_refused_not_guessed_or_overwritten(tmp_path):
    ckpt = tmp_path / "sweep.jsonl"
    ex.run(tasks.square, ex.grid(x=[1, 2, 3]), seeds=1, progress=False, checkpoint=ckpt)
    lines = ckpt.read_bytes().split(b"\n")
    lines[2] = lines[2].replace(b'"n":200', b'"n":201')  # one changed value in a complete record
    ckpt.write_bytes(b"\n".join(lines))
    with pytest.raises(ValueError, match="^checkpoint:.*line 3 is damaged"):
        ex.read_checkpoint(ckpt)
    with pytest.raises(ValueError, match="^checkpoint:.*line 3 is damaged"):
        ex.run(tasks.square, ex.grid(x=[1, 2, 3]), seeds=1, progress=False, checkpoint=ckpt)
    other = tmp_path / "notes.jsonl"
    other.write_text('{"my": "data"}\n')
    with pytest.raises(ValueError, match="^checkpoint:.*not a motionlab sweep checkpoint"):
        ex.run(tasks.square, ex.grid(x=[1]), seeds=1, progress=False, checkpoint=other)
    assert other.read_text() == '{"my": "data"}\n'


# ------------------------------------------------------------- mismatch
def test_a_resume_with_another_task_grid_or_seeds_names_checkpoint(tmp_path):
    ckpt = tmp_path / "sweep.jsonl"
    ex.run(tasks.square, ex.grid(x=[1, 2]), seeds=2, progress=False, checkpoint=ckpt)
    before = ckpt.read_bytes()
    for task, g, seeds, what in ((tasks.fault, ex.grid(x=[1, 2]), 2, "task"),
                                 (tasks.square, ex.grid(x=[1, 3]), 2, "grid"),
                                 (tasks.square, ex.grid(x=[1, 2], delay=0.0), 2, "grid"),
                                 (tasks.square, ex.grid(x=[1, 2]), 3, "seeds")):
        with pytest.raises(ValueError, match=f"^checkpoint:.*holds .*{what}"):
            ex.run(task, g, seeds=seeds, progress=False, checkpoint=ckpt)
    assert ckpt.read_bytes() == before  # a refused resume leaves the file alone


# ----------------------------------------------------------- arguments
def test_bad_checkpoint_timeout_and_rerun_arguments_name_the_argument(tmp_path):
    g = ex.grid(x=[1])
    for bad in (123, b"x.jsonl", "", "a\0b", str(tmp_path / "t.parquet"), str(tmp_path / "t.csv"), str(tmp_path),
                str(tmp_path / "no" / "such" / "dir.jsonl"), True):
        with pytest.raises(ValueError, match="^checkpoint:"):
            ex.run(tasks.square, g, progress=False, checkpoint=bad)
    for bad in (0, -1.0, math.nan, math.inf, True, "5"):
        with pytest.raises(ValueError, match="^timeout:"):
            ex.run(tasks.square, g, progress=False, n_workers=1, timeout=bad)
    with pytest.raises(ValueError, match="^timeout:.*worker processes"):
        ex.run(tasks.square, g, progress=False, timeout=5.0)  # in-process cannot stop a hung call
    with pytest.raises(ValueError, match="^rerun_failed:"):
        ex.run(tasks.square, g, progress=False, checkpoint=tmp_path / "r.jsonl", rerun_failed="yes")
    with pytest.raises(ValueError, match="^rerun_failed:"):
        ex.run(tasks.square, g, progress=False, rerun_failed=True)
    with pytest.raises(ValueError, match="^checkpoint:"):
        ex.read_checkpoint(tmp_path / "absent.jsonl")
    with pytest.raises(ValueError, match="^df:"):
        ex.summary([1, 2])


def test_rerun_failed_and_the_progress_bar_counts(tmp_path, capsys):
    ckpt = tmp_path / "sweep.jsonl"
    g = ex.grid(x=[1, tasks.BAD, 5], mode="raise")
    first = ex.run(tasks.fault, g, seeds=2, progress=False, checkpoint=ckpt)
    assert ex.summary(first)["failed"] == 2
    ex.run(tasks.fault, g, seeds=2, progress=True, checkpoint=ckpt, desc="faults")
    err = capsys.readouterr().err
    assert "6/6" in err and "failed 2, resumed 6" in err
    again = ex.run(tasks.fault, g, seeds=2, progress=False, checkpoint=ckpt, rerun_failed=True)
    s = ex.summary(again)
    assert (s["resumed"], s["executed"], s["retried"], s["failed"]) == (4, 2, 2, 2)
    # the rerun rows replace the old ones in the file (the last record of a key wins)
    assert len(ex.read_checkpoint(ckpt)) == 6 and _rows_in(ckpt) == 8


def test_an_output_the_checkpoint_cannot_hold_is_an_error_row(tmp_path):
    ckpt = tmp_path / "u.jsonl"
    df = ex.run(tasks.unstorable, ex.grid(x=[1, tasks.BAD, 5]), seeds=1, progress=False, checkpoint=ckpt)
    assert df["status"].tolist() == ["ok", "error", "ok"] and "cannot be stored" in df["error"][1]
    assert df["y"][[0, 2]].tolist() == [tasks.value(1, 0)["y"], tasks.value(5, 0)["y"]]
    again = ex.run(tasks.unstorable, ex.grid(x=[1, tasks.BAD, 5]), seeds=1, progress=False, checkpoint=ckpt)
    pd.testing.assert_frame_equal(again, df, check_exact=True)


def test_an_unwritable_checkpoint_is_refused_naming_it():
    if not os.path.isdir("/proc/self"):
        pytest.skip("needs /proc (a directory nobody can create files in)")
    with pytest.raises(ValueError, match="^checkpoint: cannot write"):
        ex.run(tasks.square, ex.grid(x=[1]), progress=False, checkpoint="/proc/self/sweep.jsonl")
