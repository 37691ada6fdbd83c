// The lumbricus Python extension (_core): one registration per concept, and the errors.
#include "common.hpp"

namespace lumbricus::python {

void bind_errors(py::module_& m) {
  // ValueError subclass carrying the parameter's name; SimulationError carrying the time.
  // Never destroyed: the types outlive the interpreter's teardown of this module.
  static PyObject* const invalid = PyErr_NewExceptionWithDoc(
      "lumbricus.InvalidParameter",
      "A parameter broke a rule (C++ lumbricus::invalid_parameter); .parameter names it.",
      PyExc_ValueError, nullptr);
  static PyObject* const simulation = PyErr_NewExceptionWithDoc(
      "lumbricus.SimulationError",
      "A simulation could not go on (C++ lumbricus::simulation_error): non-finite state, "
      "attitude singularity, step size underflow; .time is when [s].",
      PyExc_RuntimeError, nullptr);
  m.attr("InvalidParameter") = py::handle(invalid);
  m.attr("SimulationError") = py::handle(simulation);
  py::register_exception_translator([](std::exception_ptr p) {
    auto raise = [](PyObject* type, const char* what, const char* attr, const py::object& value) {
      py::object e = py::handle(type)(what);
      e.attr(attr) = value;
      PyErr_SetObject(type, e.ptr());
    };
    try {
      if (p) std::rethrow_exception(p);
    } catch (const invalid_parameter& e) {
      raise(invalid, e.what(), "parameter", py::str(e.parameter()));
    } catch (const simulation_error& e) {
      raise(simulation, e.what(), "time", py::float_(e.time()));
    }
  });
}

}  // namespace lumbricus::python

PYBIND11_MODULE(_core, m) {
  using namespace lumbricus::python;
  m.doc() = "lumbricus C++ core (import lumbricus, not this module).";
  bind_errors(m);
  bind_vehicle(m);
  bind_model(m);
  bind_simulate(m);
  bind_analysis(m);
  bind_control(m);
  bind_gait(m);
  bind_multimode(m);
  bind_realtime(m);
}
