import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from glue import chords_and_w  # noqa: E402
# ids: O=0; per k (0..3): S_k, L_k, P_k, a_k, c1_k, b_k, c2_k, d_k
pts = [(0.0, 0.0)]
idx = {}
R = 1.0
def corner(j):  # regular octagon corner j at 22.5 + 45 j degrees
    t = math.radians(22.5 + 45 * j); return (R * math.cos(t), R * math.sin(t))
def mid(p, q): return ((p[0] + q[0]) / 2, (p[1] + q[1]) / 2)
for k in range(4):
    c1, c2, cprev = corner(2 * k), corner(2 * k + 1), corner(2 * k - 1)
    L = mid(cprev, c1)
    c2next = corner(2 * k + 2)
    Lnext = mid(c2, c2next)
    t = math.radians(90 * k)
    S = (0.5 * L[0], 0.5 * L[1])
    tp = math.radians(90 * k + 45)
    P = (0.5 * math.cos(tp), 0.5 * math.sin(tp))
    for name, p in [("S", S), ("L", L), ("P", P), ("a", mid(L, c1)), ("c1", c1),
                    ("b", mid(c1, c2)), ("c2", c2), ("d", mid(c2, Lnext))]:
        idx[(name, k)] = len(pts); pts.append(p)
comment = {"S": "interior, between the centre and side", "L": "middle of a long side",
           "P": "valence 5", "a": "", "c1": "corner", "b": "middle of a short side",
           "c2": "corner", "d": ""}
i = lambda n, k: idx[(n, k % 4)]
boundary, corners, quads = [], [], []
for k in range(4):
    boundary += [i("L", k), i("a", k), i("c1", k), i("b", k), i("c2", k), i("d", k)]
    corners += [i("c1", k), i("c2", k)]
    quads += [[0, i("S", k), i("P", k), i("S", k + 1)],
              [i("L", k), i("a", k), i("P", k), i("S", k)],
              [i("c1", k), i("b", k), i("P", k), i("a", k)],
              [i("c2", k), i("d", k), i("P", k), i("b", k)],
              [i("L", k + 1), i("S", k + 1), i("P", k), i("d", k)]]
print("# quadflow pattern, format 1 (patterns/README.md)")
print("pattern  oct8")
print("source   quadflow, issue 21: four pent5 around a vertex of valence 4, an eight-cornered face (a rectangle with its corners cut)")
print("points   %d" % len(pts))
names = {v: n for (n, k), v in idx.items()}
for v, p in enumerate(pts):
    c = "centre, valence 4" if v == 0 else comment[names[v]]
    print("  %.4f %.4f%s" % (p[0], p[1], ("    # %d %s" % (v, c)) if c else ""))
print("boundary " + " ".join(map(str, boundary)))
print("corners  " + " ".join(map(str, corners)))
print("quads    %d" % len(quads))
for q in quads: print("  " + " ".join(map(str, q)))
n, w = chords_and_w(pts, boundary, corners, quads)
print("chords   %d" % n)
for row in w: print("w  " + " ".join(map(str, row)))
print("mirror   no")
