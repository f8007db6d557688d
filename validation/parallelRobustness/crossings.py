#!/usr/bin/env python3
"""Processor crossings of the parcels of a decomposed case.

    crossings.py CASEDIR   prints: writes, parcels, crossings, parcelsThatCrossed, nMin, nMax
                           and writes CASEDIR/crossings.csv (time, cumulative crossings)

A parcel is identified by (origProcId, origId); at every written time the
processor that holds it is compared with the one at the previous write.
Crossings between two writes that return to the same processor are not
seen: the count is a lower bound.
"""
import glob
import re
import os
import sys


def values(path):
    """Labels of a lagrangian field: 'N ( ... )' or the uniform 'N{v}'."""
    txt = open(path).read()
    i = txt.index("}") + 1 if "FoamFile" in txt else 0
    rest = txt[i:]
    m = re.search(r"(\d+)\s*\{\s*(-?\d+)\s*\}", rest)
    p = rest.find("(")
    if m and (p < 0 or m.start() < p):
        return [int(m.group(2))] * int(m.group(1))
    body = rest[p + 1: rest.rindex(")")]
    return [int(v) for v in body.split()]


def count_of(path):
    """Number of entries of a lagrangian field (also the empty '0()' form)."""
    txt = open(path).read()
    i = txt.index("}") + 1 if "FoamFile" in txt else 0
    m = re.match(r"\s*(\d+)", re.sub(r"//[^\n]*", "", txt[i:]))
    return int(m.group(1)) if m else 0


def main(case):
    procs = sorted(glob.glob(os.path.join(case, "processor[0-9]*")), key=lambda p: int(p.split("processor")[-1]))
    times = set()
    for p in procs:
        for t in os.listdir(p):
            try:
                if float(t) > 0:
                    times.add(t)
            except ValueError:
                pass
    times = sorted(times, key=float)
    prev = {}
    crossings = 0
    crossed = set()
    counts = []
    series = []
    for t in times:
        where = {}
        for p in procs:
            d = os.path.join(p, t, "lagrangian", "kinematicCloud")
            if not os.path.isfile(os.path.join(d, "origId")):
                continue
            if count_of(os.path.join(d, "origId")) == 0:
                continue
            ids = zip(values(os.path.join(d, "origProcId")), values(os.path.join(d, "origId")))
            rank = int(p.split("processor")[-1])
            for k in ids:
                where[k] = rank
        counts.append(len(where))
        for k, r in where.items():
            if k in prev and prev[k] != r:
                crossings += 1
                crossed.add(k)
        prev = where
        series.append((float(t), crossings))
    with open(os.path.join(case, "crossings.csv"), "w") as f:
        f.write("t,crossings\n")
        for t, n in series:
            f.write("%g,%d\n" % (t, n))
    print("writes", len(times))
    print("parcels", counts[-1] if counts else 0)
    print("crossings", crossings)
    print("parcelsThatCrossed", len(crossed))
    print("nMin", min(counts) if counts else 0)
    print("nMax", max(counts) if counts else 0)


if __name__ == "__main__":
    main(sys.argv[1])
