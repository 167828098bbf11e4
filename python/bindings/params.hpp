// Helpers of the vision, robot and nav bindings: parameter structs as keyword-only
// classes, and images as numpy arrays without copies.
#pragma once

#include <cmath>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <type_traits>
#include <vector>

#include "common.hpp"
#include "harmonav/error.hpp"
#include "harmonav/vision/image_limits.hpp"

namespace harmonav::python {

template <class T, class = void>
struct has_validate : std::false_type {};
template <class T>
struct has_validate<T, std::void_t<decltype(std::declval<const T&>().validate())>> : std::true_type {};

//! A parameter struct as a Python class: keyword-only constructor whose defaults
//! are those of a default-built struct, validated on construction, every field
//! readable and writable, `__repr__` showing every field.
template <class T>
class ParamsBinder {
 public:
  ParamsBinder(py::handle scope, const char* name, const char* doc)
      : cls_(scope, name, doc), name_(name), names_(std::make_shared<std::vector<std::string>>()) {}

  template <class M>
  ParamsBinder& field(const char* name, M T::*member, const char* doc = "") {
    cls_.def_readwrite(name, member, doc);
    names_->push_back(name);
    docs_.emplace_back(doc);
    return *this;
  }

  py::class_<T>& done() {
    auto names = names_;
    const std::string cls = name_;
    const std::string doc = init_doc();
    {
      py::options options;
      options.disable_function_signatures();  // the docstring's first line is the signature, defaults shown
      cls_.def(py::init([names, cls](py::kwargs kwargs) {
                 T value{};
                 py::object self = py::cast(&value, py::return_value_policy::reference);
                 for (auto item : kwargs) {
                   const std::string key = py::str(item.first);
                   if (std::find(names->begin(), names->end(), key) == names->end())
                     throw py::type_error(cls + "() got an unexpected keyword argument '" + key + "'");
                   self.attr(key.c_str()) = item.second;
                 }
                 if constexpr (has_validate<T>::value) value.validate();
                 return value;
               }),
               doc.c_str());
    }
    cls_.def("__repr__", [names, cls](py::object self) {
      std::vector<std::pair<std::string, std::string>> fields;
      for (const auto& n : *names) fields.emplace_back(n, py::repr(self.attr(n.c_str())).cast<std::string>());
      return repr_call(cls, fields);
    });
    cls_.def("__eq__", [names](py::object a, py::object b) {
      if (!py::isinstance(b, py::type::of(a))) return false;
      for (const auto& n : *names)
        if (!a.attr(n.c_str()).equal(b.attr(n.c_str()))) return false;
      return true;
    });
    cls_.def(
        "replace",
        [names, cls](py::object self, py::kwargs kwargs) {
          py::object copy = py::type::of(self)();
          for (const auto& n : *names) copy.attr(n.c_str()) = self.attr(n.c_str());
          for (auto item : kwargs) {
            const std::string key = py::str(item.first);
            if (std::find(names->begin(), names->end(), key) == names->end())
              throw py::type_error(cls + ".replace() got an unexpected keyword argument '" + key + "'");
            copy.attr(key.c_str()) = item.second;
          }
          if constexpr (has_validate<T>::value) copy.template cast<const T&>().validate();
          return copy;
        },
        "A copy with the given fields changed.");
    if constexpr (has_validate<T>::value)
      cls_.def(
          "validate", [](const T& value) { value.validate(); }, "Raises ConfigError naming a bad field.");
    cls_.def_property_readonly_static("fields", [names](py::object) { return *names; });
    return cls_;
  }

 private:
  //! "__init__(self, *, a: float = 0.5, ...) -> None" with the defaults of a default-built T
  //! (a value without a literal form shows as ...), then one line per field.
  std::string init_doc() const {
    py::object defaults = py::cast(T{});
    std::string sig = "__init__(self";
    if (!names_->empty()) sig += ", *";
    std::string args;
    for (std::size_t i = 0; i < names_->size(); ++i) {
      const std::string& n = (*names_)[i];
      const py::object v = defaults.attr(n.c_str());
      sig += ", " + n + ": " + annotation(v) + " = " + literal(v);
      args += "\n    " + n + ": " + (docs_[i].empty() ? std::string("see the attribute") : docs_[i]);
    }
    return sig + ") -> None\n\nKeyword-only; every field defaults to the C++ default (shown).\n\nArgs:" + args;
  }

