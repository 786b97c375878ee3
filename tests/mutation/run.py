#!/usr/bin/env python3
"""Mutation check of the test suite: each mutant in mutants.txt is one small source edit that
breaks a behaviour the README promises; the suite must turn red for every one of them.

For each mutant: the edit is applied (its `from` text must occur exactly once, or the mutant is
reported stale), the named targets are built, the named test commands are run (in the build
directory; any non-zero exit is "caught"), and the file is put back byte for byte whatever
happens. Only the test binaries that concern a mutant run, most with a gtest filter, so the whole
list takes minutes rather than the full suite's half hour.

    tests/mutation/run.py                  # all mutants, build/release
    tests/mutation/run.py --only form5-order,png-in-place
    tests/mutation/run.py --build-dir build/ci --list
    tests/mutation/run.py --check          # does every edit still apply to the sources?

Exit status: 0 when every mutant was caught, 1 when one survived or was stale. Not run by CI
(it rebuilds per mutant); the README's Testing section quotes its last figure.
"""
import argparse
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def parse(path):
    """Blocks of `key: value` lines separated by blank lines; '#' lines are comments. `from` and
    `to` may repeat (each pair is one edit, applied in order); `\\n` in them is a newline."""
    mutants, cur = [], None
    with open(path, encoding="utf-8") as f:
        for raw in f:
            line = raw.rstrip("\n")
            if line.startswith("#"):
                continue
            if not line.strip():
                cur = None
                continue
            key, _, value = line.partition(":")
            key, value = key.strip(), value[1:] if value.startswith(" ") else value
            if cur is None:
                cur = {"edits": [], "build": [], "run": []}
                mutants.append(cur)
            if key == "name":
                cur["name"] = value.strip()
            elif key == "why":
                cur["why"] = value.strip()
            elif key == "file":
                cur["file"] = value.strip()
            elif key == "from":
                cur["edits"].append([value.replace("\\n", "\n"), None])
            elif key == "to":
                cur["edits"][-1][1] = value.replace("\\n", "\n")
            elif key == "build":
                cur["build"] += value.split()
            elif key == "run":
                cur["run"].append(value.strip())
            else:
                sys.exit(f"{path}: unknown key {key!r} in {line!r}")
    for m in mutants:
        for k in ("name", "file", "build", "run"):
            if not m.get(k):
                sys.exit(f"{path}: mutant {m.get('name', '?')} lacks {k}")
    return mutants


def run_one(m, build_dir, log, jobs):
    path = os.path.join(ROOT, m["file"])
    with open(path, "rb") as f:
        original = f.read()
    text = original.decode("utf-8")
    for old, new in m["edits"]:
        if text.count(old) != 1:
            return "stale", f"'from' occurs {text.count(old)} times in {m['file']}: {old!r}"
        text = text.replace(old, new)
    try:
        with open(path, "wb") as f:
            f.write(text.encode("utf-8"))
        b = subprocess.run(["cmake", "--build", build_dir, "--parallel", str(jobs), "--target", *m["build"]],
                           stdout=log, stderr=subprocess.STDOUT)
        if b.returncode != 0:
            return "BROKEN", "does not build: fix the mutant (a compile error proves nothing)"
        for cmd in m["run"]:
            log.write(f"\n$ {cmd}\n".encode())
            log.flush()
            r = subprocess.run(cmd, shell=True, cwd=build_dir, stdout=log, stderr=subprocess.STDOUT)
            if r.returncode != 0:
                return "caught", next((w for w in cmd.split() if "/" in w), cmd.split()[0])
        return "SURVIVED", "every command passed"
    finally:
        with open(path, "wb") as f:
            f.write(original)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build-dir", default=os.path.join(ROOT, "build", "release"))
    ap.add_argument("--mutants", default=os.path.join(HERE, "mutants.txt"))
    ap.add_argument("--only", help="comma-separated names, run in that order")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2, help="build jobs (default: the cores)")
    ap.add_argument("--list", action="store_true")
    ap.add_argument("--check", action="store_true", help="only check that every edit still applies")
    ap.add_argument("--log", default=None, help="build and test output (default: BUILD/mutation.log)")
    a = ap.parse_args()
    mutants = parse(a.mutants)
    if a.only:
        want = set(a.only.split(","))
        unknown = want - {m["name"] for m in mutants}
        if unknown:
            sys.exit("unknown mutants: " + ", ".join(sorted(unknown)))
        by_name = {m["name"]: m for m in mutants}
        mutants = [by_name[n] for n in a.only.split(",")]  # in the order given
    if a.list:
        for m in mutants:
            print(f"{m['name']:32} {m['file']}: {m.get('why', '')}")
        return 0
    if a.check:
        stale = 0
        for m in mutants:
            path = os.path.join(ROOT, m["file"])
            text = open(path, encoding="utf-8").read() if os.path.exists(path) else ""
            for old, _ in m["edits"]:
                if text.count(old) != 1:
                    stale += 1
                    print(f"stale    {m['name']:32} 'from' occurs {text.count(old)} times in {m['file']}")
        print(f"{len(mutants)} mutants, {stale} stale")
        return 1 if stale else 0
    build_dir = os.path.abspath(a.build_dir)
    if not os.path.isdir(build_dir):
        sys.exit(f"{build_dir}: no build directory (cmake --preset release first)")
    log_path = a.log or os.path.join(build_dir, "mutation.log")
    caught = 0
    bad = []
    with open(log_path, "wb") as log:
        for m in mutants:
            t0 = time.monotonic()
            log.write(f"\n===== {m['name']}\n".encode())
            log.flush()
            verdict, detail = run_one(m, build_dir, log, a.jobs)
            caught += verdict == "caught"
            if verdict != "caught":
                bad.append(m["name"])
            print(f"{verdict:8} {m['name']:32} {time.monotonic() - t0:5.0f} s  {detail}", flush=True)
        # The sources are back as they were: rebuild what the mutants built.
        targets = sorted({t for m in mutants for t in m["build"]})
        subprocess.run(["cmake", "--build", build_dir, "--parallel", str(a.jobs), "--target", *targets],
                       stdout=log, stderr=subprocess.STDOUT)
    print(f"caught {caught} of {len(mutants)} mutants ({100.0 * caught / max(1, len(mutants)):.0f} %); log: {log_path}")
    if bad:
        print("not caught: " + ", ".join(bad))
    return 0 if not bad else 1


if __name__ == "__main__":
    sys.exit(main())
