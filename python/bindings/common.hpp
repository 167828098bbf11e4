// Shared helpers of the binding files.
#pragma once

#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/operators.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "harmonav/protocol/protocol.hpp"

namespace harmonav::python {

namespace py = pybind11;

void bind_fuzzy(py::module_& m);
void bind_control(py::module_& m);
void bind_sim(py::module_& m);
void bind_protocol(py::module_& m);

//! Replies and counters of the wire protocol as Python values (bind_protocol.cpp), for every binding
//! that returns them: the parser's counters (added to `into`), STATUS fields, VERSION and ENCODERS tuples.
py::dict parser_stats_dict(const protocol::ParserStats& stats, py::dict into = py::dict());
py::dict status_dict(const protocol::Status& status);
py::tuple version_tuple(const protocol::Version& version);
py::tuple encoders_tuple(const protocol::Encoders& encoders);

//! Python repr of any object convertible to Python.
template <class T>
std::string pyrepr(const T& value) {
  return py::repr(py::cast(value)).template cast<std::string>();
}

inline std::string pyrepr_double(double v) { return py::repr(py::float_(v)).cast<std::string>(); }

template <class T>
std::string pyrepr_list(const std::vector<T>& values) {
  std::ostringstream os;
  os << "[";
  for (std::size_t i = 0; i < values.size(); ++i) os << (i ? ", " : "") << pyrepr(values[i]);
  os << "]";
  return os.str();
}

//! "Name(a=1, b=2)"
inline std::string repr_call(const std::string& name, const std::vector<std::pair<std::string, std::string>>& fields) {
  std::ostringstream os;
  os << name << "(";
  for (std::size_t i = 0; i < fields.size(); ++i) os << (i ? ", " : "") << fields[i].first << "=" << fields[i].second;
  os << ")";
  return os.str();
}

//! A 1-D numpy array of doubles as a Python list repr (short, round-trip exact).
inline std::string repr_vector(const Eigen::VectorXd& v) {
  std::vector<double> copy(v.data(), v.data() + v.size());
  return pyrepr_list(copy);
}

}  // namespace harmonav::python
