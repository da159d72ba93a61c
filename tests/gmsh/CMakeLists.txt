# End-to-end tests of Gmsh with quadflow compiled in, on models of the Gmsh source's
# benchmarks/ folder and on geometry built with OpenCASCADE in .geo files.
# Debian's interpreter when there is one: the tests need only the standard library and gmsh.py
find_program(QUADFLOW_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT QUADFLOW_PYTHON)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  set(QUADFLOW_PYTHON ${Python3_EXECUTABLE})
endif()

set(out ${CMAKE_CURRENT_BINARY_DIR}/out)
file(MAKE_DIRECTORY ${out})
set(test_env
  GMSH_EXE=${QUADFLOW_GMSH_EXECUTABLE}
  GMSH_PYDIR=${QUADFLOW_GMSH_BINARY_DIR}
  GMSH_BENCHMARKS=${QUADFLOW_GMSH_SOURCE_DIR}/benchmarks
  QUADFLOW_TEST_OUT=${out}
  PYTHONDONTWRITEBYTECODE=1)

function(quadflow_gmsh_test name script)
  add_test(NAME "gmsh: ${name}"
    COMMAND ${QUADFLOW_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${ARGN}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties("gmsh: ${name}" PROPERTIES ENVIRONMENT "${test_env}" TIMEOUT 1200)
endfunction()

# the CLI on real CAD models, STEP and BREP; periodic_u_cst and cylinder have periodic faces
foreach(model
    step/mambo_s34.step
    step/periodic_u_cst.step
    step/cube_filet.stp
    step/part.step
    brep/cylinder.brep
    brep/test_11551.brep
    occ/TrimmedSurface.brep
    # PoP + Blossom crashed Gmsh 4.13.1 on this cone (a quad on two identical triangles)
    statreport/Cone_1.brep
    # Blossom's perfect matching fails on this torus: quadflow falls back, exit code 0
    statreport/Torus_1.brep)
  quadflow_gmsh_test("cli ${model}" test_cli_model.py ${model})
endforeach()

# all-quad on OpenCASCADE shapes (seams, poles, an apex, holes, fillets) and real models,
# meshed one after the other in one process; at 2% of the diagonal, the models that kept
# triangles before the cone pattern (Cone_1, ellipses) and the sliver pattern (U_Joint_2)
quadflow_gmsh_test("all quad" test_all_quad.py
  brep/cylinder.brep step/cube_filet.stp statreport/Torus_1.brep step/mambo_s34.step
  step/part.step brep/test_11551.brep statreport/Cone_1.brep@0.02 occ/ellipses.brep@0.02
  step/U_Joint_2.stp@0.02)
quadflow_gmsh_test("winslow smoothing" test_smoothing.py step/mambo_s34.step)
quadflow_gmsh_test("polish" test_polish.py step/mambo_s34.step step/part.step)
quadflow_gmsh_test("topology" test_topology.py step/mambo_s34.step step/part.step)
quadflow_gmsh_test("subdivide" test_subdivide.py step/mambo_s34.step
                   occ/CylinderInnerLoopCrossingSeam.brep)
quadflow_gmsh_test("time budget" test_time_budget.py step/part.step)
quadflow_gmsh_test("reproducible" test_reproducible.py occ_large/simple_plane.brep 8)
quadflow_gmsh_test("threads" test_threads.py step/cube_filet.stp brep/cylinder.brep
                   step/mambo_s34.step step/part.step)
# every CAD file of the Gmsh benchmarks, each in its own gmsh process with a time limit,
# against the outcomes recorded in sweep_expected.csv (two files at a time)
quadflow_gmsh_test("sweep of the benchmark CAD files" test_sweep.py --timeout 300)
set_tests_properties("gmsh: sweep of the benchmark CAD files" PROPERTIES TIMEOUT 3600
  PROCESSORS 2)
# the same with two threads per gmsh process (-nt 2), one file at a time: same outcomes, and
# the same meshes byte for byte as the one-thread sweep's (run first)
quadflow_gmsh_test("sweep of the benchmark CAD files, 2 threads" test_sweep.py --threads 2
  --same-as 1 --jobs 1 --timeout 300)
set_tests_properties("gmsh: sweep of the benchmark CAD files, 2 threads" PROPERTIES
  TIMEOUT 3600 PROCESSORS 2 DEPENDS "gmsh: sweep of the benchmark CAD files")
quadflow_gmsh_test("python api" test_python_api.py)
quadflow_gmsh_test("geo per surface" test_geo_per_surface.py)
quadflow_gmsh_test("registration" test_registration.py)
quadflow_gmsh_test("bad input" test_bad_input.py)
quadflow_gmsh_test("parity pass" test_parity.py)
quadflow_gmsh_test("parity repair" test_parity_repair.py)
quadflow_gmsh_test("kept triangles named" test_kept_triangles.py)
quadflow_gmsh_test("unguided curves" test_unguided_curves.py)
# what each Mesh.Quadflow* option changes, end to end
quadflow_gmsh_test("options" test_options.py)
quadflow_gmsh_test("parity periodic" test_parity_periodic.py)
quadflow_gmsh_test("thin bands" test_thin_bands.py)
quadflow_gmsh_test("algorithm names" test_algorithm_names.py)
quadflow_gmsh_test("readme examples" test_examples.py)
# benchmarks/compare.py: every method on two small models, a corrupt and a missing file, and a
# time limit shorter than any run
quadflow_gmsh_test("benchmark harness" test_benchmark.py brep/cylinder.brep step/cube_filet.stp)

# the GUI's algorithm list, read back from the FLTK widget under a virtual X server
find_program(XVFB_RUN xvfb-run REQUIRED)
add_test(NAME "gmsh: gui algorithm list"
  COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24"
          ${QUADFLOW_GMSH_BINARY_DIR}/quadflow_gui_check)
set_tests_properties("gmsh: gui algorithm list" PROPERTIES TIMEOUT 300
  FAIL_REGULAR_EXPRESSION "FAIL")
# quad patterns on plates built with OpenCASCADE (one per kind of pattern), a filleted box
# and a MAMBO model
quadflow_gmsh_test("patterns" test_patterns.py step/mambo_s34.step)

# Gmsh's own test suite (what its ENABLE_TESTS runs: 388 .geo files with -3) against this
# patched build, then quadflow on the 96 .geo files of its tutorials and examples
# (test_gmsh_suite.py says what each checks); each runs two files at a time
set(suites
  "Gmsh's own suite (tutorials, examples, benchmarks .geo files, -3) passes patched=gmsh"
  "quadflow on Gmsh's tutorials and examples: exit 0, no error, all-quad where the settings allow=quadflow")
foreach(suite ${suites})
  string(REGEX MATCH "^(.*)=([a-z]+)$" _ "${suite}")
  quadflow_gmsh_test("${CMAKE_MATCH_1}" test_gmsh_suite.py ${CMAKE_MATCH_2})
  set_property(TEST "gmsh: ${CMAKE_MATCH_1}" PROPERTY PROCESSORS 2)
  set_property(TEST "gmsh: ${CMAKE_MATCH_1}" PROPERTY TIMEOUT 2400)
endforeach()
