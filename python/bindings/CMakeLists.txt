find_package(Python 3.10 QUIET COMPONENTS Interpreter Development.Module)
if(NOT Python_FOUND)
  message(FATAL_ERROR "harmonav: the Python extension needs Python >= 3.10 with its headers "
                      "(Debian: sudo apt-get install python3-dev python3-venv)")
endif()
if(NOT pybind11_DIR)
  execute_process(COMMAND ${Python_EXECUTABLE} -m pybind11 --cmakedir
                  OUTPUT_VARIABLE _pybind11_dir OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(_pybind11_dir)
    set(pybind11_DIR ${_pybind11_dir})
  endif()
endif()
find_package(pybind11 2.12 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "harmonav: pybind11 >= 2.12 not found for ${Python_EXECUTABLE} "
                      "(pip install pybind11; `pip install .` brings it by itself)")
endif()

# No link-time optimisation of the extension (pybind11 adds it otherwise): the bindings
# only call into the core (built without LTO), and an LTO link re-compiles every binding file, which made each
# rebuild of the extension (and every rebuild on import of an editable install) take a
# minute of CPU. -DCMAKE_INTERPROCEDURAL_OPTIMIZATION=ON restores it.
if(NOT DEFINED CMAKE_INTERPROCEDURAL_OPTIMIZATION)
  set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
endif()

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
  bind_nav.cpp
  bind_nav_platform.cpp
  bind_mcap.cpp)
target_link_libraries(_core PRIVATE harmonav::core)
target_compile_definitions(_core PRIVATE HARMONAV_MODULE_VERSION="${PROJECT_VERSION}")

# The wheel's harmonav/ folder (scikit-build-core installs relative to the wheel root).
install(TARGETS _core LIBRARY DESTINATION harmonav)
