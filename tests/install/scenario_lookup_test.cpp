// rlhost run NAME: a file first, then an installed scenario by its path in
// the installed folder or its unique file name (host/cli/scenario_lookup.cpp).
#include "scenario_lookup.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <rl/host/errors.hpp>

namespace fs = std::filesystem;
using rl::cli::find_scenario;

namespace {

// An installed folder: a/x.toml, b/x.toml, a/y.toml, full/z.toml; one per
// test case (ctest runs them in parallel).
std::string installed(const std::string& name) {
  const fs::path dir = fs::path(RL_BUILD_DIR) / "test_tmp" / "scenario_lookup" / name;
  fs::remove_all(dir);
  for (const char* f : {"a/x.toml", "b/x.toml", "a/y.toml", "full/z.toml"}) {
    fs::create_directories((dir / f).parent_path());
    std::ofstream(dir / f) << "name = \"" << f << "\"\n";
  }
  return dir.string();
}

std::string error_of(const std::string& arg, const std::string& dir) {
  try {
    find_scenario(arg, dir);
  } catch (const rl::host::UsageError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("scenario lookup: an existing file is taken as it is", "[lookup]") {
  const std::string dir = installed("file");
  const std::string file = dir + "/a/y.toml";
  CHECK(find_scenario(file, dir) == file);
  CHECK(find_scenario(file, "") == file);
  CHECK_THAT(error_of(dir + "/a", dir), Catch::Contains("is not a file"));
}

TEST_CASE("scenario lookup: by path in the installed folder or by unique file name", "[lookup]") {
  const std::string dir = installed("name");
  CHECK(find_scenario("a/x", dir) == dir + "/a/x.toml");
  CHECK(find_scenario("b/x.toml", dir) == dir + "/b/x.toml");
  CHECK(find_scenario("y", dir) == dir + "/a/y.toml");
  CHECK(find_scenario("y.toml", dir) == dir + "/a/y.toml");
  CHECK(find_scenario("z", dir) == dir + "/full/z.toml");
}

TEST_CASE("scenario lookup: an ambiguous name, a miss, no installed folder", "[lookup]") {
  const std::string dir = installed("errors");
  CHECK_THAT(error_of("x", dir), Catch::Contains("'x' is ambiguous: a/x, b/x") &&
                                     Catch::Contains("give the folder too"));
  CHECK_THAT(error_of("a/yy", dir),
             Catch::Contains("did you mean 'a/y'?") && Catch::Contains("4 installed in " + dir));
  CHECK_THAT(error_of("qqqqqqqq", dir), !Catch::Contains("did you mean"));
  CHECK_THAT(error_of("y", ""), Catch::Contains("scenario file 'y' does not exist") &&
                                    Catch::Contains("no installed scenarios"));
}
