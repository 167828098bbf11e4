// harmonav._core: the C++ library as a Python extension module.
#include "common.hpp"
#include "harmonav/error.hpp"

namespace py = pybind11;

namespace harmonav::python {
void bind_optim(py::module_& m);   // bind_optim.cpp
void bind_design(py::module_& m);  // bind_design.cpp
void bind_vision(py::module_& m);
void bind_robot(py::module_& m);
void bind_nav(py::module_& m);
void bind_mcap(py::module_& m);  // bind_mcap.cpp
}  // namespace harmonav::python

PYBIND11_MODULE(_core, m) {
  m.doc() = "harmonav's C++ core: fuzzy systems, adaptive fuzzy control, plants and simulation";
  m.attr("__version__") = HARMONAV_MODULE_VERSION;

  // harmonav::ConfigError -> harmonav.ConfigError (a ValueError) with .field and .source
  static py::handle config_error = py::exception<harmonav::ConfigError>(m, "ConfigError", PyExc_ValueError).release();
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const harmonav::ConfigError& e) {
      py::object exc = py::reinterpret_borrow<py::object>(config_error)(e.what());
      exc.attr("field") = e.field();
      exc.attr("source") = e.source();
      PyErr_SetObject(config_error.ptr(), exc.ptr());
    }
  });

  auto fuzzy = m.def_submodule("fuzzy", "Membership functions, fuzzy partitions and Takagi-Sugeno systems (eq. 7)");
  harmonav::python::bind_fuzzy(fuzzy);
  auto control = m.def_submodule("control", "The stable adaptive fuzzy tracking controller (eq. 3-9)");
  harmonav::python::bind_control(control);
  auto sim = m.def_submodule("sim", "Plants, references, RK4 and the candidate controller simulation (Algorithm 1)");
  harmonav::python::bind_sim(sim);
  auto optim = m.def_submodule("optim", "Harmony search (HS, IHS, DyHS), GA and PSO behind a batch Problem");
  harmonav::python::bind_optim(optim);
  auto design =
      m.def_submodule("design", "Harmony encoding of controllers and the strategies BA, HASBA-Con, HASBA-Pref");
  harmonav::python::bind_design(design);
  auto protocol = m.def_submodule("protocol", "The wire protocol to the robot base: the firmware's own codec");
  harmonav::python::bind_protocol(protocol);
  auto vision = m.def_submodule("vision", "Algorithm 2, the image-plane planner and camera models (eq. 20-22)");
  harmonav::python::bind_vision(vision);
  auto robot = m.def_submodule("robot", "Wheel speeds (eq. 24, Algorithm 3) and encoder odometry (eq. 25)");
  harmonav::python::bind_robot(robot);
  auto nav = m.def_submodule("nav", "Worlds, the simulated camera and the navigation loop");
  harmonav::python::bind_nav(nav);
  auto mcap = m.def_submodule("mcap", "MCAP files with ROS 2 messages: the writer and navigation run logs");
  harmonav::python::bind_mcap(mcap);
}
