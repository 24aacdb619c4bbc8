// module.cpp — rlhost._core, the binding under the Python package rlhost.
#include <pybind11/stl.h>

#include "core.hpp"

PYBIND11_MODULE(_core, m) {
  namespace py = pybind11;
  using namespace rl::python;
  m.doc() = "rlhost's plugins through the host library (use the package rlhost, not this module)";
  bind_errors(m);
  m.def("set_plugin_path", &set_plugin_path, py::arg("extra"));
  m.def("search_path", [] { return registry().search_path(); });
  m.def("environments", [] {
    py::list ids;
    for (const auto& ref : registry().all())
      if (ref.descriptor->kind == RL_PLUGIN_ENVIRONMENT) ids.append(ref.descriptor->id);
    return ids;
  });
  m.def("param_names", [](const std::string& plugin) {
    const auto ref = registry().resolve(plugin, "", RL_PLUGIN_ENVIRONMENT);
    py::list names;
    for (size_t i = 0; i < ref.descriptor->param_count; ++i)
      names.append(ref.descriptor->params[i].name);
    return names;
  });
  bind_env(m);
  bind_vec_env(m);
  bind_run(m);
  bind_agent(m);
#ifdef RL_PY_HAVE_CAIRO
  bind_png(m);
#endif
}
