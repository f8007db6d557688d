#!/usr/bin/env python3
"""Compare the written state of two runs at one time: the particles
(positions, velocities), their tangential contact histories (the collision
records) and the fluid (alpha.water, U).

    compareStates.py CASE_A CASE_B TIME [--d 20e-6]

Each CASE is a case folder; when it has processor* folders with TIME the
cloud is gathered from them (a decomposed run), else it is read from
CASE/TIME. Particles are matched by their identity (origProcId, origId),
contact records by (particle, other particle). Prints key value lines:

    nA nB              particle counts
    missing            particles of A not in B and of B not in A
    dx_over_d          max |x_A - x_B| / d
    dU_rel             max |U_A - U_B| / max |U_A|
    recordsA recordsB  number of pair records (contacts with a history)
    recordsMissing     pair records of A not in B and of B not in A
    xiMax              max |xi| of A
    dxi_rel            max |xi_A - xi_B| / max |xi_A| over common records
    recordFiles        collision record files present in A and B (of 7 each)
    dalpha             max |alpha_A - alpha_B| (serial cases only, else nan)
    dUfluid_rel        max |U_A - U_B| / max |U_A| of the fluid (serial only)
"""
import argparse
import glob
import math
import os
import re

RECORDS = ["collisionRecordsPairAccessed", "collisionRecordsPairOrigProcOfOther",
           "collisionRecordsPairOrigIdOfOther", "collisionRecordsPairData",
           "collisionRecordsWallAccessed", "collisionRecordsWallPRel",
           "collisionRecordsWallData"]

TOKEN = re.compile(r"\(|\)|\{|\}|[^\s(){}]+")


def _body(path):
    """The data of an ASCII OpenFOAM file after its FoamFile header."""
    txt = open(path).read()
    txt = re.sub(r"//[^\n]*", "", txt)
    txt = re.sub(r"/\*.*?\*/", "", txt, flags=re.S)
    i = txt.index("FoamFile")
    j = txt.index("}", i)
    return txt[j + 1:]


def _parse(tokens, k):
    """One item at tokens[k]: a number, a list 'N(...)' or '(...)', or a
    uniform list 'N{v}'. Returns (value, next index)."""
    t = tokens[k]
    if t == "(":
        out = []
        k += 1
        while tokens[k] != ")":
            v, k = _parse(tokens, k)
            out.append(v)
        return out, k + 1
    if k + 1 < len(tokens) and tokens[k + 1] in ("(", "{") \
            and re.fullmatch(r"\d+", t):
        n = int(t)
        if tokens[k + 1] == "{":
            v, k2 = _parse(tokens, k + 2)
            assert tokens[k2] == "}"
            return [v] * n, k2 + 1
        v, k2 = _parse(tokens, k + 1)
        assert len(v) == n, (n, len(v))
        return v, k2
    return float(t), k + 1


def read_list(path):
    tokens = TOKEN.findall(_body(path))
    v, _ = _parse(tokens, 0)
    return v


def read_positions(path):
    """positions: '(x y z) celli' per particle"""
    body = _body(path)
    return [[float(c) for c in m.group(1).split()]
            for m in re.finditer(r"\(([^()]*)\)\s+-?\d+", body)]


def read_cloud(root, time, cloud="kinematicCloud"):
    """{(origProc, origId): dict(x, U, rec)} of one case or processor folder;
    rec: {(otherProc, otherId): xi}. Also the set of record files present."""
    d = os.path.join(root, time, "lagrangian", cloud)
    out = {}
    if not os.path.isdir(d):
        return out, set()
    # decomposePar and reconstructPar write the barycentric coordinates
    # only: no positions to compare there
    fp = os.path.join(d, "positions")
    x = read_positions(fp) if os.path.isfile(fp) else None
    U = read_list(os.path.join(d, "U"))
    if x is None:
        x = [[float("nan")] * 3 for _ in U]
    proc = read_list(os.path.join(d, "origProcId"))
    ids = read_list(os.path.join(d, "origId"))
    present = set(r for r in RECORDS if os.path.isfile(os.path.join(d, r)))
    recs = [[] for _ in x]
    if {"collisionRecordsPairOrigProcOfOther", "collisionRecordsPairOrigIdOfOther",
            "collisionRecordsPairData"} <= present:
        op = read_list(os.path.join(d, "collisionRecordsPairOrigProcOfOther"))
        oi = read_list(os.path.join(d, "collisionRecordsPairOrigIdOfOther"))
        xi = read_list(os.path.join(d, "collisionRecordsPairData"))
        for n in range(len(x)):
            recs[n] = list(zip(op[n], oi[n], xi[n]))
    for n in range(len(x)):
        out[(int(proc[n]), int(ids[n]))] = dict(
            x=x[n], U=U[n],
            rec={(int(a), int(b)): c for a, b, c in recs[n]})
    return out, present


