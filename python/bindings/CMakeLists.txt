find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
if(NOT pybind11_DIR)
  execute_process(COMMAND ${Python_EXECUTABLE} -m pybind11 --cmakedir
                  OUTPUT_VARIABLE _pybind11_dir OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(_pybind11_dir)
    set(pybind11_DIR ${_pybind11_dir})
  endif()
endif()
find_package(pybind11 2.12 CONFIG REQUIRED)

# One binding file per namespace; module.cpp calls each bind_<namespace>().
pybind11_add_module(_core MODULE
  module.cpp
  interrupt.cpp
  bind_fuzzy.cpp
  bind_control.cpp
  bind_sim.cpp
  bind_optim.cpp
  bind_design.cpp
  bind_protocol.cpp
  bind_vision.cpp
  bind_robot.cpp
  bind_nav.cpp)
target_link_libraries(_core PRIVATE harmonav::core)
target_compile_definitions(_core PRIVATE HARMONAV_MODULE_VERSION="${PROJECT_VERSION}")

# The wheel's harmonav/ folder (scikit-build-core installs relative to the wheel root).
install(TARGETS _core LIBRARY DESTINATION harmonav)
