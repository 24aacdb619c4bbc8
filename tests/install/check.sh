#!/usr/bin/env bash
# Installs the build into a temporary prefix and uses it as an author outside
# the tree would:
#   1. the README's plugin CMakeLists.txt and C++ agent, built with
#      find_package(rlplugin); the README's C plugin, built with pkg-config;
#   2. the installed rlhost runs them, finds its own plugins, and finds its
#      installed scenarios by name (a miss gets a "did you mean");
#   3. an out-of-tree Catch2 suite (tests/install/suite) on find_package(rlhost)
#      and rl::testing: scenario files as test cases, run_scenario, and the
#      conformance checks of an installed plugin.
# Usage: check.sh BUILD_DIR SOURCE_DIR [CXX_COMPILER [COMPILER_LAUNCHER]]
set -euo pipefail
build=$1
src=$2
cxx=${3:-c++}
launcher=${4:-}
work=$build/test_tmp/install
prefix=$work/prefix
rm -rf "$work"
mkdir -p "$work"
step() { echo "== $*"; }
fail() { echo "FAIL: $*" >&2; exit 1; }
cmake_args=(-DCMAKE_CXX_COMPILER="$cxx")
[ -n "$launcher" ] && cmake_args+=(-DCMAKE_CXX_COMPILER_LAUNCHER="$launcher")

step "cmake --install into $prefix"
cmake --install "$build" --prefix "$prefix" >/dev/null
for f in bin/rlhost share/rlhost/scenarios/tabular/lecture3x3-value-iteration.toml \
         share/rlhost/doc/README.md share/rlhost/doc/docs/check.md; do
  [ -f "$prefix/$f" ] || fail "cmake --install did not install $f"
done