def gather(case, time):
    procs = sorted(glob.glob(os.path.join(case, "processor[0-9]*")))
    procs = [p for p in procs if os.path.isdir(os.path.join(p, time))]
    roots = procs if procs else [case]
    allp, present = {}, None
    for r in roots:
        c, pr = read_cloud(r, time)
        allp.update(c)
        present = pr if present is None else (present & pr)
    return allp, present or set(), bool(procs)


def mag(v):
    return math.sqrt(sum(c * c for c in v))


def sub(a, b):
    return [p - q for p, q in zip(a, b)]


def fluid(case, time, name):
    import sys
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                    "..", "..", "bin"))
    import foamField
    f = foamField.read_internal(os.path.join(case, time, name))
    return f


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("a")
    ap.add_argument("b")
    ap.add_argument("time")
    ap.add_argument("--d", type=float, default=20e-6)
    ap.add_argument("--timeB", default=None, help="time name in B, if other")
    ap.add_argument("--match", default=None, metavar="TIME0",
                    help="identify the particles of B with those of A by the"
                    " nearest position at TIME0 (runs injected separately,"
                    " e.g. serial and parallel, number them differently)")
    a = ap.parse_args()
    A, presA, parA = gather(a.a, a.time)
    B, presB, parB = gather(a.b, a.timeB or a.time)
    if a.match:
        A0 = gather(a.a, a.match)[0]
        B0 = gather(a.b, a.match)[0]
        keys = list(A0)
        mp = {}
        for kb, vb in B0.items():
            mp[kb] = min(keys, key=lambda k: sum((p - q)**2 for p, q in
                                                 zip(A0[k]["x"], vb["x"])))
        B = {mp.get(k, k): dict(x=v["x"], U=v["U"],
                                rec={mp.get(o, o): xi for o, xi in v["rec"].items()})
             for k, v in B.items()}
    common = set(A) & set(B)
    print("nA", len(A))
    print("nB", len(B))
    print("missing", len(set(A) ^ set(B)))
    dx = max((mag(sub(A[k]["x"], B[k]["x"])) for k in common), default=float("nan"))
    print("dx_over_d", dx / a.d)
    uMax = max((mag(A[k]["U"]) for k in A), default=0) or 1
    dU = max((mag(sub(A[k]["U"], B[k]["U"])) for k in common), default=float("nan"))
    print("dU_rel", dU / uMax)
    rA = {(k, o): xi for k in A for o, xi in A[k]["rec"].items()}
    rB = {(k, o): xi for k in B for o, xi in B[k]["rec"].items()}
    print("recordsA", len(rA))
    print("recordsB", len(rB))
    print("recordsMissing", len(set(rA) ^ set(rB)))
    xiMax = max((mag(v) for v in rA.values()), default=0)
    print("xiMax", xiMax)
    cr = set(rA) & set(rB)
    dxi = max((mag(sub(rA[k], rB[k])) for k in cr), default=float("nan"))
    print("dxi_rel", dxi / xiMax if xiMax > 0 else float("nan"))
    print("recordFilesA", len(presA))
    print("recordFilesB", len(presB))
    if not parA and not parB:
        try:
            fa = fluid(a.a, a.time, "alpha.water")
            fb = fluid(a.b, a.timeB or a.time, "alpha.water")
            print("dalpha", max(abs(p - q) for p, q in zip(fa, fb)))
            ua = fluid(a.a, a.time, "U")
            ub = fluid(a.b, a.timeB or a.time, "U")
            um = max(mag(v) for v in ua) or 1
            print("dUfluid_rel", max(mag(sub(p, q)) for p, q in zip(ua, ub)) / um)
        except (OSError, ValueError, TypeError):
            print("dalpha nan")
            print("dUfluid_rel nan")
    else:
        print("dalpha nan")
        print("dUfluid_rel nan")


if __name__ == "__main__":
    main()
