// errors.cpp — the host's errors as Python exceptions.
#include <rl/host/errors.hpp>
#include <rl/host/runner.hpp>

#include "core.hpp"

namespace rl::python {

void bind_errors(py::module_& m) {
  static py::exception<host::UsageError> scenario(m, "ScenarioError", PyExc_ValueError);
  static py::exception<host::PluginError> plugin(m, "PluginError", PyExc_RuntimeError);
  static py::exception<CallOrderError> call_order(m, "CallOrderError", PyExc_RuntimeError);
  static py::exception<ResetNeeded> reset_needed(m, "ResetNeeded", call_order.ptr());
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const host::UsageError& e) {
      PyErr_SetString(scenario.ptr(), e.what());
    } catch (const host::PluginError& e) {
      PyErr_SetString(plugin.ptr(), e.what());
    } catch (const ResetNeeded& e) {
      PyErr_SetString(reset_needed.ptr(), e.what());
    } catch (const CallOrderError& e) {
      PyErr_SetString(call_order.ptr(), e.what());
    } catch (const host::Halted& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });
}

}  // namespace rl::python
