# Finds OpenCV's core, imgproc, imgcodecs and videoio from Debian's per-module
# -dev packages (libopencv-core-dev, ...), which ship no OpenCVConfig.cmake
# (that comes with libopencv-dev, which pulls in GTK and Qt). A full OpenCV
# install with its config file is used when present.
#
# Defines imported targets OpenCV::<module> and the variable OpenCV_LIBS.
find_package(OpenCV 4 QUIET COMPONENTS ${OpenCVModules_FIND_COMPONENTS} CONFIG)
if(OpenCV_FOUND)
  set(OpenCVModules_FOUND TRUE)
  return()
endif()

find_path(OpenCVModules_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4)
set(OpenCV_LIBS)
set(_missing)
foreach(module IN LISTS OpenCVModules_FIND_COMPONENTS)
  find_library(OpenCVModules_${module}_LIBRARY opencv_${module})
  if(OpenCVModules_${module}_LIBRARY AND OpenCVModules_INCLUDE_DIR)
    if(NOT TARGET OpenCV::${module})
      add_library(OpenCV::${module} UNKNOWN IMPORTED)
      set_target_properties(OpenCV::${module} PROPERTIES
        IMPORTED_LOCATION "${OpenCVModules_${module}_LIBRARY}"
        INTERFACE_INCLUDE_DIRECTORIES "${OpenCVModules_INCLUDE_DIR}")
    endif()
    list(APPEND OpenCV_LIBS OpenCV::${module})
  else()
    list(APPEND _missing ${module})
  endif()
endforeach()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(OpenCVModules
  REQUIRED_VARS OpenCVModules_INCLUDE_DIR OpenCV_LIBS
  REASON_FAILURE_MESSAGE "missing OpenCV modules: ${_missing} (apt-get install libopencv-<module>-dev)")
set(OpenCV_INCLUDE_DIRS ${OpenCVModules_INCLUDE_DIR})
