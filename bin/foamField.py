#!/usr/bin/env python3
"""Read the internalField of an ASCII OpenFOAM field file (scalar or vector)."""
import re


def read_internal(path):
    with open(path) as f:
        txt = f.read()
    i = txt.index("internalField")
    rest = txt[i + len("internalField"):]
    m = re.match(r"\s*uniform\s+([^;]+);", rest)
    if m:
        v = m.group(1).strip()
        if v.startswith("("):
            return ("uniform", [float(x) for x in v.strip("()").split()])
        return ("uniform", float(v))
    m = re.match(r"\s*nonuniform\s+List<(\w+)>\s*(\d+)\s*\(", rest)
    if not m:
        raise ValueError("cannot parse internalField of " + path)
    kind, n = m.group(1), int(m.group(2))
    body = rest[m.end():]
    if kind == "scalar":
        vals = body.split(None, n)[:n]
        return [float(v) for v in vals]
    out = []
    for vm in re.finditer(r"\(([^()]*)\)", body):
        out.append([float(x) for x in vm.group(1).split()])
        if len(out) == n:
            break
    return out
