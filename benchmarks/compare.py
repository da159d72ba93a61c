#!/usr/bin/env python3
"""Meshes CAD models with quadflow and with Gmsh's own quad methods from the same build, side
by side, each run in its own process with a time limit, and prints a Markdown table.

  python3 benchmarks/compare.py [--build build] [--size 0.02] [--timeout 600]
                                [--out build/benchmark] [--methods quadflow,QQS]
                                [--threads 1] [--quadflow-size 0.85]
                                [--quadflow-set Mesh.QuadflowSubdivide 1] [--match-quads 0.2]
                                [MODEL ...]

Default models: every CAD file (STEP, BREP, IGES; the .gz ones decompressed) of the Gmsh
source's benchmarks/ folder, plus ../shared/models when it exists. --quick: the 6 benchmark
models the tests use plus ../shared/models (28 models). The target size is a fraction of the bounding-box
diagonal (Mesh.MeshSizeMax). Quasi-structured quad (11) and Frontal + Blossom + subdivision end
with a midpoint subdivision that halves the size, so they get twice the size. --match-quads F
runs QQS first and meshes quadflow again until its quad count is within F of QQS's (three more
runs at most; the next size interpolated between the runs on either side of QQS's count, or the
nearest run's scaled by sqrt(quads / QQS's quads); the closest is kept, its size and run count
in the CSV), to compare structure and time at comparable quad counts.

Writes into --out: benchmark.csv and benchmark.md (a row per model and method: surfaces,
quads, triangles, invalid elements, min / mean / 5th-percentile SICN, interior irregular
vertices (valence 3, 5, other), parity flips, faces by method, stage times, total time, peak
memory), the summary (medians per method, ratios quadflow / other, the models where quadflow
loses, failures per method) and three plots: sicn_histograms.png, time_per_model.png,
time_vs_quads.png (log-log).
"""
import argparse
import csv
import glob
import gzip
import math
import shutil
import os
import re
import signal
import subprocess
import sys
import time
from collections import Counter

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

METHODS = [
    # name, arguments, size multiplier
    ("quadflow", ["-algo", "quadflow"], 1.0),
    ("QQS (11)", ["-algo", "quadqs"], 2.0),
    ("PoP + Blossom (9)", ["-algo", "pack", "-setnumber", "Mesh.RecombineAll", "1"], 1.0),
    ("Frontal + Blossom + subdiv. (6)", ["-algo", "front2d", "-setnumber", "Mesh.RecombineAll",
                                        "1", "-setnumber", "Mesh.SubdivisionAlgorithm", "1"],
     2.0),
]


def diagonal(gmsh, path):
    """The bounding-box diagonal and the numbers of surfaces and curves; None when Gmsh cannot
    read the file or it holds no surface."""
    gmsh.initialize(readConfigFiles=False)
    gmsh.option.setNumber("General.Terminal", 0)
    try:
        gmsh.open(path)
        x0, y0, z0, x1, y1, z1 = gmsh.model.getBoundingBox(-1, -1)
        n, c = len(gmsh.model.getEntities(2)), len(gmsh.model.getEntities(1))
    except Exception:
        return None
    finally:
        gmsh.finalize()
    if n == 0:
        return None
    return ((x1 - x0) ** 2 + (y1 - y0) ** 2 + (z1 - z0) ** 2) ** 0.5, n, c


def boundary_bound(elements, xyz):
    """An upper bound on the min SICN of any quad mesh of a surface with this boundary
    discretization (a mesh with triangles can do better: a triangle at a corner of angle t
    reaches about sqrt(3) t). Where two boundary segments a and b meet at an angle t below
    180 degrees, either one quad covers the corner, and its SICN there is
    2 |a| |b| sin t / (|a|^2 + |b|^2), fixed by the boundary alone, or two quads or more share
    it, each with an angle of at most t / 2 there, so a SICN of at most sin(t / 2). The bound
    is the smaller over the corners of the larger of the two. A corner is a fan of elements
    around a boundary node from one boundary edge to the next, t the sum of their angles: a
    node where the boundary touches itself (a pinch point) has several. A CAD corner of 0
    degrees (a cusp) gives a value near the angle between its two first segments.
    elements: lists of node tags (3 or 4); xyz: node tag -> position. 1 if no such corner."""
    def angle(p, u, v):
        du = [u[i] - p[i] for i in range(3)]
        dv = [v[i] - p[i] for i in range(3)]
        lu = math.sqrt(sum(x * x for x in du))
        lv = math.sqrt(sum(x * x for x in dv))
        if lu == 0 or lv == 0:
            return 0.
        return math.acos(max(-1., min(1., sum(du[i] * dv[i] for i in range(3)) / (lu * lv))))

    edges = Counter()
    corners = {}  # node -> [(previous node, next node, angle)] of the elements at it
    for e in elements:
        n = len(e)
        for k in range(n):
            a, b = e[k], e[(k + 1) % n]
            edges[(min(a, b), max(a, b))] += 1
            prev, nxt = e[(k - 1) % n], e[(k + 1) % n]
            corners.setdefault(e[k], []).append(
                (prev, nxt, angle(xyz[e[k]], xyz[nxt], xyz[prev])))
    on_boundary = lambda v, w: edges[(min(v, w), max(v, w))] == 1
    bound = 1.
    for v, cs in corners.items():
        if not any(on_boundary(v, w) for c in cs for w in c[:2]):
            continue
        # the fans: corners chained by the edges they share, each from a boundary edge
        by_edge = {}
        for i, (prev, nxt, _) in enumerate(cs):
            by_edge.setdefault(prev, []).append(i)
            by_edge.setdefault(nxt, []).append(i)
        seen = [False] * len(cs)
        for start, (prev, nxt, _) in enumerate(cs):
            if seen[start] or not (on_boundary(v, prev) or on_boundary(v, nxt)):
                continue
            ends, t, stack = [], 0., [start]
            seen[start] = True
            while stack:
                i = stack.pop()
                t += cs[i][2]
                for w in cs[i][:2]:
                    if on_boundary(v, w):
                        ends.append(w)
                    for j in by_edge[w]:
                        if not seen[j]:
                            seen[j] = True
                            stack.append(j)
            if len(ends) != 2 or t >= math.pi:
                continue
            la, lb = math.dist(xyz[ends[0]], xyz[v]), math.dist(xyz[ends[1]], xyz[v])
            one = 2 * la * lb * math.sin(t) / (la * la + lb * lb) if la + lb > 0 else 0.
            bound = min(bound, max(one, math.sin(t / 2)))
    return bound


