// Which file `rlhost run SCENARIO` means: a path, or the name of an
// installed scenario (PREFIX/share/rlhost/scenarios for PREFIX/bin/rlhost).
#pragma once

#include <string>

namespace rl::cli {

// The installed scenarios' folder beside this executable's prefix, or ""
// when there is none (e.g. for build/bin/rlhost).
std::string installed_scenario_dir();

// `arg` when it names an existing file. Otherwise the scenario of that name
// in `installed_dir`: its path there without ".toml"
// ("tabular/lecture3x3-value-iteration"), or its file name alone when that is
// unique ("lecture3x3-value-iteration"), ".toml" being optional. Throws
// UsageError on a miss (with the closest name) or an ambiguous name.
std::string find_scenario(const std::string& arg, const std::string& installed_dir);
inline std::string find_scenario(const std::string& arg) {
  return find_scenario(arg, installed_scenario_dir());
}

}  // namespace rl::cli
