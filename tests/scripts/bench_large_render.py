#!/usr/bin/python3
"""Time and memory of drawing a 10^6-point fit (docs/performance.md, "Large inputs").

  /usr/bin/python3 tests/scripts/bench_large_render.py BUILD/continuum [--before OTHER/continuum]
      [--rounds 3] [--points 1000000] [--shape spiral|sine] [--work DIR]

Writes the input with make_big_fit_input.py (into --work, default a temporary folder), then runs under
/usr/bin/time -v, ROUNDS times each, rounds interleaved (and with --before, each run of the other build next
to the same run of this one):
  - `continuum fit IN` (read, fit, write the spline to /dev/null), for the fixed cost of reading and fitting;
  - `continuum render IN -o OUT.png --size 1600x1000` with `--comb --knots`, nothing, `--knots`, `--comb`;
  - the editor's offscreen frame, `continuum IN --offscreen OUT.png` (its default size, 3 frames).
Prints a markdown table: median wall time (and its range), median CPU time (user + system, which other load on
the machine disturbs less) and median maximum resident set size of each, and with --before the ratios
before / after. A report, not a test: exits 0 unless a program cannot be run at all; a run that fails
(exit status or signal) shows as such in the table.
"""
import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
RUNS = [
    ("fit (read, fit, write)", ["fit", "{input}"]),
    ("render --comb --knots", ["render", "{input}", "-o", "{out}", "--size", "1600x1000", "--comb", "--knots"]),
    ("render (curves only)", ["render", "{input}", "-o", "{out}", "--size", "1600x1000"]),
    ("render --knots", ["render", "{input}", "-o", "{out}", "--size", "1600x1000", "--knots"]),
    ("render --comb", ["render", "{input}", "-o", "{out}", "--size", "1600x1000", "--comb"]),
    ("editor offscreen frame", ["{input}", "--offscreen", "{out}"]),
]


def run(exe, args):
    """(wall seconds, CPU seconds (user + system), max RSS in MB, failure or None) of one run under
    /usr/bin/time -v."""
    proc = subprocess.run(["/usr/bin/time", "-v", exe] + args, stdout=subprocess.DEVNULL,
                          stderr=subprocess.PIPE, text=True)
    err = proc.stderr
    wall = re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): (?:(\d+):)?(\d+):([\d.]+)", err)
    rss = re.search(r"Maximum resident set size \(kbytes\): (\d+)", err)
    user = re.search(r"User time \(seconds\): ([\d.]+)", err)
    system = re.search(r"System time \(seconds\): ([\d.]+)", err)
    cpu = float(user.group(1)) + float(system.group(1)) if user and system else float("nan")
    status = re.search(r"Exit status: (\d+)", err)
    signal = re.search(r"Command terminated by signal (\d+)", err)
    seconds = (int(wall.group(1) or 0) * 3600 + int(wall.group(2)) * 60 + float(wall.group(3))) if wall else float("nan")
    megabytes = int(rss.group(1)) / 1024.0 if rss else float("nan")
    failure = None
    if signal:
        failure = "signal %s" % signal.group(1)
    elif status and status.group(1) != "0":
        failure = "exit %s" % status.group(1)
    return seconds, cpu, megabytes, failure


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("exe")
    parser.add_argument("--before")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--points", type=int, default=10**6)
    parser.add_argument("--shape", default="spiral", choices=["spiral", "sine"])
    parser.add_argument("--work")
    a = parser.parse_args()
    for exe in [a.exe] + ([a.before] if a.before else []):
        if not os.access(exe, os.X_OK):
            print("bench_large_render.py: cannot run %s" % exe, file=sys.stderr)
            return 1
    work = a.work or tempfile.mkdtemp(prefix="continuum-large-")
    os.makedirs(work, exist_ok=True)
    data = os.path.join(work, "input-%s-%d.json" % (a.shape, a.points))
    if not os.path.exists(data):
        subprocess.run(["/usr/bin/python3", os.path.join(HERE, "make_big_fit_input.py"), data, str(a.points), a.shape],
                       check=True)
    builds = [("after", a.exe)] + ([("before", a.before)] if a.before else [])
    results = {(name, label): [] for name, _ in builds for label, _ in RUNS}
    for r in range(a.rounds):
        order = builds if r % 2 == 0 else list(reversed(builds))
        for label, args in RUNS:
            for name, exe in order:
                out = os.path.join(work, "%s-%s.png" % (name, re.sub(r"[^a-z]+", "-", label)))
                filled = [x.format(input=data, out=out) for x in args]
                results[(name, label)].append(run(exe, filled))
                s, c, m, f = results[(name, label)][-1]
                print("round %d %-7s %-24s %7.2f s (CPU %6.2f s) %8.0f MB %s" % (r + 1, name, label, s, c, m, f or ""),
                      file=sys.stderr)
    load = os.getloadavg()[0]

    def cell(name, label):
        runs = results[(name, label)]
        failures = [f for _, _, _, f in runs if f]
        s = statistics.median(x[0] for x in runs)
        c = statistics.median(x[1] for x in runs)
        m = statistics.median(x[2] for x in runs)
        lo, hi = min(x[0] for x in runs), max(x[0] for x in runs)
        return s, c, m, lo, hi, failures

    def text(s, c, m, lo, hi, failures):
        return "%.2f s (%.2f–%.2f)%s | %.2f s | %.0f MB" % (s, lo, hi, " (%s)" % ", ".join(failures) if failures else "",
                                                         c, m)

    print("%d-point %s fit input, %d rounds, medians (wall time min–max); load average %.2f at the end\n" %
          (a.points, a.shape, a.rounds, load))
    if a.before:
        print("| run | before: wall | before: CPU | before: max RSS | after: wall | after: CPU | after: max RSS "
              "| wall before / after | RSS before / after |")
        print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    else:
        print("| run | wall | CPU (user + system) | max RSS |")
        print("| --- | --- | --- | --- |")
    for label, _ in RUNS:
        after = cell("after", label)
        if a.before:
            before = cell("before", label)
            print("| %s | %s | %s | %.1f | %.1f |" % (label, text(*before), text(*after), before[0] / after[0],
                                                     before[2] / after[2]))
        else:
            print("| %s | %s |" % (label, text(*after)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
