// core.hpp — what the parts of the binding rlhost._core share: the registry
// of plugins, the Python errors, and Python values turned into parameters.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <rl/plugin.h>
#include <toml++/toml.h>

#include <rl/host/params.hpp>
#include <rl/host/registry.hpp>
#include <string>
#include <vector>

namespace rl::python {

namespace py = pybind11;

// The one registry of this process; its search path is the package's plugin
// folder (set at import by rlhost/__init__.py), RL_PLUGIN_PATH and the
// folders the host library adds.
host::Registry& registry();
void set_plugin_path(std::vector<std::string> extra);

// The Python classes of the host's errors (created by bind_errors):
// ScenarioError (a ValueError: a bad scenario, parameter or plugin id),
// PluginError (a RuntimeError: a plugin failed or broke the ABI) and
// ResetNeeded (a RuntimeError: step before reset or after the episode ended).
// CallOrderError (a RuntimeError): a call the instance's state does not
// allow (an agent's act outside an episode); its subclass ResetNeeded.
struct CallOrderError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
struct ResetNeeded : CallOrderError {
  using CallOrderError::CallOrderError;
};
void bind_errors(py::module_& m);

// A dict of Python values (bool, int, float, str, lists of them, lists of
// lists of numbers) as the plugin's parameters, checked by
// rl::host::build_params against its schema. Throws ScenarioError naming
// `who` and the key for a value of another type or one the schema refuses.
host::ParamSet plugin_params(const rl_plugin_descriptor_t& descriptor, const py::dict& params,
                             const std::string& who);

// The spaces as dicts for rlhost.spaces: {"kind": "discrete", "n": 4} or
// {"kind": "box", "shape": (3,), "low": array, "high": array}.
py::dict space_dict(const rl_space_t& space);
// Reads and checks the spaces of an environment.
void read_spaces(const rl_env_t& env, const std::string& who, rl_space_t& obs, rl_space_t& act);

// Converts an action for `space` into `out` (space.size doubles): an int for a
// discrete space (a Python int, a numpy integer or an integer array of shape
// () or (1,)), a real or integer array of the box's shape. Throws ValueError
// saying what was expected.
// `what` ("action", "observation") names the value in messages.
void read_value(py::handle value, const rl_space_t& space, double* out, const std::string& who,
                const std::string& what);
inline void read_action(py::handle action, const rl_space_t& space, double* out,
                        const std::string& who) {
  read_value(action, space, out, who, "action");
}
// "[0.1, -2]" or "3", for messages.
std::string value_text(const rl_space_t& space, const double* v);

void bind_env(py::module_& m);
void bind_vec_env(py::module_& m);
void bind_run(py::module_& m);
void bind_png(py::module_& m);
void bind_agent(py::module_& m);

}  // namespace rl::python
