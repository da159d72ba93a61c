#!/usr/bin/env python3
"""quadflow's Winslow smoother side by side with Gmsh's own smoothing of quad meshes, on the
same input meshes: each model is meshed once with quadflow without smoothing or polish
(Mesh.QuadflowSmoothing = 0, Mesh.QuadflowPolish = 0), then every method starts from that mesh (written to a .msh and
merged back onto the CAD model in between) and the result is measured.

  python3 benchmarks/smoothing_compare.py [--build build] [--size 0.02] [--out DIR] [MODEL ...]

Methods: optimize("QuadQuasiStructured") first (right after meshing: it needs the guiding
field's background mesh; it may change the topology), then gmsh.model.mesh.optimize(
"QuadflowWinslow") without and with the polish of the worst elements, and optimize("Laplace2D") with 1 and 10 iterations (what Mesh.Smoothing
does). Prints, per model and method: min / mean SICN, inverted elements,
seconds and surface nodes per second.
"""
import argparse
import glob
import math
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--size", type=float, default=0.02, help="fraction of the diagonal")
    ap.add_argument("--out", default="/tmp", help="where the input meshes are written")
    ap.add_argument("models", nargs="*")
    args = ap.parse_args()
    sys.path.insert(0, os.path.join(args.build, "gmsh-build"))
    import gmsh

    models = args.models
    if not models:
        bench = os.path.join(args.build, "gmsh-4.13.1", "benchmarks")
        models = [os.path.join(bench, m) for m in
                  ["step/mambo_s34.step", "step/cube_filet.stp", "brep/cylinder.brep"]]
        models += sorted(glob.glob(os.path.join(ROOT, "..", "shared", "models", "i*.st*p")))

    def quality():
        values = []
        for _, tag in gmsh.model.getEntities(2):
            types, elements, _ = gmsh.model.mesh.getElements(2, tag)
            for tags in elements:
                if len(tags):
                    values.extend(gmsh.model.mesh.getElementQualities(list(tags), "minSICN"))
        return min(values), sum(values) / len(values), sum(1 for v in values if v <= 0)

    # the QQS optimizer first: it needs the background mesh of the guiding field that meshing
    # built, which reading the mesh back (for the others) does not restore
    # label, method, iterations, Mesh.QuadflowPolish
    methods = [("QQS optimizer", "QuadQuasiStructured", 1, 0),
               ("quadflow Winslow", "QuadflowWinslow", 1, 0),
               ("quadflow Winslow + polish", "QuadflowWinslow", 1, 1),
               ("Laplace2D x1", "Laplace2D", 1, 0), ("Laplace2D x10", "Laplace2D", 10, 0)]
    print("| model | surface nodes | method | min SICN | mean SICN | inverted | s | nodes/s |")
    print("|---|---|---|---|---|---|---|---|")
    for model in models:
        name = os.path.basename(model).split(".")[0]
        gmsh.initialize(readConfigFiles=False)
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.open(model)
        x0, y0, z0, x1, y1, z1 = gmsh.model.getBoundingBox(-1, -1)
        diag = math.sqrt((x1 - x0) ** 2 + (y1 - y0) ** 2 + (z1 - z0) ** 2)
        gmsh.option.setNumber("Mesh.Algorithm", 13)
        gmsh.option.setNumber("Mesh.QuadflowSmoothing", 0)
        gmsh.option.setNumber("Mesh.QuadflowPolish", 0)
        gmsh.option.setNumber("Mesh.MeshSizeMax", args.size * diag)
        gmsh.logger.start()
        gmsh.model.mesh.generate(2)
        # the QQS optimizer needs the background mesh of a guiding field, which quadflow
        # does not build when every surface takes a pattern (Gmsh 4.13.1 then aborts with
        # "failed to get triangles from background mesh")
        guided = not any("no guiding field" in line for line in gmsh.logger.get())
        gmsh.logger.stop()
        # every method starts from this mesh, read back onto the CAD model: quadflow's
        # smoother may also repair the topology (a node of two quads) and the QQS
        # optimizer changes it, so putting node positions back is not enough
        saved = os.path.join(args.out, name + "-input.msh")
        gmsh.option.setNumber("Mesh.SaveParametric", 1)
        gmsh.write(saved)
        nodes = sum(len(gmsh.model.mesh.getNodes(2, tag)[0])
                    for _, tag in gmsh.model.getEntities(2))
        q = quality()
        print("| %s | %d | input | %.3f | %.3f | %d | - | - |" % (name, nodes, q[0], q[1], q[2]),
              flush=True)
        for k, (label, method, niter, polish) in enumerate(methods):
            if method == "QuadQuasiStructured" and not guided:
                print("| %s | %d | %s | - | - | - | - | - (no guiding field) |"
                      % (name, nodes, label), flush=True)
                continue
            if k > 0:
                gmsh.clear()
                gmsh.open(model)
                gmsh.merge(saved)
            gmsh.option.setNumber("Mesh.QuadflowPolish", polish)
            t0 = time.time()
            gmsh.model.mesh.optimize(method, niter=niter)
            seconds = time.time() - t0
            q = quality()
            print("| %s | %d | %s | %.3f | %.3f | %d | %.3f | %.0f |" % (
                name, nodes, label, q[0], q[1], q[2], seconds, nodes / max(seconds, 1e-9)),
                flush=True)
        gmsh.finalize()


if __name__ == "__main__":
    main()
