#!/usr/bin/env python3
"""Runs a command several times; prints one JSON object with each run's wall time, CPU time
(user + system of the child, all threads: the change of RUSAGE_CHILDREN) and exit code, the peak
resident memory of the largest run (RUSAGE_CHILDREN's ru_maxrss), and the last stdout line of the
last run parsed as JSON when it is JSON (manimo build prints its summary there).

usage: time_command.py --repeat N -- COMMAND [ARGS...]
"""
import json
import resource
import subprocess
import sys
import time


def main():
    args = sys.argv[1:]
    if len(args) < 4 or args[0] != "--repeat" or args[2] != "--":
        print(__doc__.strip().splitlines()[-1], file=sys.stderr)
        return 2
    repeat, cmd = int(args[1]), args[3:]
    runs, last_out = [], ""
    for _ in range(repeat):
        r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
        w0 = time.perf_counter()
        p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        out, err = p.communicate()  # waits for (reaps) the child
        wall = time.perf_counter() - w0
        r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpu = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
        runs.append({"wall_s": wall, "cpu_s": cpu, "exit": p.returncode})
        last_out, last_err = out.decode(errors="replace"), err.decode(errors="replace")
    summary = None
    lines = [l for l in last_out.splitlines() if l.strip()]
    if lines:
        try:
            summary = json.loads(lines[-1])
        except ValueError:
            summary = None
    peak_mb = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024.0  # kB on Linux
    print(json.dumps({"command": cmd, "runs": runs, "peak_rss_mb": peak_mb, "summary": summary,
                      "stderr_tail": last_err.splitlines()[-3:]}))
    return 0 if all(r["exit"] == 0 for r in runs) else 1


if __name__ == "__main__":
    sys.exit(main())