  static std::string annotation(const py::handle& v) {
    const py::handle type = py::type::of(v);
    const std::string module = py::str(type.attr("__module__"));
    const std::string name = py::str(type.attr("__qualname__"));
    return module == "builtins" ? name : module + "." + name;
  }

  //! v as a Python expression when it has a plain literal form (numbers, booleans, strings,
  //! enumeration members), else "...".
  static std::string literal(const py::handle& v) {
    if (py::isinstance<py::bool_>(v) || py::isinstance<py::int_>(v) || py::isinstance<py::str>(v))
      return py::repr(v).cast<std::string>();
    if (py::isinstance<py::float_>(v)) {
      const double x = v.cast<double>();
      return std::isfinite(x) ? py::repr(v).cast<std::string>() : "...";
    }
    if (py::hasattr(v, "name") && py::hasattr(py::type::of(v), "__members__"))  // an enumeration member
      return annotation(v) + "." + py::str(v.attr("name")).cast<std::string>();
    return "...";
  }

  py::class_<T> cls_;
  std::string name_;
  std::shared_ptr<std::vector<std::string>> names_;
  std::vector<std::string> docs_;
};

//! A numpy image (uint8, C-contiguous, H x W or H x W x C) as a cv::Mat header on
//! the same memory. Throws ConfigError naming `field` for anything else.
inline cv::Mat image_view(const py::array& array, const std::string& field, bool allow_colour = true) {
  if (!py::isinstance<py::array_t<std::uint8_t>>(array) || array.dtype().kind() != 'u' || array.itemsize() != 1)
    throw ConfigError(field,
                      "expected an 8-bit image (dtype uint8), got dtype " + py::str(array.dtype()).cast<std::string>());
  if (array.ndim() != 2 && array.ndim() != 3)
    throw ConfigError(field,
                      "expected an H x W or H x W x 3 array, got " + std::to_string(array.ndim()) + " dimensions");
  const int channels = array.ndim() == 3 ? static_cast<int>(array.shape(2)) : 1;
  if (channels != 1 && !(allow_colour && channels == 3))
    throw ConfigError(field, std::string("expected ") + (allow_colour ? "1 (grey) or 3 (BGR)" : "1") +
                                 " channels, got " + std::to_string(channels));
  if (array.shape(0) == 0 || array.shape(1) == 0) throw ConfigError(field, "the image is empty");
  // before the sizes are narrowed to int: a 40000 x 40000 image is refused naming its size
  vision::check_image_size(array.shape(1), array.shape(0), field, field);
  if (!(array.flags() & py::array::c_style))
    throw ConfigError(field, "the array must be C-contiguous (use numpy.ascontiguousarray)");
  return cv::Mat(static_cast<int>(array.shape(0)), static_cast<int>(array.shape(1)), CV_8UC(channels),
                 const_cast<void*>(array.data()));
}

//! A new numpy array with the shape and type of an 8-bit Mat, and a header on it.
inline py::array_t<std::uint8_t> new_image(int rows, int cols, int channels, cv::Mat& header) {
  py::array_t<std::uint8_t> out =
      channels == 1 ? py::array_t<std::uint8_t>({rows, cols}) : py::array_t<std::uint8_t>({rows, cols, channels});
  header = cv::Mat(rows, cols, CV_8UC(channels), out.mutable_data());
  return out;
}

//! A copy of an 8-bit Mat as a numpy array.
inline py::array_t<std::uint8_t> to_array(const cv::Mat& m) {
  cv::Mat header;
  auto out = new_image(m.rows, m.cols, m.channels(), header);
  if (!m.empty()) m.copyTo(header);
  return out;
}

//! Points as an N x 2 array.
template <class V>
Eigen::MatrixXd points(const std::vector<V>& pts) {
  Eigen::MatrixXd out(static_cast<Eigen::Index>(pts.size()), 2);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    out(static_cast<Eigen::Index>(i), 0) = static_cast<double>(pts[i].x());
    out(static_cast<Eigen::Index>(i), 1) = static_cast<double>(pts[i].y());
  }
  return out;
}

}  // namespace harmonav::python
