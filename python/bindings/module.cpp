// harmonav._core: the C++ library as a Python extension module.
#include <pybind11/eval.h>

#include "common.hpp"
#include "harmonav/error.hpp"
#include "harmonav/json.hpp"

namespace py = pybind11;

namespace harmonav::python {
void bind_optim(py::module_& m);   // bind_optim.cpp
void bind_design(py::module_& m);  // bind_design.cpp
void bind_vision(py::module_& m);
void bind_robot(py::module_& m);
void bind_nav(py::module_& m);
void bind_nav_platform(py::module_& m);  // bind_nav_platform.cpp
void bind_mcap(py::module_& m);          // bind_mcap.cpp
}  // namespace harmonav::python

PYBIND11_MODULE(_core, m) {
  m.doc() = "harmonav's C++ core: fuzzy systems, adaptive fuzzy control, plants and simulation";
  m.attr("__version__") = HARMONAV_MODULE_VERSION;

  // harmonav::ConfigError -> harmonav.ConfigError (a ValueError) with .field, .message and .source, the same
  // class whether raised from C++ or from Python.
  py::dict scope;
  scope["__builtins__"] = py::module_::import("builtins");
  scope["__name__"] = "harmonav._core";
  py::exec(R"py(
import re as _re

_FIELD = _re.compile(r"^([A-Za-z_][A-Za-z0-9_]*(?:\[[0-9]+\])*(?:\.[A-Za-z_][A-Za-z0-9_]*(?:\[[0-9]+\])*)*): (.*)$", _re.S)

class ConfigError(ValueError):
    """A bad setting, parameter or file: ``field`` names what was wrong (``"inputs[0].gain"``),
    ``message`` what is wrong with it, ``source`` the file it came from ("" if none).

    ``ConfigError(field, message, source=...)`` as in C++; ``ConfigError("field: message")``
    takes the field from the text when it starts with a field name. ``str()`` is
    ``"source: field: message"``.
    """

    def __init__(self, field, message=None, *, source=""):
        field, source = str(field), str(source or "")
        if message is None:
            m = _FIELD.match(field)
            field, message = (m.group(1), m.group(2)) if m else ("", field)
        self.field, self.message, self.source = field, str(message), source
        text = f"{field}: {message}" if field else str(message)
        super().__init__(f"{source}: {text}" if source else text)

    def __reduce__(self):
        return (_rebuild_config_error, (self.field, self.message, self.source))


def _rebuild_config_error(field, message, source):
    return ConfigError(field, message, source=source)

ConfigError.__module__ = "harmonav._core"
)py",
           scope);
  m.attr("ConfigError") = scope["ConfigError"];
  m.attr("_rebuild_config_error") = scope["_rebuild_config_error"];
  static py::handle config_error = py::object(scope["ConfigError"]).release();
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const harmonav::ConfigError& e) {
      // a message may quote bytes of a file that are not UTF-8: shown with replacement characters
      auto text = [](const std::string& s) {
        return py::reinterpret_steal<py::object>(
            PyUnicode_DecodeUTF8(s.data(), static_cast<Py_ssize_t>(s.size()), "replace"));
      };
      py::object exc = py::reinterpret_borrow<py::object>(config_error)(text(e.field()), text(e.message()),
                                                                        py::arg("source") = text(e.source()));
      PyErr_SetObject(config_error.ptr(), exc.ptr());
    }
  });

  m.attr("JSON_MAX_DEPTH") = harmonav::json::kMaxJsonDepth;
  m.attr("JSON_MAX_BYTES") = harmonav::json::kMaxJsonBytes;

  // The submodules in binding order (a submodule's signatures name the types bound before it).
  using Binder = void (*)(py::module_&);
  struct Submodule {
    const char* name;
    const char* doc;
    Binder binders[2];  // the second may be empty
  };
  using namespace harmonav::python;
  const Submodule submodules[] = {
      {"fuzzy", "Membership functions, fuzzy partitions and Takagi-Sugeno systems (eq. 7)", {bind_fuzzy}},
      {"control", "The stable adaptive fuzzy tracking controller (eq. 3-9)", {bind_control}},
      {"sim", "Plants, references, RK4 and the candidate controller simulation (Algorithm 1)", {bind_sim}},
      {"optim", "Harmony search (HS, IHS, DyHS), GA and PSO behind a batch Problem", {bind_optim}},
      {"design", "Harmony encoding of controllers and the strategies BA, HASBA-Con, HASBA-Pref", {bind_design}},
      {"protocol", "The wire protocol to the robot base: the firmware's own codec", {bind_protocol}},
      {"vision", "Algorithm 2, the image-plane planner and camera models (eq. 20-22)", {bind_vision}},
      {"robot", "Wheel speeds (eq. 24, Algorithm 3) and encoder odometry (eq. 25)", {bind_robot}},
      {"nav", "Worlds, the simulated camera and the navigation loop", {bind_nav, bind_nav_platform}},
      {"mcap", "MCAP files with ROS 2 messages: the writer and navigation run logs", {bind_mcap}},
  };
  for (const Submodule& s : submodules) {
    auto sub = m.def_submodule(s.name, s.doc);
    for (Binder bind : s.binders)
      if (bind) bind(sub);
  }
}
