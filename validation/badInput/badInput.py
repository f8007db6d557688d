#!/usr/bin/env python3
"""Bad-input fuzz of the keywords the project's code reads (keywords.csv).

For every keyword the table lists, each variant kind (missing, zero,
negative, nan, a word instead of a number, 1e300; for the positions file:
empty, overlapping, outside the mesh or the drop, ...) is written into a
copy of a shrunk base case, which then runs its first two time steps under
`timeout`. A variant ends as one of

    fatalNamed    FOAM FATAL (IO) ERROR naming the keyword and the file
    fatalUnnamed  FOAM FATAL ERROR that does not name both (a hole)
    accepted      ran to the end, no NaN/inf in the log or the written fields
    nanOutput     ran, but NaN or inf in the log or the written fields
    crash         signal (segmentation fault, floating point exception, abort)
    hang          killed by the timeout
    otherFailure  non-zero exit without a FOAM FATAL ERROR

and is as expected when a kind the table lists as valid ends 'accepted' and
every other kind ends 'fatalNamed'.

Usage:
    badInput.py --granule CASE --drop CASE --out DIR [--quick] [--jobs 2]
                [--timeout 120] [--only SUBSTRING] [--solver EXE] [--keep]

Writes DIR/variants.csv (one row per variant), DIR/logs/<variant>.log and
prints one line per variant plus a summary; exit status 1 when a variant
ended otherwise than expected.
"""
import argparse
import concurrent.futures
import csv
import os
import re
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))

KINDS = {
    "scalar": ["missing", "zero", "negative", "nan", "word", "large"],
    "label": ["missing", "zero", "negative", "nan", "word", "large", "fraction"],
    "bool": ["missing", "zero", "negative", "nan", "word", "large"],
    "word": ["missing", "zero", "negative", "nan", "word", "large"],
    "dict": ["missing", "word"],
    "positions": ["missingFile", "emptyFile", "empty", "duplicate", "overlap10",
                  "overlap2", "outsideMesh", "outsideDrop", "nanPosition"],
}

NOT_A_NUMBER = {"scalar": "notANumber", "label": "notANumber",
                "bool": "notABool", "word": "notAModel", "dict": "notADict"}


