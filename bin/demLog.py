#!/usr/bin/env python3
"""Read the per-step lines of granularCollisionDriver (applications/
utilities/granularCollisionDriver) into dictionaries (no OpenFOAM needed).

A line reads 'DEM t <t> parcels <n> KE <J> contacts <n> xMean <x> <y> <z>
evolve <s> evolveCpu <s> cpuSum <s> mass <kg>': every word is a key, the
numbers after it its value (a list when there are several, as for xMean).
Counts (parcels, contacts) are ints.

    python3 bin/demLog.py run/np2/log.run     # prints t KE contacts
"""
import sys

INTS = ("parcels", "contacts")


def parse_line(line):
    """The dictionary of one 'DEM t ...' line, or None for any other line."""
    w = line.split()
    if len(w) < 3 or w[0] != "DEM" or w[1] != "t":
        return None
    row, key, vals = {}, None, []

    def close():
        if key is not None:
            v = vals[0] if len(vals) == 1 else list(vals)
            row[key] = int(v) if key in INTS else v

    for tok in w[1:]:
        try:
            vals.append(float(tok))
        except ValueError:
            close()
            key, vals = tok, []
    close()
    return row


def read(path, need=()):
    """The 'DEM t ...' lines of a log, in order; need: only the lines that
    have all these keys (a driver that prints fewer is not counted)."""
    rows = []
    for line in open(path, errors="replace"):
        r = parse_line(line)
        if r is not None and all(k in r for k in need):
            rows.append(r)
    return rows


if __name__ == "__main__":
    for r in read(sys.argv[1]):
        print(r["t"], r["KE"], r["contacts"])
