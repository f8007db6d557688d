#!/usr/bin/env python3
"""The validation kit's result rows: every check of every validation folder
prints its verdict line and appends its row here, from Python or, through
bin/caseTools.sh (sgCheck, sgVerdict, sgInfo, sgRow), from bash.

results.csv: quantity,value,target,unit,runtime_s (bin/validationTable shows
the rows that have a target). The lines, one per row that has a verdict:
    PASS <name>: <text>              a target met
    FAIL <name>: <text>              a target missed
    INFO <name>: <text> (<reason>)   no target: a known, accepted limitation
./Alltest counts the lines that start with PASS and FAIL; validationTable
takes each quantity's verdict from the PASS/FAIL line of the same name in
log.Allrun. A row without a verdict (row()) is a figure reported alongside.

Python:
    sys.path.insert(0, os.path.join(os.environ["SPRAYGRANULE_DIR"], "bin"))
    import sgResults
    res = sgResults.Results("results.csv")       # None: lines only, no file
    res.check("d2LawError", err, "<", 0.05, what="relative error at half volume")
    res.verdict("monotonic", ok, "e falls with the impact speed", value=int(ok))
    res.info("drift", v, "%.3g m/s" % v, "the stock path's known start-up difference")
    res.row("runtime", 12.5, unit="s")
    sys.exit(res.status())
Numbers are written with the object's formats (value, target, runtime:
printf specs), strings as they are: a script keeps the digits it always wrote.

Command line (what the bash functions call; options before the arguments):
    sgResults.py check   [-csv F] [-target T] [-unit U] [-runtime R] NAME VALUE OP LIMIT [WHAT]
    sgResults.py verdict [-csv F] [-value V] [-target T] [-unit U] [-runtime R] NAME OK TEXT
    sgResults.py info    [-csv F] [-unit U] [-runtime R] NAME VALUE TEXT [REASON]
    sgResults.py row     [-csv F] NAME VALUE [TARGET [UNIT [RUNTIME]]]
    sgResults.py runtime FILE SECONDS     every row's runtime_s set to SECONDS
-csv defaults to $SG_RESULTS (no row when empty), -runtime to $SG_RUNTIME.
check and verdict exit 1 on FAIL. check's row target is OP LIMIT without a
space ('<0.021') unless -target says otherwise.
"""
import csv
import math
import os
import sys

HEADER = ["quantity", "value", "target", "unit", "runtime_s"]

OPS = {
    "<": lambda v, l: v < l,
    "<=": lambda v, l: v <= l,
    ">": lambda v, l: v > l,
    ">=": lambda v, l: v >= l,
    "==": lambda v, l: v == l,
}


def number(x):
    """x as a float (a string as printed by a script), NaN if it is none"""
    try:
        return float(x)
    except (TypeError, ValueError):
        return float("nan")


def passes(value, op, limit):
    """value op limit; NaN (or no number) never passes"""
    v, l = number(value), number(limit)
    return not (math.isnan(v) or math.isnan(l)) and OPS[op](v, l)


def cell(x, spec):
    """One CSV cell: strings as given, numbers by the printf spec"""
    if x is None:
        return ""
    if isinstance(x, str):
        return x
    if isinstance(x, bool):
        return "1" if x else "0"
    if isinstance(x, int):
        return "%d" % x
    return spec % x


def show(x, spec="%.4g"):
    """A value in a line: strings as given"""
    return x if isinstance(x, str) else cell(x, spec)


