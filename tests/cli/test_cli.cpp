#include <catch2/catch.hpp>

#include <cstdio>
#include <string>

TEST_CASE("placeholder cli", "[cli]") { CHECK(std::string(BENDERLAB_CLI).size() > 0); }
