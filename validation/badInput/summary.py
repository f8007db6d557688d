#!/usr/bin/env python3
"""Count how the bad-input variants ended (variants.csv of badInput.py).

    summary.py variants.csv [--runtime S] [--results results.csv] [--readme README.md]
               [--png outcomes.png]

Prints one PASS/FAIL line per kind of wrong ending (each must be 0) and an
INFO line with the counts; --results writes results.csv (the counts with
their targets, then one row per variant without a target); --readme puts
the keyword x kind table between the markers of README.md. Exit status 1
when any count is not 0.
"""
import argparse
import collections
import csv
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "bin"))
import sgResults  # noqa: E402  (the validation kit: rows and verdict lines)

ABBREV = {"fatalNamed": "F", "accepted": "ok"}
KIND_ORDER = ["missing", "zero", "negative", "nan", "word", "large", "fraction",
              "missingFile", "emptyFile", "empty", "duplicate", "overlap10", "overlap2",
              "outsideMesh", "outsideDrop", "nanPosition"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("variants")
    ap.add_argument("--runtime", type=float, default=0)
    ap.add_argument("--results")
    ap.add_argument("--readme")
    ap.add_argument("--png", help="bar chart of the outcomes per file")
    a = ap.parse_args()

    rows = list(csv.DictReader(open(a.variants)))
    n = len(rows)
    out = collections.Counter(r["outcome"] for r in rows)
    wrongAcc = sum(1 for r in rows if r["outcome"] == "accepted" and r["expected"] != "accepted")
    wrongRej = sum(1 for r in rows if r["outcome"] == "fatalNamed" and r["expected"] != "fatalNamed")
    keywords = sorted(set((r["case"], r["setup"], r["file"], r["entry"]) for r in rows))

    checks = [
        ("crashes", out["crash"], "segmentation fault, floating point exception or abort"),
        ("hangs", out["hang"], "killed by the timeout"),
        ("nanOutputs", out["nanOutput"], "ran on with NaN or inf in the log or the fields"),
        ("unnamedErrors", out["fatalUnnamed"], "FatalError not naming keyword and file"),
        ("otherFailures", out["otherFailure"] + out["scriptError"], "non-zero exit without a FatalError, or a set-up error"),
        ("wronglyAccepted", wrongAcc, "ran on although the table says the value is invalid (silent default)"),
        ("wronglyRejected", wrongRej, "FatalError for a value the table says is valid"),
    ]
    # The rows and lines through the validation kit: the counts first, one
    # line per kind of wrong ending, a row per variant (outcome as its unit)
    res = sgResults.Results(a.results, runtime="%.0f")
    res.info("variantsTried", n, "%d variants of %d keywords: %d FatalError naming keyword and file, "
             "%d accepted as valid; %d s" % (n, len(keywords), out["fatalNamed"], out["accepted"], a.runtime),
             "the fuzz's size", unit="count", runtime=a.runtime)
    # the counts over all variants: the fuzz's wall time, as variantsTried
    res.row("keywordsCovered", len(keywords), "", "count", a.runtime)
    res.row("endedFatalNamed", out["fatalNamed"], "", "count", a.runtime)
    res.row("endedAcceptedValid", out["accepted"] - wrongAcc, "", "count", a.runtime)
    for name, v, what in checks:
        res.check(name, v, "==", 0, target=0, unit="count", runtime=a.runtime,
                  text="%d of %d variants %s (required 0)" % (v, n, what))
    for r in rows:
        if r["ok"] != "1":
            print("    not as expected: %s: %s (expected %s) %s" % (r["variant"], r["outcome"], r["expected"], r["detail"][:160]))
    for r in rows:
        res.row(r["variant"], r["ok"], "", r["outcome"], r["runtime_s"])
    status = res.status()

    if a.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        files = sorted(set(r["file"].split("/")[-1] for r in rows))
        ends = ["fatalNamed", "accepted"] + sorted(set(out) - {"fatalNamed", "accepted"})
        fig, ax = plt.subplots(figsize=(8, 4))
        left = [0] * len(files)
        for e in ends:
            v = [sum(1 for r in rows if r["file"].split("/")[-1] == f and r["outcome"] == e) for f in files]
            ax.barh(files, v, left=left, label={"fatalNamed": "FatalError naming keyword and file",
                                                "accepted": "accepted (valid value)"}.get(e, e))
            left = [l + x for l, x in zip(left, v)]
        ax.set_xlabel("variants")
        ax.set_title("Bad input: %d variants of %d keywords, %d not as expected"
                     % (n, len(keywords), sum(1 for r in rows if r["ok"] != "1")))
        ax.legend(loc="lower right")
        fig.tight_layout()
        fig.savefig(a.png, dpi=110)

    if a.readme:
        table = collections.OrderedDict()
        for r in rows:
            table.setdefault((r["case"], r["setup"], r["file"], r["entry"]), {})[r["kind"]] = r
        def cell(r):
            c = ABBREV.get(r["outcome"], r["outcome"])
            return c if r["ok"] == "1" else "**%s** (expected %s)" % (c, ABBREV.get(r["expected"], r["expected"]))

        lines = []
        # The keywords, then the positions file (other kinds) in its own table
        for positions in (False, True):
            group = [(k, v) for k, v in table.items() if (k[3] == "positions") == positions]
            kinds = [k for k in KIND_ORDER if any(k in v for _, v in group)]
            if not group:
                continue
            if lines:
                lines.append("")
            lines.append("| case | setup | file | keyword | " + " | ".join(kinds) + " |")
            lines.append("|---|---|---|---|" + "---|" * len(kinds))
            for (c, st, fl, e), v in group:
                lines.append("| %s | %s | %s | `%s` | %s |" % (
                    c, st, fl.split("/")[-1], e, " | ".join(cell(v[k]) if k in v else "" for k in kinds)))
        lines.append("")
        lines.append("F: FatalIOError/FatalError naming keyword and file; ok: accepted as valid (ran two steps, "
                     "no NaN); %d variants of %d keywords." % (n, len(keywords)))
        txt = open(a.readme).read()
        txt = re.sub(r"(<!-- outcomes -->\n).*?(<!-- /outcomes -->)",
                     lambda m: m.group(1) + "\n".join(lines) + "\n" + m.group(2), txt, flags=re.S)
        open(a.readme, "w").write(txt)
    return status


if __name__ == "__main__":
    sys.exit(main())
