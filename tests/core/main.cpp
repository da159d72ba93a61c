// The Catch2 runner of the core tests.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
