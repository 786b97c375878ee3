#!/usr/bin/env python3
"""The cold screenshot against its yardstick: `slerpviz render --size 1280x720 --out X.png` (the
panels, the default scene), process start to PNG on disk, and `bench_minimal_egl` (the same EGL
context and 4x target, one clear, resolve, readback and PNG), run in turn PAIRS times.

CPU time (user + system, from the kernel's rusage of each child: the machine may be shared, and
CPU time moves less with load than wall time), wall time and peak memory (max RSS) of each run;
printed: the medians of each, and the medians of the pair-by-pair ratios to the yardstick. A
benchmark, not a test: it prints figures and judges nothing.

Usage: tests/bench/render/cold_bench.py [--pairs 9] [--size 1280x720] [--more]
           [SLERPVIZ [BENCH_MINIMAL_EGL]]
  defaults: build/release/app/slerpviz, build/release/tests/bench/render/bench_minimal_egl
  --more: also `--msaa 0` and a single-sample yardstick (bench_minimal_egl OUT 0), in the same
          rotation: what the 4x target itself costs on each side.
Or: cmake --build BUILD --target bench_cold
"""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time


def run(cmd):
    """(CPU seconds, wall seconds, peak MiB) of one run of cmd; exits on failure."""
    t0 = time.monotonic()
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, ru = os.wait4(p.pid, 0)
    wall = time.monotonic() - t0
    err = p.stderr.read().decode(errors="replace")
    p.stderr.close()
    p.returncode = os.waitstatus_to_exitcode(status)
    if p.returncode != 0:
        sys.exit(f"cold_bench: {' '.join(cmd)} failed ({p.returncode}): {err.strip()}")
    return ru.ru_utime + ru.ru_stime, wall, ru.ru_maxrss / 1024.0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--pairs", type=int, default=9)
    ap.add_argument("--size", default="1280x720")
    ap.add_argument("--more", action="store_true")
    ap.add_argument("slerpviz", nargs="?", default="build/release/app/slerpviz")
    ap.add_argument("bare", nargs="?", default="build/release/tests/bench/render/bench_minimal_egl")
    a = ap.parse_args()
    for exe in (a.slerpviz, a.bare):
        if not os.access(exe, os.X_OK):
            sys.exit(f"cold_bench: no executable at {exe}")
    if a.pairs < 1:
        sys.exit("cold_bench: --pairs must be at least 1")
    with tempfile.TemporaryDirectory(prefix="slerpviz-cold-bench-") as out:
        render = [a.slerpviz, "render", "--size", a.size, "--out", os.path.join(out, "render.png")]
        cases = [("slerpviz render", render)]
        if a.more:
            cases.append(("  --msaa 0", render + ["--msaa", "0"]))
            cases.append(("bench_minimal_egl 0 samples", [a.bare, os.path.join(out, "bare0.png"), "0"]))
        cases.append(("bench_minimal_egl", [a.bare, os.path.join(out, "bare.png")]))
        for _, cmd in cases:  # warm-up: the page cache, Mesa's shader cache
            run(cmd)
        got = {name: [] for name, _ in cases}
        for _ in range(a.pairs):
            for name, cmd in cases:
                got[name].append(run(cmd))
    load = os.getloadavg()[0]
    print(f"{a.pairs} rounds, {os.cpu_count()} cores, load average {load:.2f}, LP_NUM_THREADS="
          f"{os.environ.get('LP_NUM_THREADS', 'default')}; medians (CPU = user + system)")
    base = got["bench_minimal_egl"]
    for name, runs in got.items():
        med = [statistics.median(r[i] for r in runs) for i in range(3)]
        ratio = [statistics.median(r[i] / b[i] for r, b in zip(runs, base)) for i in range(3)]
        print(f"  {name:28s} CPU {med[0]:.3f} s  wall {med[1]:.3f} s  peak {med[2]:.1f} MiB   "
              f"/ yardstick: CPU {ratio[0]:.2f}x  wall {ratio[1]:.2f}x  memory {ratio[2]:.2f}x")


if __name__ == "__main__":
    main()
