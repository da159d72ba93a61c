#!/usr/bin/env python3
"""Function and file sizes of quadflow's C++ code, measured as shared/docs/style-anchors.md
measures the anchors: a function is the body of a `name(...) {` at file, namespace or class
level (lambdas and local classes are part of the function that holds them), its length the
lines from its header's first line to its closing brace.

  python3 scripts/function_sizes.py [--longest 10] [FOLDER_OR_FILE ...]

Default folders: src/gmsh (the adapter) and src/core with include/quadflow (the core). Prints,
per group, the number of functions, the median, p90 and largest length, the longest
functions, and the line count of every file (over 800 lines flagged). For the adapter, also
the lines of its functions whose body names no Gmsh type, object or call (GFace, MVertex,
Msg, CTX, ...): what could move into the core as it is, the rest being translation.
"""
import argparse
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
SOURCES = (".cpp", ".h", ".hpp", ".cc")
CONTROL = re.compile(r"\b(if|for|while|switch|catch|return|else|do)\s*$")
FILE_LIMIT = 800


def strip(text):
    """The text with comments, string and character literals blanked, newlines kept."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(c + re.sub(r"[^\n]", " ", text[i + 1:j]) + c)
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def header_kind(before):
    """What the text before a '{' opens: 'function', 'scope' (namespace, class, struct,
    enum, extern) or 'other' (an initialiser, a control block, a lambda)."""
    head = before.strip()
    if re.search(r"\b(namespace|class|struct|union|enum)\b[^()]*$", head) or \
            head.endswith('extern "C"') or head.endswith("extern \" \""):
        return "scope"
    # a constructor's initialiser list: the text up to its first ':' after ')'
    m = re.search(r"\)\s*(const)?\s*(noexcept)?\s*(override)?\s*(final)?\s*(->[^{;]*)?$", head)
    init = re.search(r"\)\s*:\s*[\w:]+\s*[({].*$", head, re.S)
    if not m and not init:
        return "other"
    name = head[:head.find("(")] if "(" in head else head
    if CONTROL.search(name) or "=" in name.split("\n")[-1] or name.rstrip().endswith("]"):
        return "other"
    if not re.search(r"[\w:~>]\s*$", name):
        return "other"
    return "function"


def functions(path):
    """(name, first line, length) of each function of a file."""
    text = strip(open(path, encoding="utf-8", errors="replace").read())
    found, stack, last = [], [], 0  # stack of (kind, start offset)
    i = 0
    while i < len(text):
        c = text[i]
        if c in ";{}":
            if c == "{":
                kind = "other"
                if all(k == "scope" for k, _ in stack):
                    kind = header_kind(text[last:i])
                stack.append((kind, last))
            elif c == "}" and stack:
                kind, start = stack.pop()
                if kind == "function":
                    body = len(text[start:i]) - len(text[start:i].lstrip())
                    first = text.count("\n", 0, start + body) + 1
                    head = text[start:text.find("(", start)].split()
                    found.append((head[-1].lstrip("*&") if head else "?", first,
                                  text.count("\n", 0, i) + 2 - first))
            last = i + 1
        i += 1
    return found


def files_of(targets):
    for t in targets:
        if os.path.isfile(t):
            yield t
        for d, _, names in os.walk(t):
            for name in sorted(names):
                if name.endswith(SOURCES):
                    yield os.path.join(d, name)


# what marks a function body as one that talks to Gmsh
GMSH_WORDS = re.compile(
    r"\b(G(Face|Edge|Vertex|Model|Entity|Point|EdgeSigned|EdgeLoop)|"
    r"M(Vertex|Element|Quadrangle|Triangle|Line|Edge|FaceVertex|EdgeVertex)|Msg|CTX|"
    r"SPoint[23]|SVector3|Range|meshGFace|deMeshGFace|opt_\w+|QMT|BackgroundMesh|Field|"
    r"TimeOfDay|PView|gf|ge|gv)\b")


def gmsh_free_lines(paths):
    """(lines of functions whose body names nothing of Gmsh, lines of all functions)."""
    free = total = 0
    for path in paths:
        text = strip(open(path, encoding="utf-8", errors="replace").read()).split("\n")
        for _, line, n in functions(path):
            total += n
            if not GMSH_WORDS.search("\n".join(text[line - 1:line - 1 + n])):
                free += n
    return free, total


def percentile(values, p):
    v = sorted(values)
    return v[min(len(v) - 1, int(p * len(v)))] if v else 0


def report(label, paths, longest):
    rows, sizes = [], []
    for path in paths:
        lines = sum(1 for _ in open(path, encoding="utf-8", errors="replace"))
        sizes.append((lines, os.path.relpath(path, ROOT)))
        rows += [(n, name, os.path.relpath(path, ROOT), line)
                 for name, line, n in functions(path)]
    lengths = [r[0] for r in rows]
    total = sum(s for s, _ in sizes)
    print("## %s: %d files, %d lines, %d functions; length median %d, p90 %d, max %d"
          % (label, len(sizes), total, len(rows), percentile(lengths, 0.5),
             percentile(lengths, 0.9), max(lengths) if lengths else 0))
    for n, name, path, line in sorted(rows, reverse=True)[:longest]:
        print("  %4d  %s  (%s:%d)" % (n, name, path, line))
    for lines, path in sorted(sizes, reverse=True):
        print("  file %5d  %s%s" % (lines, path, "  (over %d)" % FILE_LIMIT
                                     if lines > FILE_LIMIT else ""))
    return total


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--longest", type=int, default=10)
    ap.add_argument("targets", nargs="*")
    args = ap.parse_args()
    if args.targets:
        report("selection", list(files_of(args.targets)), args.longest)
        return 0
    adapter_files = list(files_of([os.path.join(ROOT, "src", "gmsh")]))
    adapter = report("adapter (src/gmsh)", adapter_files, args.longest)
    free, in_functions = gmsh_free_lines(adapter_files)
    core = report("core (src/core, include/quadflow)",
                  list(files_of([os.path.join(ROOT, "src", "core"),
                                 os.path.join(ROOT, "include", "quadflow")])), args.longest)
    print("adapter / core lines: %.2f" % (adapter / core if core else 0.))
    print("adapter functions naming nothing of Gmsh: %d of their %d lines (%.0f%%)"
          % (free, in_functions, 100. * free / in_functions if in_functions else 0.))
    return 0


if __name__ == "__main__":
    sys.exit(main())
