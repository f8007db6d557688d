#!/usr/bin/env python3
"""Start sprayGranuleFoam in CASE and kill it (SIGKILL) while it writes a
time directory: as soon as a time directory has appeared that is not yet
complete (uniform/ present, uniform/writeComplete absent), once at least
MIN_COMPLETE complete time directories besides 0 exist.

    killDuringWrite.py CASE [--min-complete 2] [--timeout 300]

Prints key value lines: killedAt (the incomplete time), previous (the latest
complete time before it), filesInKilled (files the killed directory holds),
hadUniformTime (whether uniform/time was already written). Exit 0 when it
killed the solver during a write, 1 when the solver ended first.
"""
import argparse
import os
import signal
import subprocess
import sys
import time


def times(case):
    out = []
    for n in os.listdir(case):
        try:
            t = float(n)
        except ValueError:
            continue
        if os.path.isdir(os.path.join(case, n)) and t > 0:
            out.append((t, n))
    return sorted(out)


def complete(case, name):
    return os.path.isfile(os.path.join(case, name, "uniform", "writeComplete"))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case")
    ap.add_argument("--min-complete", type=int, default=2)
    ap.add_argument("--timeout", type=float, default=300)
    a = ap.parse_args()
    log = open(os.path.join(a.case, "log.killed"), "w")
    p = subprocess.Popen(["sprayGranuleFoam"], cwd=a.case, stdout=log,
                         stderr=subprocess.STDOUT)
    t0 = time.time()
    killed = None
    while p.poll() is None and time.time() - t0 < a.timeout:
        ts = times(a.case)
        done = [n for _, n in ts if complete(a.case, n)]
        if len(done) >= a.min_complete:
            for _, n in ts:
                if not complete(a.case, n) and \
                        os.path.isdir(os.path.join(a.case, n, "uniform")):
                    p.send_signal(signal.SIGKILL)
                    p.wait()
                    killed = n
                    break
        if killed:
            break
        time.sleep(0.001)
    if p.poll() is None:
        p.kill()
        p.wait()
    if not killed:
        print("killedAt none")
        return 1
    # The kill may have landed after the mark was written: check again
    ts = times(a.case)
    prev = [n for t, n in ts if complete(a.case, n) and t < float(killed)]
    files = []
    for root, _, fs in os.walk(os.path.join(a.case, killed)):
        files += [os.path.relpath(os.path.join(root, f),
                                  os.path.join(a.case, killed)) for f in fs]
    print("killedAt", killed)
    print("killedComplete", int(complete(a.case, killed)))
    print("previous", prev[-1] if prev else "none")
    print("filesInKilled", len(files))
    print("hadUniformTime", int("uniform/time" in files))
    print("returnCode", p.returncode)
    return 0


if __name__ == "__main__":
    sys.exit(main())