def foam_dict(case, rel, *args):
    """foamDictionary on CASE/REL; raises on failure"""
    r = subprocess.run(["foamDictionary"] + list(args) + [os.path.join(case, rel)],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if r.returncode != 0:
        raise RuntimeError("foamDictionary %s %s: %s" % (" ".join(args), rel, r.stdout[-500:]))
    return r.stdout


def get_value(case, rel, entry):
    return foam_dict(case, rel, "-entry", entry, "-value").strip()


# --- setups: how the base case is changed before the keyword is fuzzed ---

KCP = "constant/kinematicCloudProperties"
CONTACT = ["E", "nu", "gamma", "kappa", "mu", "omegaWet", "omegaDry"]


def contact_dict(case, prefix):
    """'{ E ..; nu ..; }' with the values of the contact coefficients at PREFIX"""
    return "{ " + " ".join("%s %s;" % (k, get_value(case, KCP, prefix + "." + k))
                           for k in CONTACT) + " }"


def setup_pair(case):
    foam_dict(case, KCP, "-entry", "subModels.collisionModel", "-set", "pairCollision")


def setup_pair_wall(case):
    setup_pair(case)
    pc = "subModels.pairCollisionCoeffs"
    coeffs = contact_dict(case, pc + ".granularContactCoeffs")
    foam_dict(case, KCP, "-entry", pc + ".wallModel", "-set", "granularWall")
    foam_dict(case, KCP, "-entry", pc + ".granularWallCoeffs", "-set", coeffs)


def setup_engine_walls(case):
    gc = "subModels.granularCollisionCoeffs"
    coeffs = contact_dict(case, gc)
    foam_dict(case, KCP, "-entry", gc + ".walls", "-set", "planes")
    foam_dict(case, KCP, "-entry", gc + ".wallCoeffs", "-set", coeffs)
    # walls take momentum: the tutorial's hold of the rigid motion excludes them
    foam_dict(case, KCP, "-entry", gc + ".rigidMotion", "-set", "free")


def setup_rolling(case):
    """The engine's rolling resistance on (a model extension)"""
    gc = "subModels.granularCollisionCoeffs"
    foam_dict(case, KCP, "-entry", gc + ".rollingResistance", "-set", "cohesion")
    foam_dict(case, KCP, "-entry", gc + ".rollingFriction", "-set", "0.1")


def setup_surface_temperature(case):
    ev = "constant/evaporationProperties"
    foam_dict(case, ev, "-entry", "diffusionControlledCoeffs.cSurface", "-remove")
    foam_dict(case, ev, "-entry", "diffusionControlledCoeffs.surfaceTemperature", "-set", "330")


def setup_stability(case):
    """An empty stabilityChecks dictionary (its entries are optional)"""
    foam_dict(case, "system/controlDict", "-entry", "stabilityChecks", "-set", "{}")


SETUPS = {
    "base": lambda case: None,
    "stability": setup_stability,
    "pair": setup_pair,
    "pairWall": setup_pair_wall,
    "engineWalls": setup_engine_walls,
    "rolling": setup_rolling,
    "surfaceTemperature": setup_surface_temperature,
}


# --- the fuzzed values ---

def fuzz_value(case, row, kind):
    """The value written for KIND (None: remove the entry)"""
    t = row["type"]
    if kind == "missing":
        return None
    if kind == "word":
        return NOT_A_NUMBER[t]
    if kind == "nan":
        return "nan"
    if kind == "large":
        return "1e300"
    if kind == "zero":
        return "0"
    if kind == "fraction":
        return "2.5"   # a whole number is required
    if kind == "negative":
        if t == "scalar":
            try:
                v = float(get_value(case, row["file"], row["entry"]))
                return repr(-abs(v)) if v != 0 else "-1"
            except (RuntimeError, ValueError):
                return "-1"
        return "-1"
    raise ValueError(kind)


def read_positions(path):
    txt = open(path).read()
    body = txt[txt.index("(", txt.index("}")) + 1:txt.rindex(")")]
    return [tuple(float(c) for c in v.split()) for v in re.findall(r"\(([^()]*)\)", body)]


def write_positions(path, pts, raw=None):
    with open(path, "w") as f:
        f.write("FoamFile\n{\n    version 2.0;\n    format ascii;\n    class vectorField;\n"
                "    location \"constant\";\n    object kinematicCloudPositions;\n}\n\n")
        if raw is not None:
            f.write(raw)
            return
        f.write("%d\n(\n" % len(pts))
        for p in pts:
            f.write("(%.12g %.12g %.12g)\n" % p)
        f.write(")\n")


def fuzz_positions(case, kind):
    path = os.path.join(case, "constant", "kinematicCloudPositions")
    pts = read_positions(path)
    d = float(get_value(case, KCP, "subModels.injectionModels.drop.sizeDistribution"
                        ".fixedValueDistribution.value"))
    centre = tuple(float(c) for c in get_value(case, "system/setAlphaFieldDict", "origin")
                   .strip("()").split())
    if kind == "missingFile":
        os.remove(path)
    elif kind == "emptyFile":
        open(path, "w").close()
    elif kind == "empty":
        write_positions(path, [], raw="0\n(\n)\n")
    elif kind == "duplicate":
        write_positions(path, pts + [pts[len(pts) // 2]])
    elif kind == "overlap10":
        p = pts[0]
        write_positions(path, pts + [(p[0] + 0.9 * d, p[1], p[2])])
    elif kind == "overlap2":
        # Two particles alone at the centre, 2 % overlap: a compressed start
        write_positions(path, [centre, (centre[0] + 0.98 * d, centre[1], centre[2])])
    elif kind == "outsideMesh":
        write_positions(path, pts + [(1.0, 1.0, 1.0)])
    elif kind == "outsideDrop":
        write_positions(path, pts + [(0.5 * d, 0.5 * d, 0.5 * d)])   # the box corner: gas
    elif kind == "nanPosition":
        write_positions(path, pts, raw="%d\n(\n%s(nan 0 0)\n)\n" % (
            len(pts) + 1, "".join("(%.12g %.12g %.12g)\n" % p for p in pts)))
    else:
        raise ValueError(kind)


def make_variant(base, case, row, kind):
    shutil.copytree(base, case, symlinks=True)
    SETUPS[row["setup"]](case)
    if row["type"] == "positions":
        fuzz_positions(case, kind)
        return "<" + kind + ">"
    v = fuzz_value(case, row, kind)
    if v is None:
        # Missing: a tutorial without the (optional) entry is already that
        try:
            foam_dict(case, row["file"], "-entry", row["entry"], "-remove")
        except RuntimeError:
            pass
        return "<removed>"
    foam_dict(case, row["file"], "-entry", row["entry"], "-set", v)
    return v


# --- running and classifying ---

# Signal handlers' stack traces (OpenFOAM prints "trapFpe: Floating point
# exception trapping enabled" at every start: not a crash)
CRASH = re.compile(r"Segmentation fault|sigSegv::sigHandler|sigFpe::sigHandler|"
                   r"sigAbrt|core dumped|terminate called|Foam::error::printStack")
NANRE = re.compile(r"(?<![A-Za-z0-9_])(nan|-?inf)(?![A-Za-z0-9_])", re.IGNORECASE)


def keyword_of(row):
    if row["type"] == "positions":
        return "kinematicCloudPositions"
    return row["entry"].split(".")[-1]


def names(text, word):
    return re.search(r"(?<![A-Za-z0-9_])" + re.escape(word) + r"(?![A-Za-z0-9_])", text) is not None


def nan_in_output(case, log):
    # The log after the start (fuzzed entries echo 'nan' when read)
    start = log.find("Starting time loop")
    if start >= 0 and NANRE.search(log[start:]):
        return "log"
    for t in os.listdir(case):
        try:
            if float(t) <= 0:
                continue
        except ValueError:
            if t != "postProcessing":
                continue
        for root, _, files in os.walk(os.path.join(case, t)):
            for f in files:
                with open(os.path.join(root, f), errors="replace") as fh:
                    if NANRE.search(fh.read()):
                        return os.path.relpath(os.path.join(root, f), case)
    return None


def classify(case, rc, log, row):
    kw = keyword_of(row)
    fname = os.path.basename(row["file"])
    if rc == 124:
        return "hang", "timeout"
    if CRASH.search(log) or rc < 0 or rc >= 128:
        m = CRASH.search(log)
        return "crash", (m.group(0) if m else "rc %d" % rc)
    i = log.find("FOAM FATAL")
    if i >= 0:
        block = log[i:]
        first = " ".join(block.split("\n", 8)[1:8]).strip()[:300]
        if names(block, kw) and fname in block:
            return "fatalNamed", first
        return "fatalUnnamed", first
    if rc != 0:
        return "otherFailure", "rc %d" % rc
    where = nan_in_output(case, log)
    if where:
        return "nanOutput", where
    if "\nEnd" not in log:
        return "otherFailure", "no End"
    return "accepted", ""


def run_variant(args, row, kind):
    base = args.granule if row["case"] == "granule" else args.drop
    name = "%s_%s_%s_%s" % (row["case"], row["setup"],
                            row["entry"].replace(".", "-"), kind)
    case = os.path.join(args.out, "cases", name)
    shutil.rmtree(case, ignore_errors=True)
    value = make_variant(base, case, row, kind)
    t0 = time.time()
    with open(os.path.join(case, "log.sprayGranuleFoam"), "w") as lf:
        p = subprocess.run(["timeout", str(args.timeout), "nice", "-n", "10", args.solver],
                           cwd=case, stdout=lf, stderr=subprocess.STDOUT)
    runtime = time.time() - t0
    log = open(os.path.join(case, "log.sprayGranuleFoam"), errors="replace").read()
    outcome, detail = classify(case, p.returncode, log, row)
    expected = "accepted" if kind in row["valid"].split() else "fatalNamed"
    shutil.copy(os.path.join(case, "log.sprayGranuleFoam"),
                os.path.join(args.out, "logs", name + ".log"))
    if outcome == expected and not args.keep:
        shutil.rmtree(case, ignore_errors=True)
    return dict(variant=name, case=row["case"], setup=row["setup"], file=row["file"],
                entry=row["entry"], kind=kind, value=value, expected=expected,
                outcome=outcome, ok=int(outcome == expected), rc=p.returncode,
                runtime_s="%.2f" % runtime, detail=detail.replace("\n", " "))


def load_table(path):
    with open(path) as f:
        lines = [l for l in f if not l.startswith("#")]
    return list(csv.DictReader(lines))


def variants(table, quick):
    """(row, kind) pairs; quick: one kind per keyword, rotating through the
    kinds so that every kind is tried on some keywords"""
    out = []
    for i, row in enumerate(table):
        kinds = KINDS[row["type"]]
        if quick:
            if row["type"] == "positions":
                kinds = ["empty", "duplicate", "outsideMesh", "outsideDrop", "overlap2"]
            else:
                kinds = [kinds[i % len(kinds)]]
        out += [(row, k) for k in kinds]
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--granule", required=True)
    ap.add_argument("--drop", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--table", default=os.path.join(HERE, "keywords.csv"))
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout", type=int, default=120)
    ap.add_argument("--only", default="")
    ap.add_argument("--keep", action="store_true", help="keep every variant's case")
    ap.add_argument("--solver", default="sprayGranuleFoam",
                    help="the solver to run (e.g. an older build, to see what a fix changed)")
    args = ap.parse_args()

    os.makedirs(os.path.join(args.out, "logs"), exist_ok=True)
    os.makedirs(os.path.join(args.out, "cases"), exist_ok=True)
    todo = [(r, k) for r, k in variants(load_table(args.table), args.quick)
            if args.only in "%s %s %s" % (r["case"], r["entry"], k)]
    print("badInput: %d variants, %d at a time, timeout %d s each"
          % (len(todo), args.jobs, args.timeout), flush=True)

    results = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as ex:
        futs = [ex.submit(run_variant, args, r, k) for r, k in todo]
        for f in concurrent.futures.as_completed(futs):
            try:
                res = f.result()
            except Exception as e:   # a broken set-up is a failed variant
                res = dict(variant="?", case="", setup="", file="", entry=str(e)[:200], kind="",
                           value="", expected="", outcome="scriptError", ok=0, rc="",
                           runtime_s="0", detail=str(e)[:300])
            results.append(res)
            print("%-4s %-100s %-12s (expected %s) %s s %s" % (
                "ok" if res["ok"] else "MISS", res["variant"], res["outcome"], res["expected"],
                res["runtime_s"], res["detail"][:120] if not res["ok"] else ""), flush=True)

    results.sort(key=lambda r: r["variant"])
    with open(os.path.join(args.out, "variants.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(results[0].keys()))
        w.writeheader()
        w.writerows(results)
    n = len(results)
    bad = [r for r in results if not r["ok"]]
    print("badInput: %d variants, %d as expected, %d not" % (n, n - len(bad), len(bad)))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
