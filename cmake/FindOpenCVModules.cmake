# Finds OpenCV modules (core, imgproc, imgcodecs, videoio, ...) from Debian's
# per-module -dev packages (libopencv-core-dev, ...), which ship no
# OpenCVConfig.cmake (that comes with libopencv-dev, which pulls in GTK and Qt).
# A full OpenCV install with its config file (OpenCV_DIR, or a static build such
# as the one tools/build-opencv makes for the wheels) is used when present.
#
# Defines imported targets OpenCV::<module>, the variable OpenCV_LIBS, and
# OpenCVModules_MISSING: the requested modules not found (empty when all are).
set(OpenCVModules_MISSING)
find_package(OpenCV 4 QUIET COMPONENTS ${OpenCVModules_FIND_COMPONENTS} CONFIG)
if(OpenCV_FOUND)
  foreach(module IN LISTS OpenCVModules_FIND_COMPONENTS)
    if(NOT TARGET OpenCV::${module})
      add_library(OpenCV::${module} INTERFACE IMPORTED)
      set_target_properties(OpenCV::${module} PROPERTIES INTERFACE_LINK_LIBRARIES opencv_${module})
    endif()
  endforeach()
  set(OpenCVModules_FOUND TRUE)
  return()
endif()

find_path(OpenCVModules_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4)
set(OpenCV_LIBS)
foreach(module IN LISTS OpenCVModules_FIND_COMPONENTS)
  find_library(OpenCVModules_${module}_LIBRARY opencv_${module})
  if(OpenCVModules_${module}_LIBRARY AND OpenCVModules_INCLUDE_DIR
     AND EXISTS "${OpenCVModules_INCLUDE_DIR}/opencv2/${module}.hpp")
    if(NOT TARGET OpenCV::${module})
      add_library(OpenCV::${module} UNKNOWN IMPORTED)
      set_target_properties(OpenCV::${module} PROPERTIES
        IMPORTED_LOCATION "${OpenCVModules_${module}_LIBRARY}"
        INTERFACE_INCLUDE_DIRECTORIES "${OpenCVModules_INCLUDE_DIR}")
    endif()
    list(APPEND OpenCV_LIBS OpenCV::${module})
    set(OpenCVModules_${module}_FOUND TRUE)
  else()
    list(APPEND OpenCVModules_MISSING ${module})
    set(OpenCVModules_${module}_FOUND FALSE)
  endif()
endforeach()

set(_packages)
foreach(module IN LISTS OpenCVModules_MISSING)
  list(APPEND _packages libopencv-${module}-dev)
endforeach()
list(JOIN OpenCVModules_MISSING ", " _missing_text)
list(JOIN _packages " " _packages_text)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(OpenCVModules
  REQUIRED_VARS OpenCVModules_INCLUDE_DIR OpenCV_LIBS
  HANDLE_COMPONENTS
  REASON_FAILURE_MESSAGE "missing OpenCV modules: ${_missing_text} (apt-get install ${_packages_text})")
set(OpenCV_INCLUDE_DIRS ${OpenCVModules_INCLUDE_DIR})
unset(_packages)
unset(_missing_text)
unset(_packages_text)
