#!/usr/bin/env python3
"""Lists the functions of the source folders longer than a limit (default 120 lines).

    scripts/long_functions.py [--limit N] [folder ...]

A function is a brace block whose opening line (or the lines just before it) has a parameter list,
at namespace or class scope; lambdas and blocks inside functions count towards their function.
Comments and string literals are skipped when counting braces. Exit status 1 when any is longer.
"""
import os
import re
import sys

FOLDERS = ["core", "aero", "control", "hydro", "structure", "mooring", "coupling", "analysis", "io", "apps", "post"]


def strip(line, in_comment):
    """The code of a line without comments, string and char literals; and whether a /* */ goes on."""
    out, i = [], 0
    while i < len(line):
        if in_comment:
            j = line.find("*/", i)
            if j < 0:
                return "".join(out), True
            i, in_comment = j + 2, False
        elif line.startswith("//", i):
            break
        elif line.startswith("/*", i):
            in_comment, i = True, i + 2
        elif line[i] in "\"'":
            q, i = line[i], i + 1
            while i < len(line) and line[i] != q:
                i += 2 if line[i] == "\\" else 1
            i += 1
        else:
            out.append(line[i])
            i += 1
    return "".join(out), in_comment


def functions(path):
    with open(path, errors="replace") as f:
        lines = f.read().split("\n")
    scopes = []  # per open brace: (kind, start line, header)
    in_comment = False
    header = ""
    found = []
    for n, raw in enumerate(lines, start=1):
        code, in_comment = strip(raw, in_comment)
        for ch in code:
            if ch == "{":
                inside_function = any(k == "function" for k, _, _ in scopes)
                h = header.strip()
                if inside_function:
                    kind = "block"
                elif re.search(r"\b(namespace|class|struct|union|enum)\b[^(]*$", h) or h.endswith("="):
                    kind = "scope"
                elif "(" in h:
                    kind = "function"
                else:
                    kind = "scope"
                scopes.append((kind, n, h[-90:]))
                header = ""
            elif ch == "}":
                if scopes:
                    kind, start, h = scopes.pop()
                    if kind == "function":
                        found.append((n - start + 1, start, h))
                header = ""
            elif ch == ";":
                header = ""
            else:
                header += ch
        header += " "
    return found


def main():
    args = sys.argv[1:]
    limit = 120
    if "--limit" in args:
        i = args.index("--limit")
        limit = int(args[i + 1])
        del args[i : i + 2]
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    folders = args or FOLDERS
    long = []
    for d in folders:
        base = os.path.join(root, d)
        if not os.path.isdir(base):
            continue
        for name in sorted(os.listdir(base)):
            if name.endswith((".cpp", ".hpp")):
                for length, start, h in functions(os.path.join(base, name)):
                    if length > limit:
                        long.append((length, f"{d}/{name}:{start}", h))
    for length, where, h in sorted(long, reverse=True):
        print(f"{length:5d}  {where}  {h}")
    return 1 if long else 0


if __name__ == "__main__":
    sys.exit(main())
