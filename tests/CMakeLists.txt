add_subdirectory(cpp)
add_subdirectory(${PROJECT_SOURCE_DIR}/examples ${PROJECT_BINARY_DIR}/examples)

# Python suites, one ctest per file, run against the installed package
# (tools/bootstrap installs it before ctest runs).
if(HARMONAV_BUILD_PYTHON)
  file(GLOB _pytests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/python/test_*.py)
  foreach(file IN LISTS _pytests)
    get_filename_component(name ${file} NAME_WE)
    add_test(NAME python.${name}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(python.${name} PROPERTIES ENVIRONMENT "MPLBACKEND=Agg;HARMONAV_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endforeach()
  set(_py_paths python tests bench examples tools)
  add_test(NAME lint.ruff_check COMMAND ${Python_EXECUTABLE} -m ruff check --no-cache ${_py_paths}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  add_test(NAME lint.ruff_format COMMAND ${Python_EXECUTABLE} -m ruff format --check --no-cache ${_py_paths}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()

find_program(HARMONAV_CLANG_FORMAT NAMES clang-format clang-format-14 REQUIRED)
file(GLOB_RECURSE _cxx_sources CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/cpp/*.hpp ${PROJECT_SOURCE_DIR}/cpp/*.cpp
  ${PROJECT_SOURCE_DIR}/python/bindings/*.hpp ${PROJECT_SOURCE_DIR}/python/bindings/*.cpp
  ${PROJECT_SOURCE_DIR}/tests/cpp/*.hpp ${PROJECT_SOURCE_DIR}/tests/cpp/*.cpp
  ${PROJECT_SOURCE_DIR}/bench/*.cpp ${PROJECT_SOURCE_DIR}/examples/*.cpp)
add_test(NAME lint.clang_format COMMAND ${HARMONAV_CLANG_FORMAT} --dry-run -Werror ${_cxx_sources})
