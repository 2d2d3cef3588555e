#!/usr/bin/env python3
"""An independent check of `fowtsim fatigue`: the same damage-equivalent loads computed here by a
separately written rainflow count, the four-point method (Amzallag et al., "Standardization of the
rainflow counting method for fatigue analysis", Int. J. Fatigue 16 (1994); DIN 45667), with the
residue's ranges counted as half cycles, on histories this script generates (a random walk, a sum of
sines, a quantised noise with plateaus and repeated values). ASTM E1049-85's three-point method, which
fowtsim uses, closes the same cycles and leaves the same residue, so every DEL must agree to 1e-9
(summation order only). Pure Python (no numpy), so it runs wherever the CLI does.

usage: fatigue_reference.py FOWTSIM WORKDIR
"""
import csv
import math
import os
import random
import subprocess
import sys


def reversals(x):
    out = [x[0]]
    slope = 0
    for v in x[1:]:
        d = v - out[-1]
        if d == 0:
            continue
        s = 1 if d > 0 else -1
        if s == slope:
            out[-1] = v
        else:
            out.append(v)
        slope = s
    return out


def four_point(x):
    """(range, count) of the closed cycles, then the residue's halves."""
    cycles = []
    st = []
    for r in reversals(x):
        st.append(r)
        while len(st) >= 4:
            a, b, c, d = st[-4:]
            lo, hi = min(b, c), max(b, c)
            if lo >= min(a, d) and hi <= max(a, d):
                cycles.append((abs(b - c), 1.0))
                del st[-3:-1]
            else:
                break
    for p, q in zip(st, st[1:]):
        cycles.append((abs(p - q), 0.5))
    return cycles


def dels(cycles, m, n_eq):
    return (sum(n * s ** m for s, n in cycles) / n_eq) ** (1.0 / m)


def histories(n, dt):
    rng = random.Random(20261224)
    walk, sines, steps = [0.0], [], []
    for k in range(1, n):
        walk.append(walk[-1] + rng.gauss(0.0, 1.0))
    comps = [(rng.uniform(0.05, 2.0), rng.uniform(0.1, 3.0), rng.uniform(0, 2 * math.pi)) for _ in range(12)]
    for k in range(n):
        t = k * dt
        sines.append(sum(a * math.cos(2 * math.pi * f * t + p) for f, a, p in comps) + 1e3)
        steps.append(round(rng.gauss(0.0, 2.0)) * 0.5)  # on a 0.5 grid: plateaus and equal ranges
    return {"Walk": walk, "Sines": sines, "Steps": steps}


def main():
    cli, work = sys.argv[1], sys.argv[2]
    os.makedirs(work, exist_ok=True)
    n, dt = 6001, 0.05
    h = histories(n, dt)
    names = list(h)
    paths = []
    for j in range(2):  # two records: the second the first reversed in time and scaled
        p = os.path.join(work, f"record{j}.out")
        with open(p, "w") as f:
            f.write("fatigue_reference.py synthetic histories\n\n")
            f.write("Time\t" + "\t".join(names) + "\n")
            f.write("(s)\t" + "\t".join("(kN)" for _ in names) + "\n")
            for k in range(n):
                vals = [h[c][k] if j == 0 else 1.5 * h[c][n - 1 - k] for c in names]
                f.write(repr(k * dt) + "\t" + "\t".join(repr(v) for v in vals) + "\n")
        paths.append(p)
    out = os.path.join(work, "fatigue.csv")
    weights = [0.25, 0.75]
    ms = [3.0, 4.0, 10.0]
    subprocess.run([cli, "fatigue", *paths, "--m", ",".join(str(m) for m in ms), "--weights",
                    ",".join(str(w) for w in weights), "--life-years", "20", "-o", out], check=True)
    rows = list(csv.DictReader(line for line in open(out) if not line.startswith("#")))
    T = (n - 1) * dt
    life = 20 * 365.25 * 86400.0
    failures = 0
    checked = 0
    for r in rows:
        c, m = r["channel"], float(r["m"])
        if r["record"] == "lifetime":
            moment = 0.0
            for j, w in enumerate(weights):
                x = h[c] if j == 0 else [1.5 * v for v in reversed(h[c])]
                moment += w * (life / T) * sum(k * s ** m for s, k in four_point(x))
            ref = (moment / life) ** (1.0 / m)
        else:
            j = paths.index(r["record"])
            x = h[c] if j == 0 else [1.5 * v for v in reversed(h[c])]
            ref = dels(four_point(x), m, T)
        got = float(r["del"])
        checked += 1
        if not abs(got - ref) <= 1e-9 * abs(ref):
            failures += 1
            print(f"MISMATCH {r['record']} {c} m={m}: fowtsim {got!r}, four-point {ref!r}")
    print(f"{checked} DELs compared with the four-point count, {failures} differ by more than 1e-9")
    if checked != (len(paths) + 1) * len(names) * len(ms):
        print("unexpected number of rows:", checked)
        return 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
