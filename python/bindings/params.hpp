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

  //! A field of T (or of one of its bases: the member is T's as well).
  template <class M, class C>
  ParamsBinder& field(const char* name, M C::*member, const char* doc = "") {
    static_assert(std::is_base_of_v<C, T>, "a field of T or of one of its bases");
    M T::*own = member;
    cls_.def_readwrite(name, own, doc);
    names_->push_back(name);
    docs_.emplace_back(doc);
    return *this;
  }

  //! A field read and written through `get` and `set` (e.g. a setter taking std::optional, so that
  //! None is accepted and stands for the struct's default).
  template <class Get, class Set>
  ParamsBinder& property(const char* name, Get get, Set set, const char* doc = "") {
    cls_.def_property(name, get, set, doc);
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
      cls_.def(py::init([names, cls](py::kwargs kwargs) { return from_kwargs(*names, cls, kwargs); }), doc.c_str());
    }
    cls_.def("__repr__", [names, cls](py::object self) { return repr_fields(cls, self, *names); });
    cls_.def("__eq__", [names](py::object a, py::object b) {
      if (!py::isinstance(b, py::type::of(a))) return false;
      for (const auto& n : *names)
        if (!same_value(a.attr(n.c_str()), b.attr(n.c_str()))) return false;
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

  //! The field names in order, shared by every method done() defines.
  const std::shared_ptr<std::vector<std::string>>& names() const noexcept { return names_; }

  //! "__init__(self, *, a: float = 0.5, ...) -> None" with the defaults of a default-built T
  //! (a value without a literal form shows as ...).
  std::string signature() const { return signature("__init__", "self", "None"); }

  //! "name(first, *, a: float = 0.5, ...) -> returns": a call taking T's fields as keywords
  //! (`first`: a leading parameter such as "self", or empty for none).
  std::string signature(const std::string& name, const std::string& first, const std::string& returns) const {
    py::object defaults = py::cast(T{});
    std::vector<std::string> params;
    if (!first.empty()) params.push_back(first);
    if (!names_->empty()) params.emplace_back("*");
    for (const auto& n : *names_) {
      const py::object v = defaults.attr(n.c_str());
      params.push_back(n + ": " + annotation(v) + " = " + literal(v));
    }
    std::string sig = name + "(";
    for (std::size_t i = 0; i < params.size(); ++i) sig += (i ? ", " : "") + params[i];
    return sig + ") -> " + returns;
  }

  //! A module function `name` taking T's fields as keywords: fn(T) with T built from them as
  //! T(field=value, ...) builds it, but not validated (fn checks the T it is given, which may not be
  //! the one built: a base controller zeroes its singletons first); errors are named after `name`.
  //! `head`: the docstring's first paragraph; `returns`: the annotation of what fn returns.
  template <class Fn>
  void def_function(py::module_& m, const char* name, Fn fn, const std::string& head,
                    const std::string& returns) const {
    const std::string doc = signature(name, "", returns) + "\n\n" + head + "\n\n" + args_doc() +
                            "\n\nRaises:\n    ConfigError: a setting out of its range, naming the field and the value.";
    auto names = names_;
    const std::string fn_name = name;
    py::options options;
    options.disable_function_signatures();  // the docstring's first line is the signature, defaults shown
    m.def(
        name, [names, fn_name, fn](py::kwargs kwargs) { return fn(from_kwargs(*names, fn_name, kwargs, false)); },
        doc.c_str());
  }

  //! "Args:" and one line per field (its doc; a doc's further lines indented under it).
  std::string args_doc() const {
    std::string args = "Args:";
    for (std::size_t i = 0; i < names_->size(); ++i) {
      std::string doc = docs_[i].empty() ? std::string("see the attribute") : docs_[i];
      for (std::size_t at = doc.find('\n'); at != std::string::npos; at = doc.find('\n', at + 9))
        doc.replace(at, 1, "\n        ");
      args += "\n    " + (*names_)[i] + ": " + doc;
    }
    return args;
  }

  //! A T from keyword arguments: a default-built T with the given fields set, validated (unless
  //! `validate` is false: the caller checks what it makes of it). An unknown keyword is a TypeError
  //! naming `cls`, a bad value a ConfigError naming the field.
  static T from_kwargs(const std::vector<std::string>& names, const std::string& cls, const py::kwargs& kwargs,
                       bool validate = true) {
    T value{};
    py::object self = py::cast(&value, py::return_value_policy::reference);
    for (auto item : kwargs) {
      const std::string key = py::str(item.first);
      if (std::find(names.begin(), names.end(), key) == names.end())
        throw py::type_error(cls + "() got an unexpected keyword argument '" + key + "'");
      set_field(self, key, item.second, cls);
    }
    if constexpr (has_validate<T>::value)
      if (validate) value.validate();
    return value;
  }

  //! self.key = value; a value of the wrong type is a TypeError naming `cls`, the field and both types.
  static void set_field(py::object& self, const std::string& key, const py::handle& value, const std::string& cls) {
    try {
      self.attr(key.c_str()) = value;
    } catch (py::error_already_set& e) {
      if (!e.matches(PyExc_TypeError)) throw;
      const std::string given = py::repr(value).cast<std::string>();
      throw py::type_error(cls + "(): " + key + " takes " + annotation(self.attr(key.c_str())) + ", got " +
                           (given.size() <= 40 ? given : detail::cut_utf8(given, 40) + "...") + " (" +
                           annotation(value) + ")");
    }
  }

  //! "cls(a=..., b=...)" with the repr of each of `names` in `self`.
  static std::string repr_fields(const std::string& cls, const py::object& self,
                                 const std::vector<std::string>& names) {
    std::vector<std::pair<std::string, std::string>> fields;
    for (const auto& n : names) {
      const py::object v = self.attr(n.c_str());
      fields.emplace_back(n, is_enum_member(v) ? enum_name(v) : py::repr(v).cast<std::string>());
    }
    return repr_call(cls, fields);
  }

 private:
  //! The signature, then one line per field.
  std::string init_doc() const {
    return signature() + "\n\nKeyword-only; every field defaults to the C++ default (shown).\n\n" + args_doc();
  }

  //! a == b for field values; arrays (Eigen fields) compare as numpy.array_equal does (same shape, same values).
  static bool same_value(const py::object& a, const py::object& b) {
    if (py::isinstance<py::array>(a) || py::isinstance<py::array>(b))
      return py::module_::import("numpy").attr("array_equal")(a, b).cast<bool>();
    return a.equal(b);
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
    if (is_enum_member(v)) return annotation(v) + "." + py::str(v.attr("name")).cast<std::string>();
    return "...";
  }

  static bool is_enum_member(const py::handle& v) {
    return py::hasattr(v, "name") && py::hasattr(py::type::of(v), "__members__");
  }

  //! "MergeRule.best_of_union": an enumeration member as its class and name.
  static std::string enum_name(const py::handle& v) {
    return py::str(py::type::of(v).attr("__name__")).cast<std::string>() + "." +
           py::str(v.attr("name")).cast<std::string>();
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
