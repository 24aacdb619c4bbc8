// params.cpp — Python values as scenario parameters, spaces as dicts, and
// actions from Python checked against their space.
#include <cmath>
#include <memory>
#include <rl/host/errors.hpp>
#include <rl/host/spaces.hpp>
#include <rl/host/status.hpp>
#include <sstream>

#include "core.hpp"

namespace rl::python {

namespace {

std::unique_ptr<host::Registry> g_registry;
std::vector<std::string> g_extra;

std::string type_name(py::handle v) { return py::str(py::type::of(v).attr("__name__")); }

// One value: bool before int (a bool is an int in Python).
void insert(toml::array* into_array, toml::table* into_table, const std::string& key, py::handle v,
            const std::string& who) {
  auto put = [&](auto&& node) {
    if (into_array)
      into_array->push_back(std::forward<decltype(node)>(node));
    else
      into_table->insert_or_assign(key, std::forward<decltype(node)>(node));
  };
  if (py::isinstance<py::bool_>(v)) {
    put(v.cast<bool>());
  } else if (py::isinstance<py::int_>(v) || py::hasattr(v, "__index__")) {
    if (py::hasattr(v, "dtype") && std::string(py::str(v.attr("dtype").attr("kind"))) == "b") {
      put(v.cast<bool>());
      return;
    }
    const py::int_ i = py::reinterpret_steal<py::int_>(PyNumber_Index(v.ptr()));
    int overflow = 0;
    const long long x = PyLong_AsLongLongAndOverflow(i.ptr(), &overflow);
    if (overflow != 0)
      throw host::UsageError(who + ": parameter '" + key + "' = " + std::string(py::str(v)) +
                             " does not fit in a 64-bit integer");
    put(static_cast<int64_t>(x));
  } else if (py::isinstance<py::float_>(v) ||
             (py::hasattr(v, "dtype") && py::hasattr(v, "shape") &&
              std::string(py::str(v.attr("dtype").attr("kind"))) == "f" &&
              py::len(v.attr("shape")) == 0)) {
    const double x = PyFloat_AsDouble(v.ptr());
    if (PyErr_Occurred()) {
      PyErr_Clear();
      throw host::UsageError(who + ": parameter '" + key + "' = " + std::string(py::str(v)) +
                             " is not a number");
    }
    put(x);
  } else if (py::isinstance<py::str>(v)) {
    put(v.cast<std::string>());
  } else if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v) ||
             py::hasattr(v, "tolist")) {
    py::object seq = py::reinterpret_borrow<py::object>(v);
    if (!py::isinstance<py::list>(v) && !py::isinstance<py::tuple>(v)) {
      seq = v.attr("tolist")();  // a numpy value: plain Python values
      if (!py::isinstance<py::list>(seq) && !py::isinstance<py::tuple>(seq)) {
        if (py::hasattr(seq, "tolist"))
          throw host::UsageError(who + ": parameter '" + key + "' has a value of type " +
                                 type_name(v) +
                                 "; allowed are bool, int, float, str and lists of them");
        insert(into_array, into_table, key, seq, who);
        return;
      }
    }
    toml::array a;
    for (py::handle item : seq) insert(&a, nullptr, key, item, who);
    put(std::move(a));
  } else {
    throw host::UsageError(who + ": parameter '" + key + "' has a value of type " + type_name(v) +
                           "; allowed are bool, int, float, str and lists of them");
  }
}

}  // namespace

host::Registry& registry() {
  if (!g_registry) g_registry = std::make_unique<host::Registry>(g_extra);
  return *g_registry;
}

void set_plugin_path(std::vector<std::string> extra) {
  g_extra = std::move(extra);
  g_registry.reset();
}

host::ParamSet plugin_params(const rl_plugin_descriptor_t& descriptor, const py::dict& params,
                             const std::string& who) {
  toml::table t;
  for (auto [k, v] : params) {
    if (!py::isinstance<py::str>(k))
      throw host::UsageError(who + ": a parameter name must be a string, not " + type_name(k));
    insert(nullptr, &t, k.cast<std::string>(), v, who);
  }
  try {
    return host::build_params(descriptor, &t, "params", who);
  } catch (const host::UsageError& e) {
    // build_params says "(set on the command line)" of values that did not
    // come from a file; these came from Python.
    std::string message = e.what();
    const std::string cli = " (set on the command line)";
    for (size_t at; (at = message.find(cli)) != std::string::npos;) message.erase(at, cli.size());
    throw host::UsageError(message);
  }
}

