# quadflow_embed_patterns(<out.cpp>): writes a C++ source holding the text of every
# patterns/*.pat, so that quadflow needs no install path for its catalogue
# (builtin_patterns() in src/core/pattern_catalogue.cpp reads them). The file is rewritten
# only when a pattern changed, and editing a pattern re-runs CMake.
include(${CMAKE_CURRENT_LIST_DIR}/WriteIfChanged.cmake)

function(quadflow_embed_patterns out)
  get_filename_component(root ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/.. ABSOLUTE)
  file(GLOB files CONFIGURE_DEPENDS ${root}/patterns/*.pat)
  list(SORT files)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${files})
  set(body "")
  set(count 0)
  foreach(f ${files})
    get_filename_component(name ${f} NAME)
    file(READ ${f} text)
    string(FIND "${text}" ")qfpat\"" clash)
    if(NOT clash EQUAL -1)
      message(FATAL_ERROR "${f} contains the text ')qfpat\"', which ends the embedded string")
    endif()
    string(APPEND body "  {\"${name}\", R\"qfpat(${text})qfpat\"},\n")
    math(EXPR count "${count} + 1")
  endforeach()
  if(count EQUAL 0)
    set(body "  {nullptr, nullptr},\n")
  endif()
  set(content "// generated from patterns/ by cmake/EmbedPatterns.cmake, do not edit\n\
namespace quadflow {\nnamespace detail {\n\
struct EmbeddedPatternFile {\n  const char *name;\n  const char *text;\n};\n\
extern const EmbeddedPatternFile embedded_pattern_files[];\n\
extern const int embedded_pattern_file_count;\n\
const EmbeddedPatternFile embedded_pattern_files[] = {\n${body}};\n\
const int embedded_pattern_file_count = ${count};\n\
}  // namespace detail\n}  // namespace quadflow\n")
  quadflow_write_if_changed(${out} "${content}")
endfunction()