# A fenced block of the README: the first "```LANG" block holding TEXT.
readme_block() {
  awk -v lang="$1" -v text="$2" '
    $0 == "```" lang { inside = 1; block = ""; next }
    inside && /^```/ { inside = 0; if (index(block, text)) { printf "%s", block; exit } next }
    inside { block = block $0 "\n" }' "$src/README.md"
}

step "the README's CMake snippet and C++ agent, against the installed SDK"
mkdir -p "$work/oot-src"
readme_block cmake 'find_package(rlplugin' > "$work/oot-src/CMakeLists.txt"
readme_block cpp 'RL_SDK_EXPORT' > "$work/oot-src/round_robin.cpp"
[ -s "$work/oot-src/CMakeLists.txt" ] && [ -s "$work/oot-src/round_robin.cpp" ] ||
  fail "README.md: no cmake block with find_package(rlplugin), or no cpp block with RL_SDK_EXPORT"
# Every link option the tree's own plugins get (cmake/RlPlugin.cmake) is in the snippet.
for opt in $(grep -o -- '-Wl,[^ )=]*' "$src/cmake/RlPlugin.cmake" | sort -u); do
  grep -q -- "$opt" "$work/oot-src/CMakeLists.txt" ||
    fail "README.md's plugin CMakeLists.txt lacks the link option $opt that rl_add_plugin uses"
done
cmake -S "$work/oot-src" -B "$work/oot" -DCMAKE_PREFIX_PATH="$prefix" "${cmake_args[@]}" >/dev/null
cmake --build "$work/oot" >/dev/null
# The snippet's link options: one exported symbol, no undefined ones left.
nm -D --defined-only "$work/oot/libround_robin.so" | grep -c ' [A-Za-z] ' | grep -qx 1 ||
  fail "libround_robin.so exports more than rl_plugin_entry"

step "the README's C plugin, with pkg-config"
export PKG_CONFIG_PATH=$prefix/lib/pkgconfig:$prefix/share/pkgconfig:${PKG_CONFIG_PATH:-}
for d in "$prefix"/lib/*/pkgconfig; do PKG_CONFIG_PATH=$d:$PKG_CONFIG_PATH; done
readme_block c 'rl_plugin_entry' > "$work/c_random.c"
pkg-config --atleast-version=1.1 rlplugin || fail "pkg-config: rlplugin older than 1.1"
(cd "$work" && cc -std=c99 -Wall -Wextra -pedantic -Werror -fPIC -shared -fvisibility=hidden \
  $(pkg-config --cflags rlplugin) c_random.c -o "$work/oot/libc_random_pc.so")

step "the installed rlhost runs them and finds its own plugins"
cat > "$work/s.toml" <<'TOML'
name = "out-of-tree"
[env]
plugin = "gridworld"
[env.params]
preset = "lecture3x3"
[agent]
plugin = "round_robin"
[train]
episodes = 3
max_steps_per_episode = 10
[eval]
episodes = 2
max_steps_per_episode = 10
[expect]
"eval.mean_length" = { min = 1 }
TOML
unset RL_PLUGIN_PATH
"$prefix/bin/rlhost" list > "$work/list.txt"
grep -q "^gridworld .*$prefix/lib.*/rlhost/plugins/librl_gridworld.so" "$work/list.txt" ||
  fail "the installed rlhost does not list its installed gridworld: $(cat "$work/list.txt")"
if grep -q "$build/plugins" "$work/list.txt"; then fail "the installed rlhost lists the build's plugins"; fi
"$prefix/bin/rlhost" --plugin-path "$work/oot" run "$work/s.toml" --quiet --out "$work/run1"
"$prefix/bin/rlhost" run "$work/s.toml" --quiet --out "$work/run2" --agent "$work/oot/libc_random_pc.so"

step "rlhost run NAME finds an installed scenario"
cd "$work"
for name in lecture3x3-value-iteration tabular/lecture3x3-value-iteration \
            tabular/lecture3x3-value-iteration.toml; do
  "$prefix/bin/rlhost" run "$name" --quiet --out "$work/by-name" ||
    fail "rlhost run $name did not run the installed scenario"
  grep -q '"scenario": *"lecture3x3-value-iteration"' "$work/by-name/summary.json" ||
    fail "rlhost run $name ran something else"
done
set +e
out=$("$prefix/bin/rlhost" run lecture3x3-value-iteratoin --quiet 2>&1)
status=$?
set -e
[ $status -eq 2 ] || fail "a misspelt scenario name exits $status, not 2: $out"
echo "$out" | grep -q "did you mean 'lecture3x3-value-iteration'" ||
  fail "a misspelt scenario name gets no suggestion: $out"
echo "$out" | grep -q "$prefix/share/rlhost/scenarios" ||
  fail "a misspelt scenario name does not say where it looked: $out"

step "find_package(rlhost) without Catch2: rl::host, and no testing component"
mkdir -p "$work/no-catch-src"
cat > "$work/no-catch-src/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.25)
project(no_catch LANGUAGES CXX)
find_package(rlhost 0.1 REQUIRED)
if(NOT TARGET rl::host OR NOT TARGET rl::conformance OR TARGET rl::testing OR rlhost_testing_FOUND)
  message(FATAL_ERROR "without Catch2: expected rl::host and rl::conformance only")
endif()
find_package(rlhost 0.1 COMPONENTS testing)
if(rlhost_FOUND)
  message(FATAL_ERROR "without Catch2, the testing component was found")
endif()
CMAKE
cmake -S "$work/no-catch-src" -B "$work/no-catch" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_DISABLE_FIND_PACKAGE_Catch2=ON "${cmake_args[@]}" >/dev/null

step "an out-of-tree Catch2 suite on find_package(rlhost)"
mkdir -p "$work/suite-scenarios/pass" "$work/suite-scenarios/fail"
cp "$prefix"/share/rlhost/scenarios/tabular/lecture3x3-{value,policy}-iteration.toml \
   "$work/suite-scenarios/pass/"
# The same plan, cut to 3 steps an episode: it cannot reach the target.
sed 's/^max_steps_per_episode = 20$/max_steps_per_episode = 3/' \
  "$work/suite-scenarios/pass/lecture3x3-value-iteration.toml" > "$work/suite-scenarios/fail/too-short.toml"
cmake -S "$src/tests/install/suite" -B "$work/suite" -DCMAKE_PREFIX_PATH="$prefix" \
  -DSCENARIOS="$work/suite-scenarios" "${cmake_args[@]}" >/dev/null
cmake --build "$work/suite" >/dev/null
# (Catch2 v2 exits with the number of test cases listed.)
"$work/suite/scenario_suite" --list-test-names-only > "$work/suite-tests.txt" || true
for t in "scenario: lecture3x3-value-iteration.toml" "scenario: lecture3x3-policy-iteration.toml" \
         "failing scenario: too-short.toml" "conformance: librl_gridworld.so"; do
  grep -qxF "$t" "$work/suite-tests.txt" || fail "the suite has no test case '$t'"
done
"$work/suite/scenario_suite" > "$work/suite.txt" 2>&1 || { cat "$work/suite.txt"; fail "the suite failed"; }
tail -n 3 "$work/suite.txt"
# Each conformance line is a section: many assertions, none failed.
"$work/suite/scenario_suite" "conformance: librl_gridworld.so" -s 2>&1 |
  grep -c 'PASS \[gridworld\]' | { read -r n; [ "$n" -ge 10 ] || fail "only $n gridworld PASS sections"; }
step "the README's Catch2 suite compiles against the installed headers"
readme_block cpp 'RL_TESTING_SCENARIOS' > "$work/readme_suite.cpp"
[ -s "$work/readme_suite.cpp" ] || fail "README.md: no cpp block with RL_TESTING_SCENARIOS"
"$cxx" -std=c++20 -Wall -Wextra -Werror -fsyntax-only -I"$prefix/include" \
  -DRLHOST_PLUGIN_DIR="\"$prefix/lib/rlhost/plugins\"" "$work/readme_suite.cpp"
echo "installed: plugins built against the SDK ran, scenarios found by name, the Catch2 suite passed"
