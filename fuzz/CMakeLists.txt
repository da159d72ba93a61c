# libFuzzer targets of the core (clang's -fsanitize=fuzzer, with ASan and UBSan from the
# top level): the pattern-file reader, the parity solver, the chord quantizer.
# tests/sanitize.sh builds them with -DQUADFLOW_FUZZ=ON and runs each for a bounded time.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "QUADFLOW_FUZZ needs clang (CMAKE_CXX_COMPILER=clang++): libFuzzer is clang's")
endif()
foreach(target pattern_reader parity_solver chord_quantizer)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE quadflow_core)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
