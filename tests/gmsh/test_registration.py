"""quadflow is registered wherever a user picks a 2D algorithm or reads about one: the -algo
usage text, the help string of Mesh.Algorithm (gmsh -help_options, gmsh -doc), its own
options Mesh.Quadflow... (CLI, .geo, API), and Gmsh's numbering (13)."""
import os
import subprocess

import qftest
from qftest import check, gmsh

rc, log = qftest.run_gmsh(["-help"])
algo = [l for l in log.splitlines() if l.strip().startswith("-algo")]
check(algo and "quadflow" in " ".join(log.split("-algo", 1)[1].splitlines()[:3]),
      "-help: the -algo line lists quadflow")

rc, log = qftest.run_gmsh(["-help_options"])
line = [l for l in log.splitlines() if l.startswith("Mesh.Algorithm ")]
check(line and "13: QuadFlow" in line[0],
      "-help_options: Mesh.Algorithm's help names 13: QuadFlow (%s)" % (line[:1],))
line = [l for l in log.splitlines() if l.startswith("Mesh.QuadflowMinQuality ")]
check(bool(line), "-help_options: Mesh.QuadflowMinQuality is listed with its help")
line = [l for l in log.splitlines() if l.startswith("Mesh.QuadflowParity ")]
check(line and "minimum-cost" in line[0], "-help_options: Mesh.QuadflowParity is listed with its help")

doc = os.path.join(qftest.OUT, "doc")
os.makedirs(doc, exist_ok=True)
subprocess.run([qftest.GMSH_EXE, "-doc"], cwd=doc, stdout=subprocess.DEVNULL,
               stderr=subprocess.DEVNULL, stdin=subprocess.DEVNULL, timeout=120)
with open(os.path.join(doc, "opt_mesh.texi")) as f:
    texi = f.read()
check("13: QuadFlow" in texi and "Mesh.QuadflowMinQuality" in texi,
      "gmsh -doc: opt_mesh.texi documents 13: QuadFlow and Mesh.QuadflowMinQuality")
with open(os.path.join(doc, "commandline.texi")) as f:
    check("quadflow" in f.read(), "gmsh -doc: commandline.texi lists -algo quadflow")

# quadflow's own option through the API, .geo and the CLI
gmsh.initialize(readConfigFiles=False)
gmsh.option.setNumber("General.Terminal", 0)
check(gmsh.option.getNumber("Mesh.QuadflowMinQuality") == 0.0,
      "API: Mesh.QuadflowMinQuality defaults to 0")
gmsh.option.setNumber("Mesh.QuadflowMinQuality", 0.25)
check(gmsh.option.getNumber("Mesh.QuadflowMinQuality") == 0.25,
      "API: Mesh.QuadflowMinQuality can be set")
gmsh.finalize()

geo = os.path.join(qftest.OUT, "option.geo")
with open(geo, "w") as f:
    f.write('Mesh.QuadflowMinQuality = 0.125;\nPrintf("value=%g", Mesh.QuadflowMinQuality);\n')
rc, log = qftest.run_gmsh([geo, "-0"])
check("value=0.125" in log, ".geo: Mesh.QuadflowMinQuality can be set and read")
printer = os.path.join(qftest.OUT, "print_option.geo")
with open(printer, "w") as f:
    f.write('Printf("value=%g", Mesh.QuadflowMinQuality);\n')
rc, log = qftest.run_gmsh(["-setnumber", "Mesh.QuadflowMinQuality", "0.5", printer, "-0"])
check("value=0.5" in log, "-setnumber Mesh.QuadflowMinQuality 0.5 reaches the option")

rc, log = qftest.run_gmsh(["-setnumber", "Mesh.QuadflowParity", "7", printer, "-0"])
check(rc != 0 and "Mesh.QuadflowParity must be 0, 1, 2 or 3" in log,
      "an out-of-range Mesh.QuadflowParity is an error naming the valid values")

rc, log = qftest.run_gmsh(["-algo", "nonsense", "-0"])
check(rc != 0 and "Unknown mesh algorithm" in log, "-algo with an unknown name is an error")
qftest.finish()