class Results:
    """Rows of one results.csv (appended as they come, so that a run that
    stops half-way keeps what it measured) and the verdict lines."""

    def __init__(self, path=None, append=False, value="%.6g", target="%g",
                 runtime="%.1f", columns=(), runtime_s=None):
        self.path = path
        self.fmt = {"value": value, "target": target, "runtime": runtime}
        self.columns = list(columns)
        self.runtime = runtime_s
        self.failed = 0
        self.rows = []
        if path and not (append and os.path.isfile(path)
                         and os.path.getsize(path) > 0):
            with open(path, "w", newline="") as f:
                csv.writer(f, lineterminator="\n").writerow(HEADER + self.columns)

    def row(self, quantity, value, target=None, unit="-", runtime=None,
            **extra):
        """A row of results.csv; extra: the object's further columns"""
        r = [quantity, cell(value, self.fmt["value"]),
             cell(target, self.fmt["target"]), unit,
             cell(self.runtime if runtime is None else runtime,
                  self.fmt["runtime"])]
        r += [cell(extra.get(c), self.fmt["value"]) for c in self.columns]
        self.rows.append(r)
        if self.path:
            with open(self.path, "a", newline="") as f:
                csv.writer(f, lineterminator="\n").writerow(r)

    def verdict(self, name, ok, text, value=None, target=None, unit="-",
                runtime=None, **extra):
        """PASS/FAIL line 'name: text'; its row when a value is given"""
        print("%s %s: %s" % ("PASS" if ok else "FAIL", name, text), flush=True)
        self.failed += 0 if ok else 1
        if value is not None:
            self.row(name, value, target, unit, runtime, **extra)
        return ok

    def check(self, name, value, op, limit, what="", unit="-", target=None,
              runtime=None, text=None, **extra):
        """value op limit (NaN fails). The line, unless text is given:
        '<value> <what> (<op> <limit>)', '(required <op> <limit>)' on a miss;
        the row's target, unless given: '<op> <limit>'"""
        ok = passes(value, op, limit)
        if text is None:
            text = "%s%s (%s%s %s)" % (show(value), " " + what if what else "",
                                      "" if ok else "required ", op,
                                      show(limit, "%g"))
        if target is None:
            target = "%s %s" % (op, show(limit, self.fmt["target"]))
        return self.verdict(name, ok, text, value, target, unit, runtime,
                            **extra)

    def info(self, name, value, text, reason="", unit="-", runtime=None,
             row=True, **extra):
        """INFO line 'name: text (reason)' and a row without a target"""
        print("INFO %s: %s%s" % (name, text, " (%s)" % reason if reason else ""),
              flush=True)
        if row:
            self.row(name, value, None, unit, runtime, **extra)

    def status(self):
        """The exit code: 1 when a target was missed"""
        return 1 if self.failed else 0


def set_runtime(path, seconds):
    """Every row's runtime_s (an Allrun that times its whole Alltest)"""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    i = rows[0].index("runtime_s")
    for r in rows[1:]:
        r[i] = seconds
    with open(path, "w", newline="") as f:
        csv.writer(f, lineterminator="\n").writerows(rows)


def _cli(argv):
    """The bash functions' entry (bin/caseTools.sh)"""
    cmd, args = argv[0], argv[1:]
    if cmd == "runtime":
        set_runtime(args[0], args[1])
        return 0
    opt = {"csv": os.environ.get("SG_RESULTS", ""),
           "runtime": os.environ.get("SG_RUNTIME", "")}
    # Options first, by hand: a negative LIMIT is no option
    while args and args[0] in ("-csv", "-target", "-unit", "-runtime", "-value"):
        opt[args[0][1:]] = args[1]
        args = args[2:]
    res = Results(opt["csv"] or None, append=True)
    unit, rt = opt.get("unit", "-"), opt["runtime"]
    if cmd == "check":
        name, value, op, limit = args[:4]
        what = " ".join(args[4:])
        ok = res.check(name, value, op, limit, what, unit,
                       opt.get("target", op + limit), rt)
        return 0 if ok else 1
    if cmd == "verdict":
        name, ok, text = args[0], args[1] in ("1", "true", "yes"), " ".join(args[2:])
        res.verdict(name, ok, text, opt.get("value", "1" if ok else "0"),
                    opt.get("target", ">0.5"), opt.get("unit", "pass"), rt)
        return 0 if ok else 1
    if cmd == "info":
        name, value, text = args[:3]
        res.info(name, value, text, " ".join(args[3:]), unit, rt)
        return 0
    if cmd == "row":
        name, value = args[:2]
        more = args[2:] + [None] * 3
        res.row(name, value, more[0] or "", more[1] or unit, more[2] or rt)
        return 0
    sys.exit("sgResults.py: unknown command '%s' (check, verdict, info, row, runtime)" % cmd)


if __name__ == "__main__":
    sys.exit(_cli(sys.argv[1:]))