py::dict space_dict(const rl_space_t& s) {
  py::dict d;
  if (s.kind == RL_SPACE_DISCRETE) {
    d["kind"] = "discrete";
    d["n"] = s.n;
    return d;
  }
  std::vector<py::ssize_t> shape(s.shape, s.shape + s.rank);
  py::array_t<double> low(shape), high(shape);
  std::copy(s.low, s.low + s.size, low.mutable_data());
  std::copy(s.high, s.high + s.size, high.mutable_data());
  d["kind"] = "box";
  d["shape"] = py::tuple(py::cast(shape));
  d["low"] = low;
  d["high"] = high;
  return d;
}

void read_spaces(const rl_env_t& env, const std::string& who, rl_space_t& obs, rl_space_t& act) {
  rl_error_t err{};
  host::require_ok(env.observation_space(&env, &obs, &err), err, who, "observation_space");
  host::require_ok(env.action_space(&env, &act, &err), err, who, "action_space");
  host::validate_space(obs, who, "observation");
  host::validate_space(act, who, "action");
}

std::string value_text(const rl_space_t& s, const double* v) {
  std::ostringstream out;
  if (s.kind == RL_SPACE_DISCRETE) {
    out << v[0];
    return out.str();
  }
  out << "[";
  for (uint64_t i = 0; i < s.size; ++i) out << (i ? ", " : "") << v[i];
  out << "]";
  return out.str();
}

void read_value(py::handle action, const rl_space_t& space, double* out, const std::string& who,
                const std::string& what) {
  const std::string allowed = host::describe_space(space);
  if (space.kind == RL_SPACE_DISCRETE) {
    // The common case first: a Python int.
    if (PyLong_CheckExact(action.ptr())) {
      int overflow = 0;
      const long long a = PyLong_AsLongLongAndOverflow(action.ptr(), &overflow);
      if (overflow != 0 || a < 0 || static_cast<unsigned long long>(a) >= space.n)
        throw py::value_error(who + ": " + what + " " + std::string(py::str(action)) +
                              " is outside the " + what + " space " + allowed);
      out[0] = static_cast<double>(a);
      return;
    }
  }
  if (PyBool_Check(action.ptr()))
    throw py::value_error(who + ": the " + what + " is a bool; the " + what + " space is " +
                          allowed);
  py::array a;
  try {
    a = py::array::ensure(action);
  } catch (const py::error_already_set&) {
  }
  if (!a || (a.dtype().kind() == 'O'))
    throw py::value_error(who + ": cannot read an " + what + " from a value of type " +
                          std::string(py::str(py::type::of(action).attr("__name__"))) + "; the " +
                          what + " space is " + allowed);
  const char kind = a.dtype().kind();
  std::string shape_text = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i)
    shape_text += (i ? ", " : "") + std::to_string(a.shape(i));
  shape_text += a.ndim() == 1 ? ",)" : ")";
  if (space.kind == RL_SPACE_DISCRETE) {
    if (kind != 'i' && kind != 'u')
      throw py::value_error(who + ": the " + what + " has dtype " +
                            std::string(py::str(a.dtype())) + "; a discrete " + what +
                            " is an integer (" + what + " space " + allowed + ")");
    if (!(a.ndim() == 0 || (a.ndim() == 1 && a.shape(0) == 1)))
      throw py::value_error(who + ": the " + what + " has shape " + shape_text + "; a discrete " +
                            what + " is one integer (" + what + " space " + allowed + ")");
    const py::object v = a.attr("item")();
    int overflow = 0;
    const long long x = PyLong_AsLongLongAndOverflow(v.ptr(), &overflow);
    if (overflow != 0 || x < 0 || static_cast<unsigned long long>(x) >= space.n)
      throw py::value_error(who + ": " + what + " " + std::string(py::str(v)) + " is outside the " +
                            what + " space " + allowed);
    out[0] = static_cast<double>(x);
    return;
  }
  if (kind != 'f' && kind != 'i' && kind != 'u')
    throw py::value_error(who + ": the " + what + " has dtype " + std::string(py::str(a.dtype())) +
                          "; the " + what + " space " + allowed + " takes real numbers");
  bool same = static_cast<uint32_t>(a.ndim()) == space.rank;
  for (uint32_t i = 0; same && i < space.rank; ++i)
    same = static_cast<uint64_t>(a.shape(i)) == space.shape[i];
  if (!same) {
    std::string want = "(";
    for (uint32_t i = 0; i < space.rank; ++i)
      want += (i ? ", " : "") + std::to_string(space.shape[i]);
    want += space.rank == 1 ? ",)" : ")";
    throw py::value_error(who + ": the " + what + " has shape " + shape_text + ", the " + what +
                          " space " + allowed + " needs shape " + want);
  }
  const auto d = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  std::copy(d.data(), d.data() + space.size, out);
  if (!rl_space_contains(&space, out))
    throw py::value_error(who + ": " + what + " " + value_text(space, out) + " is outside the " +
                          what + " space " + allowed);
}

}  // namespace rl::python
