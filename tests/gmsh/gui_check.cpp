// Reads back the GUI's 2D algorithm list (Tools > Options > Mesh > General) under a real
// FLTK window: the row "QuadFlow" exists, Mesh.Algorithm = 13 selects it (Options.cpp's map),
// and selecting it sets Mesh.Algorithm = 13 (optionWindow.cpp's map).
// Exit code 0 when all holds; prints what it found.
#include <cstdio>
#include <cstring>
#include <string>

#include <FL/Fl_Choice.H>

#include "FlGui.h"
#include "gmsh.h"
#include "optionWindow.h"

int main(int argc, char **argv)
{
  gmsh::initialize(argc, argv);
  gmsh::fltk::initialize();
  Fl_Choice *choice = FlGui::instance()->options->mesh.choice[2];
  int failures = 0;

  // every row, and the one named QuadFlow
  int row = -1;
  for(int i = 0; i < choice->size() - 1; i++) {
    const char *label = choice->menu()[i].label();
    std::printf("row %d: %s\n", i, label ? label : "(null)");
    if(label && std::string(label) == "QuadFlow") row = i;
  }
  if(row < 0) {
    std::printf("FAIL: no row named QuadFlow\n");
    return 1;
  }

  // option -> row
  gmsh::option::setNumber("Mesh.Algorithm", 13);
  std::printf("Mesh.Algorithm = 13 selects row %d (%s)\n", choice->value(),
              choice->text() ? choice->text() : "(null)");
  if(choice->value() != row) failures++;

  // row -> option: select another row, then QuadFlow, as a user would
  gmsh::option::setNumber("Mesh.Algorithm", 6);
  if(choice->value() == row) failures++;
  choice->value(row);
  choice->do_callback();
  double algo = 0;
  gmsh::option::getNumber("Mesh.Algorithm", algo);
  std::printf("selecting row %d sets Mesh.Algorithm = %g\n", row, algo);
  if(algo != 13) failures++;

  gmsh::finalize();
  std::printf(failures ? "FAIL\n" : "OK\n");
  return failures ? 1 : 0;
}