def tag_ranges(text):
    """The tags of a line such as "1-3, 6, 9-10" (quadflow's pattern surfaces)."""
    tags = set()
    for part in text.split(","):
        a, _, b = part.strip().partition("-")
        if a:
            tags.update(range(int(a), int(b or a) + 1))
    return tags


def measure(gmsh, msh, pattern_tags=()):
    """Counts and qualities of a written mesh; names as QQS's statistics where they apply.
    Interior irregular vertices (valence other than 4 at a node inside a surface) are counted
    over all surfaces, and apart on the surfaces of pattern_tags (quadflow's whole-face
    pattern meshes) and on the others."""
    gmsh.initialize(readConfigFiles=False)
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.open(msh)
    quads = tris = invalid = empty = 0
    sicn = []
    valence = Counter()
    interior = set()
    in_pattern = set()
    tags, coords, _ = gmsh.model.mesh.getNodes()
    xyz = {int(t): coords[3 * i:3 * i + 3] for i, t in enumerate(tags)}
    bound = 1.
    for _, tag in gmsh.model.getEntities(2):
        node_tags, _, _ = gmsh.model.mesh.getNodes(2, tag)
        interior.update(int(t) for t in node_tags)
        if tag in pattern_tags:
            in_pattern.update(int(t) for t in node_tags)
        types, elements, nodes = gmsh.model.mesh.getElements(2, tag)
        if sum(len(e) for e in elements) == 0:
            empty += 1
        surface = []
        for t, tags, en in zip(types, elements, nodes):
            if t == 3:
                quads += len(tags)
            elif t == 2:
                tris += len(tags)
            for v in en:
                valence[int(v)] += 1
            if t in (2, 3):
                k = 3 if t == 2 else 4
                surface += [[int(x) for x in en[i:i + k]] for i in range(0, len(en), k)]
            if len(tags):
                q = gmsh.model.mesh.getElementQualities(list(tags), "minSICN")
                sicn.extend(q)
                invalid += sum(1 for v in q if v <= 0)
        bound = min(bound, boundary_bound(surface, xyz))
    gmsh.finalize()
    sicn.sort()
    val = Counter(valence[v] for v in interior)
    used = [v for v in interior if valence[v] > 0]
    irregular_in = lambda nodes: sum(1 for v in nodes if valence[v] != 4)
    pattern_nodes = [v for v in used if v in in_pattern]
    other_nodes = [v for v in used if v not in in_pattern]
    return {"n_interior": len(used),
            "n_irregular_pattern": irregular_in(pattern_nodes),
            "n_interior_pattern": len(pattern_nodes),
            "n_irregular_other": irregular_in(other_nodes), "n_interior_other": len(other_nodes),
            "quads": quads, "triangles": tris, "invalid": invalid, "unmeshed": empty,
            "sicn_min": sicn[0] if sicn else float("nan"),
            "sicn_avg": sum(sicn) / len(sicn) if sicn else float("nan"),
            "sicn_p5": sicn[len(sicn) // 20] if sicn else float("nan"),
            "sicn_med": sicn[len(sicn) // 2] if sicn else float("nan"),
            "sicn_bound": bound if sicn else float("nan"),
            "n_irregular": sum(n for k, n in val.items() if k != 4),
            "n_val3": val.get(3, 0), "n_val5": val.get(5, 0),
            "n_val_other": sum(n for k, n in val.items() if k not in (3, 4, 5))}, sicn


def quadflow_log(log):
    """What quadflow's summary lines say: faces by method, stage times, parity flips."""
    row = {}
    flips = re.findall(r"Quadflow: parity.*?(\d+) curves flipped", log)
    row["parity_flips"] = int(flips[-1]) if flips else ""
    faces = re.findall(r"Quadflow: \d+ surfaces? \((.*?)\), \d+ quads", log)
    row["faces_by_method"] = faces[-1] if faces else ""
    t = re.findall(r"Quadflow: time: guiding field ([\d.e+-]+) s, parity ([\d.e+-]+) s, "
                   r"surfaces ([\d.e+-]+) s, post-pass ([\d.e+-]+) s", log)
    if t:
        row.update(dict(zip(["t_guiding_field", "t_parity", "t_surfaces", "t_post"],
                            [float(x) for x in t[-1]])))
    pat = re.findall(r"Quadflow: patterns: (\d+) of (\d+) disk surfaces.*?SICN min ([\d.e+-]+) "
                     r"mean ([\d.e+-]+), (\d+) below", log)
    if pat:
        row["faces_pattern"], row["pattern_candidates"] = int(pat[-1][0]), int(pat[-1][1])
        if int(pat[-1][0]):
            row["pattern_sicn_min"], row["pattern_sicn_avg"] = float(pat[-1][2]), float(pat[-1][3])
            row["pattern_faces_below_target"] = int(pat[-1][4])
    polished = re.findall(r"Quadflow: finish: .*polish: (\d+) nodes moved", log)
    if polished:
        row["polished_nodes"] = int(polished[-1])
    fin = re.findall(r"Quadflow: finish: .*\(([\d.e+-]+) s\)", log)
    if fin:
        row["t_finish"] = float(fin[-1])
    tags = re.findall(r"Quadflow: surfaces meshed by a whole-face pattern: (.*)", log)
    row["pattern_tags"] = tag_ranges(tags[-1]) if tags else set()
    cav = re.findall(r"Quadflow: cavity remeshing: (\d+) of (\d+) surfaces changed, interior "
                     r"irregular vertices (\d+) -> (\d+) on the \d+ \(([\d.e+-]+) s\)", log)
    if cav:
        k, n, before, after, t = cav[-1]
        row.update({"topology_kept": int(k), "topology_surfaces": int(n),
                    "irregular_before_topology": int(before),
                    "irregular_after_topology": int(after), "t_topology": float(t)})
    stages = re.findall(r"Quadflow: interior irregular vertices: (\d+) as the methods made them, "
                        r"(\d+) after the triangle-free finish, (\d+) after cavity remeshing", log)
    if stages:
        row.update(dict(zip(["irregular_made", "irregular_finished", "irregular_remeshed"],
                            [int(x) for x in stages[-1]])))
    split = re.findall(r"after cavity remeshing, (\d+) after the subdivision", log)
    if split:  # Mesh.QuadflowSubdivide 1
        row["irregular_subdivided"] = int(split[-1])
    return row


def run_timed(cmd, timeout):
    """Runs cmd under /usr/bin/time; returns (status, log, peak memory in MB)."""
    full = ["/usr/bin/time", "-f", "QUADFLOW_BENCH_MAXRSS %M"] + cmd
    # a session of its own, so that a run over the limit is killed with gmsh itself, not only
    # /usr/bin/time (an orphaned gmsh would go on and slow down the runs after it)
    p = subprocess.Popen(full, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                         errors="replace", stdin=subprocess.DEVNULL, start_new_session=True)
    try:
        log, _ = p.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        p.communicate()
        return "timeout", "", ""
    rss = re.findall(r"QUADFLOW_BENCH_MAXRSS (\d+)", log)
    status = "ok" if p.returncode == 0 else "exit %d" % p.returncode
    if re.search(r"Command terminated by signal (\d+)", log):
        status = "crash (signal %s)" % re.findall(r"terminated by signal (\d+)", log)[0]
    return status, log, "%.0f" % (int(rss[-1]) / 1024.) if rss else ""


def plots(rows, sicn, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    methods = [m for m, _, _ in METHODS if any(r["method"] == m for r in rows)]
    fig, axes = plt.subplots(1, len(methods), figsize=(4 * len(methods), 3.2), sharey=True)
    if len(methods) == 1:
        axes = [axes]
    for ax, m in zip(axes, methods):
        values = [v for v in sicn.get(m, []) if v == v]
        ax.hist([max(v, -0.2) for v in values], bins=60, range=(-0.2, 1.0), color="#4477aa")
        ax.set_yscale("log")
        ax.set_title(m, fontsize=9)
        ax.set_xlabel("SICN (all elements, all models)")
    axes[0].set_ylabel("elements")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "sicn_histograms.png"), dpi=110)
    plt.close(fig)

    models = sorted({r["model"] for r in rows})
    fig, ax = plt.subplots(figsize=(max(8, 0.45 * len(models)), 4))
    width = 0.8 / len(methods)
    for k, m in enumerate(methods):
        ys = []
        for name in models:
            r = [x for x in rows if x["model"] == name and x["method"] == m]
            ys.append(r[0]["seconds"] if r and r[0]["seconds"] == r[0]["seconds"] else 0)
        ax.bar([i + k * width for i in range(len(models))], ys, width, label=m)
    ax.set_xticks([i + 0.4 - width / 2 for i in range(len(models))])
    ax.set_xticklabels(models, rotation=70, fontsize=7)
    ax.set_yscale("log")
    ax.set_ylabel("wall time (s)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "time_per_model.png"), dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(5.5, 4))
    for m in methods:
        pts = [(r["quads"], r["seconds"]) for r in rows
               if r["method"] == m and r.get("quads")]
        if pts:
            ax.scatter([p[0] for p in pts], [p[1] for p in pts], s=14, label=m)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("quads")
    ax.set_ylabel("wall time (s)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "time_vs_quads.png"), dpi=110)
    plt.close(fig)


def method_pairs(rows, method):
    """(quadflow's row, method's row) for each model run, in the order of the runs: two files
    of the same name (statreport/A319.brep, brep/A319.brep.gz) are two models, not one."""
    pairs, last = [], None
    for r in rows:
        if r["method"] == "quadflow":
            last = r
        elif r["method"] == method and last is not None and last["model"] == r["model"]:
            pairs.append((last, r))
            last = None
    return pairs


# quad counts this close are comparable (the structure issue's 20%)
COMPARABLE_QUADS = 0.2


def structure_summary(rows, methods):
    """Lines on irregular vertices: per method, per kind of quadflow face, what quadflow's
    cavity remeshing changed, and quadflow against QQS model by model, per quad, with the
    ratio of quad counts beside every figure."""
    ok = [r for r in rows if r["status"] == "ok" and r.get("quads")]
    per_quad = lambda r: r["n_irregular"] / r["quads"]
    share = lambda irr, n: 100. * irr / n if n else float("nan")
    lines = []
    for method, _, _ in methods:
        rs = [r for r in ok if r["method"] == method]
        if rs:
            lines.append("%s: interior irregular vertices per quad median %.4f, %% of interior "
                         "nodes median %.1f%% (%d models)" % (
                             method, median([per_quad(r) for r in rs]),
                             median([share(r["n_irregular"], r["n_interior"]) for r in rs]),
                             len(rs)))
    qf = [r for r in ok if r["method"] == "quadflow"]
    for kind in ("pattern", "other"):
        rs = [r for r in qf if r.get("n_interior_" + kind)]
        if rs:
            irr = sum(r["n_irregular_" + kind] for r in rs)
            n = sum(r["n_interior_" + kind] for r in rs)
            lines.append("quadflow, %s faces: %d irregular of %d interior nodes (%.1f%%), median "
                         "over models %.1f%% (%d models)" % (
                             "whole-face pattern" if kind == "pattern" else "other", irr, n,
                             share(irr, n), median([share(r["n_irregular_" + kind],
                                                          r["n_interior_" + kind]) for r in rs]),
                             len(rs)))
    topo = [r for r in qf if "topology_surfaces" in r]
    if topo:
        lines.append("quadflow cavity remeshing: changed %d of the %d surfaces it ran on, interior "
                     "irregular vertices there %d -> %d, %.1f s in all (%d models)" % (
                         sum(r["topology_kept"] for r in topo),
                         sum(r["topology_surfaces"] for r in topo),
                         sum(r["irregular_before_topology"] for r in topo),
                         sum(r["irregular_after_topology"] for r in topo),
                         sum(r["t_topology"] for r in topo), len(topo)))
    staged = [r for r in qf if "irregular_made" in r]
    if staged:
        made, finished, remeshed = (sum(r[k] for r in staged) for k in (
            "irregular_made", "irregular_finished", "irregular_remeshed"))
        lines.append("quadflow by stage, interior irregular vertices on the surfaces its "
                     "dispatcher meshed: %d as the methods made them, %d after the triangle-free "
                     "finish (%+d; more on %d models, fewer on %d), %d after cavity remeshing "
                     "(%d models)" % (
                         made, finished, finished - made,
                         sum(1 for r in staged if r["irregular_finished"] > r["irregular_made"]),
                         sum(1 for r in staged if r["irregular_finished"] < r["irregular_made"]),
                         remeshed, len(staged)))
        split = [r for r in staged if "irregular_subdivided" in r]
        if split:
            lines[-1] += ("; with Mesh.QuadflowSubdivide, %d after the subdivision and its "
                          "smoothing (%d models)" % (
                              sum(r["irregular_subdivided"] for r in split), len(split)))
    qqs = next((m for m, _, _ in methods if m.startswith("QQS")), None)
    pairs = [(a, b) for a, b in method_pairs(rows, qqs) if a in ok and b in ok and
             b["n_irregular"]] if qqs else []
    if pairs:
        ratio = [per_quad(a) / per_quad(b) for a, b in pairs]
        quads = [a["quads"] / b["quads"] for a, b in pairs]
        more = ["%s %.2f (quads %.2f)" % (a["model"], x, q)
                for (a, b), x, q in zip(pairs, ratio, quads) if x > 1.]
        lines.append("quadflow / QQS, irregular vertices per quad: median %.2f, at most 0.8 on %d "
                     "of %d models, at most 1 on %d; quad ratio median %.2f (%.2f to %.2f); "
                     "quadflow has more per quad on %d: %s" % (
                         median(ratio), sum(1 for x in ratio if x <= 0.8), len(ratio),
                         sum(1 for x in ratio if x <= 1.), median(quads), min(quads), max(quads),
                         len(more), "; ".join(more) if more else "none"))
        close = [(x, a, b) for x, (a, b) in zip(ratio, pairs)
                 if abs(a["quads"] / b["quads"] - 1.) <= COMPARABLE_QUADS]
        if close:
            lines.append("... at quad counts within %d%% of QQS's (%d models): median %.2f, at "
                         "most 0.8 on %d, at most 1 on %d; time ratio median %.2f" % (
                             100 * COMPARABLE_QUADS, len(close),
                             median([x for x, _, _ in close]),
                             sum(1 for x, _, _ in close if x <= 0.8),
                             sum(1 for x, _, _ in close if x <= 1.),
                             median([a["seconds"] / b["seconds"] for _, a, b in close])))
    return lines


def run_method(gmsh, gmsh_exe, model, name, method, margs, size, args, work, label):
    """One run of gmsh on model with a method at size (Mesh.MeshSizeMax): its row (status,
    time, peak memory, Gmsh's stage times, quadflow's log figures, the mesh's measures) and the
    SICN of its elements."""
    out = os.path.join(work, "%s-%s.msh" % (name, re.sub(r"\W+", "_", method)))
    if os.path.exists(out):
        os.remove(out)
    cmd = [gmsh_exe, model, "-2", "-setnumber", "Mesh.MeshSizeMax", str(size),
           "-nt", str(args.threads), "-o", out] + margs
    t0 = time.time()
    status, log, peak = run_timed(cmd, args.timeout)
    seconds = time.time() - t0
    row = {"model": name, "method": method, "status": status, "seconds": seconds,
           "peak_mb": peak, "size": size}
    values = []
    # Gmsh's own stage times, for every method
    for stage in ("1D", "2D"):
        wall = re.findall(r"Done meshing %s \(Wall ([\d.e+-]+)s" % stage, log)
        if wall:
            row["t_mesh_" + stage] = float(wall[-1])
    if method == "quadflow":
        row.update(quadflow_log(log))
    if os.path.exists(out):
        try:
            stats, values = measure(gmsh, out, row.get("pattern_tags", ()))
            row.update(stats)
        except Exception as e:
            # a file the run left half written (killed, crashed) or wrong: Gmsh cannot read
            # it back
            row["status"] = "unreadable mesh" if status == "ok" else \
                status + ", unreadable mesh"
            print("%s: %s" % (out, e), flush=True)
            try:
                gmsh.finalize()
            except Exception:
                pass
    print("%s %-24s %-32s %-8s %6.1fs quads %s tris %s invalid %s min SICN %s"
          % (label, name, method, status, seconds, row.get("quads"), row.get("triangles"),
             row.get("invalid"), "%.3f" % row["sicn_min"] if "sicn_min" in row else "-"),
          flush=True)
    return row, values


# quad counts scale as the inverse square of the size; a few tries reach 20% (the structure
# issue's comparable quad counts) on every benchmark model
MATCH_TRIES = 3


def match_quads(row, values, target, size, gmsh, gmsh_exe, model, name, margs, args, work,
                label):
    """quadflow's run again at sizes scaled by sqrt(quads / target) until its quad count is
    within args.match_quads of target (QQS's), MATCH_TRIES runs at most; the run closest to
    target, with the number of runs made."""
    best, runs = (row, values), 1
    tried = [(size, row["quads"])]
    off = lambda r: abs(r["quads"] / target - 1.)
    while off(best[0]) > args.match_quads and runs <= MATCH_TRIES:
        size = next_match_size(tried, target)
        again = run_method(gmsh, gmsh_exe, model, name, "quadflow", margs, size, args, work,
                           label + " matching QQS's %d quads:" % target)
        runs += 1
        if again[0]["status"] != "ok" or not again[0].get("quads"):
            break
        tried.append((size, again[0]["quads"]))
        if off(again[0]) < off(best[0]):
            best = again
    best[0]["match_runs"] = runs
    return best


def next_match_size(tried, target):
    """The size to try next for target quads, from the (size, quads) runs made: between the
    nearest runs on either side of target, by interpolation in log-log (quads about as size to
    the power -2, but not exactly: a coarser mesh may take patterns a finer one does not);
    beyond all of them, the nearest run's size scaled by sqrt(quads / target)."""
    logs = [(math.log(s), math.log(q)) for s, q in tried if s > 0 and q > 0]
    t = math.log(target)
    above = [p for p in logs if p[1] > t]
    below = [p for p in logs if p[1] < t]
    if above and below:
        a = min(above, key=lambda p: p[1] - t)
        b = min(below, key=lambda p: t - p[1])
        return math.exp(a[0] + (t - a[1]) * (b[0] - a[0]) / (b[1] - a[1]))
    s, q = min(tried, key=lambda p: abs(math.log(p[1] / target)) if p[1] > 0 else math.inf)
    return s * (q / target) ** 0.5


def median(values):
    values = sorted(v for v in values if v == v)
    return values[len(values) // 2] if values else float("nan")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--size", type=float, default=0.02, help="fraction of the diagonal")
    ap.add_argument("--timeout", type=float, default=600, help="seconds per run")
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "benchmark"),
                    help="folder for the CSV, the Markdown tables and the plots")
    ap.add_argument("--methods", default="",
                    help="comma-separated prefixes of the method names to run (default: all)")
    ap.add_argument("--threads", type=int, default=1,
                    help="threads of every run (gmsh -nt; quadflow meshes its surfaces in "
                         "parallel, Gmsh's quad methods mostly on one thread)")
    ap.add_argument("--quadflow-set", nargs=2, action="append", default=[],
                    metavar=("OPTION", "VALUE"),
                    help="a Gmsh number option for the quadflow runs only, e.g. "
                         "--quadflow-set Mesh.QuadflowPolish 0 (repeatable): to measure what "
                         "one stage does")
    ap.add_argument("--quadflow-size", type=float, default=1.0, metavar="FACTOR",
                    help="quadflow's size as a multiple of --size (e.g. 0.75 for about as many "
                         "quads as QQS at the default size, to compare structure and time at "
                         "comparable quad counts)")
    ap.add_argument("--match-quads", type=float, default=0., metavar="FRACTION",
                    help="quadflow meshed again at a scaled size until its quad count is within "
                         "FRACTION of QQS's (e.g. 0.2), model by model, to compare structure and "
                         "time at comparable quad counts (QQS runs first)")
    ap.add_argument("--quick", action="store_true",
                    help="6 models of the Gmsh benchmarks and ../shared/models only")
    ap.add_argument("models", nargs="*")
    args = ap.parse_args()
    gmsh_exe = os.path.join(args.build, "gmsh-build", "gmsh")
    # the executable's run path names the library of the build it was linked in: a copy of a
    # build (to benchmark it while the build goes on) must load its own copy
    os.environ["LD_LIBRARY_PATH"] = os.pathsep.join(
        [os.path.abspath(os.path.join(args.build, "gmsh-build"))] +
        [p for p in os.environ.get("LD_LIBRARY_PATH", "").split(os.pathsep) if p])
    sys.path.insert(0, os.path.join(args.build, "gmsh-build"))
    import gmsh

    os.makedirs(args.out, exist_ok=True)
    models = args.models
    if not models:
        bench = os.path.join(args.build, "gmsh-4.13.1", "benchmarks")
        if args.quick:
            models = [os.path.join(bench, m) for m in
                      ["step/mambo_s34.step", "step/periodic_u_cst.step",
                       "step/cube_filet.stp", "step/part.step", "brep/cylinder.brep",
                       "brep/test_11551.brep"]]
        else:
            models = sorted(p for p in glob.glob(os.path.join(bench, "**", "*"), recursive=True)
                            if re.search(r"\.(step|stp|brep|iges|igs)(\.gz)?$", p, re.I))
        models += sorted(glob.glob(os.path.join(ROOT, "..", "shared", "models", "*.st*p")))
    # Gmsh does not read compressed CAD files: a decompressed copy, as a user would make
    unpacked = os.path.join(args.out, "models")
    for i, model in enumerate(models):
        if model.endswith(".gz"):
            os.makedirs(unpacked, exist_ok=True)
            copy = os.path.join(unpacked, os.path.basename(model)[:-3])
            with gzip.open(model, "rb") as src, open(copy, "wb") as dst:
                shutil.copyfileobj(src, dst)
            models[i] = copy
    work = os.path.join(args.out, "meshes")
    os.makedirs(work, exist_ok=True)
    methods = [m for m in METHODS if not args.methods or any(
        m[0].lower().startswith(x.strip().lower()) for x in args.methods.split(","))]
    quadflow_set = [a for name, value in args.quadflow_set for a in ("-setnumber", name, value)]
    methods = [(name, margs + quadflow_set, mult * args.quadflow_size) if name == "quadflow"
               else (name, margs, mult) for name, margs, mult in methods]

    rows, sicn = [], {}
    for k, model in enumerate(models):
        name = os.path.basename(model).split(".")[0]
        read = diagonal(gmsh, model)
        if read is None:
            # a missing or corrupt file, or one without surfaces: a failure of every method
            for method, _, _ in methods:
                rows.append({"model": name, "surfaces": "", "curves": "", "method": method,
                             "status": "unreadable", "seconds": float("nan"), "peak_mb": ""})
            print("[%d/%d] %-24s unreadable by Gmsh (missing, corrupt or without surfaces)"
                  % (k + 1, len(models), name), flush=True)
            continue
        diag, nsurf, ncurv = read
        made = {}
        # QQS first when quadflow is to match its quad count (the rows keep the order)
        order = sorted(methods, key=lambda m: not m[0].startswith("QQS")) \
            if args.match_quads else methods
        for method, margs, mult in order:
            size = args.size * diag * mult
            row, values = run_method(gmsh, gmsh_exe, model, name, method, margs, size, args,
                                     work, "[%d/%d]" % (k + 1, len(models)))
            qqs = next((r for m, r in made.items() if m.startswith("QQS")), None)
            if args.match_quads and method == "quadflow" and qqs and row.get("quads") and \
                    qqs.get("quads") and qqs["status"] == "ok":
                row, values = match_quads(row, values, qqs["quads"], size, gmsh, gmsh_exe,
                                          model, name, margs, args, work,
                                          "[%d/%d]" % (k + 1, len(models)))
            row.update({"surfaces": nsurf, "curves": ncurv})
            made[method] = row
            sicn.setdefault(method, []).extend(values)
        rows += [made[method] for method, _, _ in methods]

    keys = ["model", "surfaces", "curves", "method", "status", "seconds", "peak_mb", "size",
            "match_runs", "quads",
            "triangles", "invalid", "unmeshed", "sicn_min", "sicn_avg", "sicn_p5",
            "sicn_bound", "n_irregular", "n_val3", "n_val5", "n_val_other", "n_interior",
            "n_irregular_pattern", "n_interior_pattern", "n_irregular_other", "n_interior_other",
            "irregular_made", "irregular_finished", "irregular_remeshed", "irregular_subdivided",
            "topology_surfaces", "topology_kept", "irregular_before_topology",
            "irregular_after_topology", "t_topology", "parity_flips",
            "polished_nodes", "faces_by_method", "faces_pattern", "pattern_candidates", "pattern_sicn_min",
            "pattern_sicn_avg", "pattern_faces_below_target", "t_mesh_1D", "t_mesh_2D",
            "t_guiding_field", "t_parity", "t_surfaces", "t_finish", "t_post"]
    # QQS's statistics names where they apply
    names = {"quads": "n_quads", "triangles": "n_triangles", "invalid": "n_invalid",
             "sicn_min": "SICN_min", "sicn_avg": "SICN_avg", "sicn_med": "SICN_med",
             "sicn_p5": "SICN_p5", "sicn_bound": "SICN_bound"}
    keys.insert(keys.index("sicn_p5"), "sicn_med")
    with open(os.path.join(args.out, "benchmark.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow([names.get(k, k) for k in keys])
        for r in rows:
            w.writerow([r.get(k, "") if r.get(k, "") == r.get(k, "") else "" for k in keys])

    md = []
    md.append("| model | surfaces / curves | method | status | time (s) | peak MB | quads "
              "| triangles | invalid "
              "| SICN min | SICN avg | SICN 5% | boundary's bound | irregular (3 / 5 / other) "
              "| flips | faces by pattern | stages (s) |")
    md.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        f = lambda k, fmt="%s": (fmt % r[k]) if r.get(k, "") not in ("", None) and \
            r[k] == r[k] else "-"
        stages = "-"
        if "t_mesh_2D" in r:
            stages = "1D %.2f, 2D %.2f" % (r.get("t_mesh_1D", 0.), r["t_mesh_2D"])
        if "t_surfaces" in r:
            stages += "; field %.2f, parity %.2f, surfaces %.2f (finish %.2f)" % (
                r["t_guiding_field"], r["t_parity"], r["t_surfaces"], r.get("t_finish", 0.))
        irr = "-" if "n_irregular" not in r else "%d (%d / %d / %d)" % (
            r["n_irregular"], r["n_val3"], r["n_val5"], r["n_val_other"])
        pat = "-" if r.get("faces_pattern", "") == "" else "%d of %s (%d candidates)" % (
            r["faces_pattern"], r.get("surfaces", "?"), r["pattern_candidates"])
        md.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s "
                  "| %s |"
                  % (r["model"], "%s / %s" % (f("surfaces"), f("curves")), r["method"],
                     r["status"], f("seconds", "%.1f"), f("peak_mb"),
                     f("quads"), f("triangles"), f("invalid"), f("sicn_min", "%.3f"),
                     f("sicn_avg", "%.3f"), f("sicn_p5", "%.3f"), f("sicn_bound", "%.3f"), irr,
                     f("parity_flips"), pat, stages))

    summary = ["| method | models | failed | with unmeshed surfaces | with triangles "
               "| with inverted elements | median min SICN | median mean SICN "
               "| median irregular vertices | median time (s) | median peak MB |",
               "|---|---|---|---|---|---|---|---|---|---|---|"]
    for method, _, _ in methods:
        rs = [r for r in rows if r["method"] == method]
        summary.append("| %s | %d | %d | %d | %d | %d | %.3f | %.3f | %s | %.2f | %s |" % (
            method, len(rs), sum(1 for r in rs if r["status"] != "ok"),
            sum(1 for r in rs if r.get("unmeshed", 0)),
            sum(1 for r in rs if r.get("triangles", 0) > 0),
            sum(1 for r in rs if r.get("invalid", 0) > 0),
            median([r["sicn_min"] for r in rs if "sicn_min" in r]),
            median([r["sicn_avg"] for r in rs if "sicn_avg" in r]),
            "%.0f" % median([r["n_irregular"] for r in rs if "n_irregular" in r]),
            median([r["seconds"] for r in rs]),
            "%.0f" % median([float(r["peak_mb"]) for r in rs if r["peak_mb"]])))
    summary.append("")
    for method, _, _ in methods:
        rs = [r for r in rows if r["method"] == method and "sicn_bound" in r]
        low = [r for r in rs if r["sicn_min"] < 0.3]
        if rs:
            summary.append(
                "%s: min SICN below 0.3 on %d of %d models, %d of which have a boundary "
                "discretization that no quad mesh can bring to 0.3 (bound below 0.3); "
                "min / bound: %s"
                % (method, len(low), len(rs), sum(1 for r in low if r["sicn_bound"] < 0.3),
                   ", ".join("%s %.3f / %.3f" % (r["model"], r["sicn_min"], r["sicn_bound"])
                             for r in low) or "-"))
    summary.append("")
    pr = [r for r in rows if r["method"] == "quadflow" and r.get("faces_pattern", "") != ""]
    if pr:
        kept, cand = sum(r["faces_pattern"] for r in pr), sum(r["pattern_candidates"] for r in pr)
        faces = sum(int(r["surfaces"]) for r in pr if str(r.get("surfaces", "")).isdigit())
        summary.append("quadflow patterns: %d of %d disk faces with at most 8 convex corners "
                       "(%.1f%%), %d of %d faces in all (%.1f%%), over %d models" % (
                           kept, cand, 100. * kept / max(cand, 1), kept, faces,
                           100. * kept / max(faces, 1), len(pr)))
        summary.append("")
    failures = [("%s: %s %s" % (r["method"], r["model"], r["status"])) for r in rows
                if r["status"] != "ok" or r.get("unmeshed", 0)]
    summary.append("Failures (crash, timeout, non-zero exit, unmeshed surfaces): " +
                   ("; ".join(failures) if failures else "none"))
    summary.append("")
    for method, _, _ in methods:
        if method == "quadflow":
            continue
        t, q, loses, sums = [], [], [], [0., 0.]
        for a, b in method_pairs(rows, method):
            name = a["model"]
            if a["status"] != "ok" or b["status"] != "ok":
                continue
            t.append(a["seconds"] / b["seconds"])
            sums[0] += a["seconds"]
            sums[1] += b["seconds"]
            if "sicn_min" in a and "sicn_min" in b:
                if b["sicn_min"] > 0 and a["sicn_min"] > 0:
                    q.append(a["sicn_min"] / b["sicn_min"])
                worse = a["sicn_min"] < b["sicn_min"] and not b.get("invalid")
                slower = a["seconds"] > b["seconds"]
                if worse or slower:
                    loses.append("%s (%s)" % (name, ", ".join(
                        x for x, c in (("min SICN %.3f < %.3f" % (a["sicn_min"], b["sicn_min"]),
                                        worse), ("%.1f s > %.1f s" % (a["seconds"],
                                        b["seconds"]), slower)) if c)))
        if t:
            summary.append("quadflow / %s: time ratio median %.2f over %d models (%.2f over the "
                           "summed times, %.1f s against %.1f s), min SICN ratio median %.2f; "
                           "quadflow loses on %d: %s" % (
                               method, median(t), len(t), sums[0] / sums[1], sums[0], sums[1],
                               median(q), len(loses),
                               "; ".join(loses) if loses else "none"))
            summary.append("")
    summary += structure_summary(rows, methods) + [""]
    text = "\n".join(md) + "\n\n" + "\n".join(summary) + "\n"
    with open(os.path.join(args.out, "benchmark.md"), "w") as f:
        f.write("Target size %g of the diagonal (x2 for QQS and subdivision), timeout %g s, "
                "%d thread%s, %s\n\n" % (args.size, args.timeout, args.threads,
                                        "" if args.threads == 1 else "s",
                                        time.strftime("%Y-%m-%d")))
        f.write(text)
    print()
    print(text)
    try:
        plots(rows, sicn, args.out)
        print("wrote the plots into " + args.out)
    except ImportError:
        print("no plots: matplotlib is missing (Debian: python3-matplotlib)")
    print("wrote %s/benchmark.csv and benchmark.md" % args.out)


if __name__ == "__main__":
    main()
