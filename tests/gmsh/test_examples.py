"""The Python and C++ examples of README.md run on a real model and print their statistics."""
import os
import re
import subprocess
import sys

import qftest
from qftest import check

root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
model = os.path.join(qftest.BENCHMARKS, "step", "mambo_s34.step")
pattern = r"algorithm 13 \(quadflow\): (\d+) quads, (\d+) triangles, min SICN ([-0-9.]+)"

env = dict(os.environ, PYTHONPATH=os.environ["GMSH_PYDIR"])
p = subprocess.run([sys.executable, os.path.join(root, "examples", "mesh_step.py"), model],
                   stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, errors="replace", env=env,
                   timeout=600)
m = re.search(pattern, p.stdout)
print(m.group(0) if m else p.stdout[-2000:])
check(p.returncode == 0 and m and int(m.group(1)) > 0 and float(m.group(3)) > 0,
      "Python example: quadflow by name, quads and valid elements")

exe = os.path.join(os.environ["GMSH_PYDIR"], "quadflow_example_mesh_step")
p = subprocess.run([exe, model], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, errors="replace",
                   timeout=600)
m = re.search(pattern, p.stdout)
print(m.group(0) if m else p.stdout[-2000:])
check(p.returncode == 0 and m and int(m.group(1)) > 0 and float(m.group(3)) > 0,
      "C++ example: quadflow by name, quads and valid elements")
qftest.finish()
