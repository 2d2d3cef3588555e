#!/usr/bin/env python3
"""A 60 s coupled OC4 + NREL 5 MW run from Python against the CLI (issue #24: within 5 % of the CLI's
wall time), and four models in four Python threads against one (concurrent.futures).

  1. The demo case (cases/oc4_5mw/rated_jonswap.yaml, t_end 60 s): `fowtsim run CASE -o DIR` as a
     process (its whole wall time: start, reading, set-up, run, the .out written) against
     fowtsim.load + fowtsim.run in this process (reading, set-up, run, the arrays). Interleaved,
     --repeat times each, one thread each (OMP_NUM_THREADS=1: the kinematics set-up is the only
     parallel part); medians and the ratio.
  2. --threads-models N (default 4) copies of the model run by a ThreadPoolExecutor of N threads
     (the GIL is released while C++ runs) against one run alone: speed-up = N T(one) / T(N at once).
     On a machine of C idle cores the ideal is min(N, C).
  3. The same N runs as N CLI processes at once against one: what the (shared) machine gives at that
     moment, the yardstick of 2.

Speed is reported, never asserted (a shared machine's timings are not a test).

usage: PYTHONPATH=build/python /usr/bin/python3 bench/python_vs_cli.py [--cli build/bin/fowtsim]
       [--repeat 5] [--t-end 60] [--threads-models 4]
"""
import argparse
import concurrent.futures
import os
import pathlib
import statistics
import subprocess
import tempfile
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")  # before the module reads it (default_threads)
import fowtsim  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
CASE = ROOT / "cases" / "oc4_5mw" / "rated_jonswap.yaml"


def python_run(t_end):
    t0 = time.perf_counter()
    m = fowtsim.load(CASE, set={"simulation.t_end": t_end})
    fowtsim.run(m, threads=1)
    return time.perf_counter() - t0


def cli_run(cli, t_end, out):
    t0 = time.perf_counter()
    subprocess.run([cli, "run", str(CASE), "-o", out, "--threads", "1", "--set", f"simulation.t_end={t_end}"],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - t0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cli", default=str(ROOT / "build" / "bin" / "fowtsim"))
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--t-end", type=float, default=60.0)
    ap.add_argument("--threads-models", type=int, default=4)
    a = ap.parse_args()
    print(f"{CASE.relative_to(ROOT)}, t_end {a.t_end:g} s, {os.cpu_count()} cores, load {os.getloadavg()[0]:.2f}")

    py, cl = [], []
    with tempfile.TemporaryDirectory() as out:
        python_run(a.t_end)  # warm: the page cache, the module's first import
        for _ in range(a.repeat):
            cl.append(cli_run(a.cli, a.t_end, out))
            py.append(python_run(a.t_end))
    mp, mc = statistics.median(py), statistics.median(cl)
    print(f"1. CLI    median {mc:.3f} s  (runs: {' '.join(f'{x:.3f}' for x in cl)})")
    print(f"   Python median {mp:.3f} s  (runs: {' '.join(f'{x:.3f}' for x in py)})")
    print(f"   Python / CLI = {mp / mc:.3f}  ({100 * (mp / mc - 1):+.1f} %; issue: within 5 %)")

    n = a.threads_models
    models = [fowtsim.load(CASE, set={"simulation.t_end": a.t_end}) for _ in range(n)]

    def one(m):
        t0 = time.perf_counter()
        fowtsim.run(m, threads=1)
        return time.perf_counter() - t0

    alone, together, conc1, concn = [], [], [], []
    with concurrent.futures.ThreadPoolExecutor(max_workers=n) as pool:
        for _ in range(max(1, a.repeat // 2)):
            c0 = time.process_time()
            alone.append(one(models[0]))
            conc1.append((time.process_time() - c0) / alone[-1])
            t0, c0 = time.perf_counter(), time.process_time()
            list(pool.map(one, models))
            together.append(time.perf_counter() - t0)
            concn.append((time.process_time() - c0) / together[-1])
    t1, tn = statistics.median(alone), statistics.median(together)
    print(f"2. one model alone {t1:.3f} s; {n} models in {n} threads {tn:.3f} s: speed-up {n * t1 / tn:.2f} "
          f"(ideal on {os.cpu_count()} cores: {min(n, os.cpu_count())})")
    # The machine's own parallelism at that moment: the same N runs as N CLI processes at once.
    with tempfile.TemporaryDirectory() as out:
        procs_one, procs_n = [], []
        for _ in range(max(1, a.repeat // 2)):
            procs_one.append(cli_run(a.cli, a.t_end, out))
            t0 = time.perf_counter()
            ps = [subprocess.Popen([a.cli, "run", str(CASE), "-o", os.path.join(out, str(i)), "--threads", "1",
                                    "--set", f"simulation.t_end={a.t_end}"],
                                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL) for i in range(n)]
            for p in ps:
                p.wait()
            procs_n.append(time.perf_counter() - t0)
    p1, pn = statistics.median(procs_one), statistics.median(procs_n)
    print(f"3. the same as CLI processes: one {p1:.3f} s, {n} at once {pn:.3f} s: speed-up {n * p1 / pn:.2f} "
          f"(what the machine gives now; the threads' should match it)")
    # CPU time of the process over wall time: the cores it kept busy (1 at most with the GIL held)
    print(f"   cores busy (process CPU / wall): alone {statistics.median(conc1):.2f}, "
          f"{n} threads {statistics.median(concn):.2f}; load average {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
