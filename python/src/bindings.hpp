// What the binding files share: the str-valued Python enums, conversions from Python values
// whose errors name the field, and PlainData, which gives every plain struct the same
// Pythonic surface (keyword constructor, nested dicts, repr, pickle).
#pragma once

#include "checks.hpp"

#include <heptaplan/heptaplan.hpp>
#include <heptaplan/study.hpp>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <array>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace heptaplan::python {

namespace py = pybind11;

// ---- enums: each C++ enum is an enum.StrEnum in Python, its values the scene file's names ----

const char* to_string(Elbow elbow);

template <class E>
struct EnumInfo;
template <>
struct EnumInfo<Optimizer> {
  static constexpr const char* name = "Optimizer";
  static constexpr std::array values = {Optimizer::paper_ga, Optimizer::cmaes, Optimizer::sade,
                                        Optimizer::de,       Optimizer::pso,   Optimizer::structured};
};
template <>
struct EnumInfo<DurationSearch> {
  static constexpr const char* name = "DurationSearch";
  static constexpr std::array values = {DurationSearch::ga, DurationSearch::exact};
};
template <>
struct EnumInfo<Objective> {
  static constexpr const char* name = "Objective";
  static constexpr std::array values = {Objective::length, Objective::time};
};
template <>
struct EnumInfo<PathFamily> {
  static constexpr const char* name = "PathFamily";
  static constexpr std::array values = {PathFamily::automatic, PathFamily::single, PathFamily::pieces};
};
template <>
struct EnumInfo<Status> {
  static constexpr const char* name = "Status";
  static constexpr std::array values = {Status::success, Status::no_collision_free_path, Status::no_feasible_duration};
};
template <>
struct EnumInfo<Elbow> {
  static constexpr const char* name = "Elbow";
  static constexpr std::array values = {Elbow::up, Elbow::down};
};

// The Python class of E, made by bind_enums (a new reference kept for the process's life: a
// static py::object would be released after the interpreter is gone).
template <class E>
inline PyObject* enum_class = nullptr;

template <class E>
void bind_enum(py::module_& m, const char* doc) {
  py::list members;
  for (E e : EnumInfo<E>::values) {
    std::string member = to_string(e);
    for (char& c : member) c = c == '-' ? '_' : c;
    members.append(py::make_tuple(member, to_string(e)));
  }
  py::object type =
      py::module_::import("enum").attr("StrEnum")(EnumInfo<E>::name, members, py::arg("module") = "heptaplan");
  type.attr("__doc__") = doc;
  m.attr(EnumInfo<E>::name) = type;
  enum_class<E> = type.release().ptr();
}

// "one of 'a', 'b'" for messages.
template <class E>
std::string enum_choices() {
  std::string out;
  for (E e : EnumInfo<E>::values) out += std::string(out.empty() ? "" : ", ") + "'" + to_string(e) + "'";
  return out;
}

template <class E>
struct StrEnumCaster {
  PYBIND11_TYPE_CASTER(E, py::detail::const_name("str"));

  // Any str (the enum's members are str) naming a value; another str is a ValueError.
  bool load(py::handle src, bool) {
    if (!PyUnicode_Check(src.ptr())) return false;
    Py_ssize_t size = 0;
    const char* text = PyUnicode_AsUTF8AndSize(src.ptr(), &size);
    if (!text) throw py::error_already_set();
    for (E e : EnumInfo<E>::values)
      if (std::string_view(text, static_cast<std::size_t>(size)) == to_string(e)) {
        value = e;
        return true;
      }
    throw py::value_error(std::string(EnumInfo<E>::name) + " must be one of " + enum_choices<E>() + ", got '" +
                          std::string(text, static_cast<std::size_t>(size)) + "'");
  }

  static py::handle cast(E e, py::return_value_policy, py::handle) {
    return py::handle(enum_class<E>)(to_string(e)).release();
  }
};

// ---- conversions from Python values; every error names `what`, e.g. "Link.length" ----

std::string type_name(py::handle value);
double to_number(py::handle value, const std::string& what);
long long to_integer(py::handle value, const std::string& what, long long min, long long max);
std::uint64_t to_seed(py::handle value, const std::string& what);  // any unsigned 64-bit integer
// A float64 array of any shape from numbers (lists, tuples, NumPy arrays), every one finite.
py::array_t<double, py::array::c_style> to_array(py::handle value, const std::string& what);
std::vector<double> to_vector(py::handle value, const std::string& what);
Vec2 to_vec2(py::handle value, const std::string& what);
std::vector<Vec2> to_points(py::handle value, const std::string& what);  // shape (n, 2)
Range to_range(py::handle value, const std::string& what);

py::array_t<double> array_of(const std::vector<double>& values);
py::array_t<double> array_of(const Vec2& point);
py::array_t<double> array_of(const std::vector<Vec2>& points);  // shape (n, 2)
py::tuple tuple_of(const Range& range);

// Sets each keyword as an attribute of `self`; a dict given for a nested struct (a field whose
// value has _fields) is applied to that struct. An unknown name is a TypeError.
void assign_fields(py::handle self, const py::dict& fields);
// The fields that T(*args, **kwargs) names, checked as a dataclass's constructor checks them.
py::dict fields_given(const py::tuple& fields, const char* type, const py::args& args, const py::kwargs& kwargs);

// A struct from an instance of its Python class or a dict of its fields.
template <class T>
T to_struct(py::handle value, const std::string& what) {
  if (py::isinstance<T>(value)) return value.cast<T>();
  const py::object type = py::type::of<T>();
  if (py::isinstance<py::dict>(value)) return type(**value.cast<py::dict>()).template cast<T>();
  throw py::type_error(what + ": expected a " + type.attr("__name__").cast<std::string>() + " or a dict, got " +
                       type_name(value));
}

// ---- PlainData: a struct's fields, each converted and checked as it is set ----

template <class T>
class PlainData {
 public:
  PlainData(py::module_& m, const char* name, const char* doc) : cls_(m, name, doc), name_(name) {}

  py::class_<T>& cls() { return cls_; }

  template <class Get, class Set>
  PlainData& field(const char* name, Get get, Set set, const char* doc) {
    cls_.def_property(name, get, set, doc);
    fields_.push_back(name);
    return *this;
  }

  template <class M>
  PlainData& number(const char* name, M T::*member, const char* doc) {
    const std::string what = name_ + "." + name;
    return field(
        name, [member](const T& t) { return t.*member; },
        [member, what](T& t, py::handle v) { t.*member = to_number(v, what); }, doc);
  }

  template <class M>
  PlainData& integer(const char* name, M T::*member, long long min, long long max, const char* doc) {
    const std::string what = name_ + "." + name;
    return field(
        name, [member](const T& t) { return t.*member; },
        [member, what, min, max](T& t, py::handle v) { t.*member = static_cast<M>(to_integer(v, what, min, max)); },
        doc);
  }

  PlainData& point(const char* name, Vec2 T::*member, const char* doc) {
    const std::string what = name_ + "." + name;
    return field(
        name, [member](const T& t) { return array_of(t.*member); },
        [member, what](T& t, py::handle v) { t.*member = to_vec2(v, what); }, doc);
  }

  PlainData& vector(const char* name, std::vector<double> T::*member, const char* doc) {
    const std::string what = name_ + "." + name;
    return field(
        name, [member](const T& t) { return array_of(t.*member); },
        [member, what](T& t, py::handle v) { t.*member = to_vector(v, what); }, doc);
  }

  // A list of configurations, read as a tuple of 1-D array copies (assign a new list to change
  // it, as for items); each is set from numbers as `vector` sets one, its errors naming [i].
  PlainData& configurations(const char* name, std::vector<std::vector<double>> T::*member, const char* doc) {
    const std::string what = name_ + "." + name;
    return field(
        name,
        [member](const T& t) {
          py::tuple out((t.*member).size());
          for (std::size_t i = 0; i < (t.*member).size(); ++i) out[i] = array_of((t.*member)[i]);
          return out;
        },
        [member, what](T& t, py::handle v) {
          if (py::isinstance<py::str>(v) || !py::hasattr(v, "__iter__"))
            throw py::type_error(what + ": expected a list of configurations, got " + type_name(v));
          std::vector<std::vector<double>> out;
          for (py::handle item : v) out.push_back(to_vector(item, what + "[" + std::to_string(out.size()) + "]"));
          t.*member = std::move(out);
        },
        doc);
  }

  template <class E>
  PlainData& choice(const char* name, E T::*member, const char* doc) {
    const std::string what = name_ + "." + name;
    return field(
        name, [member](const T& t) { return t.*member; },
        [member, what](T& t, py::handle v) {
          if (!PyUnicode_Check(v.ptr()))
            throw py::type_error(what + ": expected one of " + enum_choices<E>() + ", got " + type_name(v));
          t.*member = v.cast<E>();
        },
        doc);
  }

  PlainData& range(const char* name, Range T::*member, const char* doc) {
    const std::string what = name_ + "." + name;
    return field(
        name, [member](const T& t) { return tuple_of(t.*member); },
        [member, what](T& t, py::handle v) { t.*member = to_range(v, what); }, doc);
  }

  // A field of another PlainData type: read in place (setting its fields changes this one's),
  // set from an instance or a dict.
  template <class S>
  PlainData& nested(const char* name, S T::*member, const char* doc) {
    const std::string what = name_ + "." + name;
    cls_.def_property(
        name, [member](T& t) -> S& { return t.*member; },
        [member, what](T& t, py::handle v) { t.*member = to_struct<S>(v, what); },
        py::return_value_policy::reference_internal, doc);
    fields_.push_back(name);
    return *this;
  }

  // A list of structs, read as a tuple of copies (assign a new list to change it).
  template <class S>
  PlainData& items(const char* name, std::vector<S> T::*member, S (*convert)(py::handle, const std::string&),
                   const char* doc) {
    const std::string what = name_ + "." + name;
    return field(
        name,
        [member](const T& t) {
          py::tuple out((t.*member).size());
          for (std::size_t i = 0; i < (t.*member).size(); ++i) out[i] = py::cast((t.*member)[i]);
          return out;
        },
        [member, what, convert](T& t, py::handle v) {
          if (py::isinstance<py::str>(v) || !py::hasattr(v, "__iter__"))
            throw py::type_error(what + ": expected a list, got " + type_name(v));
          std::vector<S> out;
          for (py::handle item : v) out.push_back(convert(item, what + "[" + std::to_string(out.size()) + "]"));
          t.*member = std::move(out);
        },
        doc);
  }

  // The keyword constructor, _fields, __repr__ and pickling, once every field is declared.
  // `complete` finishes a value after its keywords were set (Link: the default inertia).
  void finish(void (*complete)(T&, const py::dict&) = nullptr) {
    py::tuple fields(fields_.size());
    for (std::size_t i = 0; i < fields_.size(); ++i) fields[i] = py::str(fields_[i]);
    cls_.attr("_fields") = fields;
    const py::tuple names = fields;
    const std::string type = name_;
    cls_.def(py::init([complete, names, type](const py::args& args, const py::kwargs& kwargs) {
               const py::dict given = python::fields_given(names, type.c_str(), args, kwargs);
               T value;
               assign_fields(py::cast(&value, py::return_value_policy::reference), given);
               if (complete) complete(value, given);
               return value;
             }),
             "Fields by position (in the order of _fields) or by keyword, as a dataclass takes them; a "
             "nested field also takes a dict of its fields.");
    cls_.def("__repr__", [](py::handle self) { return repr_of(self); });
    cls_.def("__copy__", [](const T& t) { return t; });
    cls_.def(
        "__deepcopy__", [](const T& t, py::handle) { return t; }, py::arg("memo"));
    cls_.def(py::pickle([](py::handle self) { return state_of(self); },
                        [](const py::dict& state) {
                          T value;
                          assign_fields(py::cast(&value, py::return_value_policy::reference), state);
                          return value;
                        }));
  }

 private:
  static py::dict state_of(py::handle self) {
    py::dict state;
    for (py::handle name : self.attr("_fields")) state[name] = self.attr(name);
    return state;
  }
  static std::string repr_of(py::handle self) {
    std::string out = py::type::of(self).attr("__name__").cast<std::string>() + "(";
    bool first = true;
    for (py::handle name : self.attr("_fields")) {
      py::object value = self.attr(name);
      if (py::isinstance<py::array>(value)) value = value.attr("tolist")();  // one line, and valid input
      if (py::isinstance<py::tuple>(value)) value = tuple_of_lists(value);
      out += (first ? "" : ", ") + name.cast<std::string>() + "=" + py::repr(value).cast<std::string>();
      first = false;
    }
    return out + ")";
  }

  // Problem.via's arrays as lists, as a single array is shown; other items unchanged.
  static py::tuple tuple_of_lists(py::handle items) {
    py::tuple out(py::len(items));
    std::size_t i = 0;
    for (py::handle item : items)
      out[i++] = py::isinstance<py::array>(item) ? item.attr("tolist")() : py::reinterpret_borrow<py::object>(item);
    return out;
  }

  py::class_<T> cls_;
  std::string name_;
  std::vector<std::string> fields_;
};

// (seed, Result) pairs from Python as the study functions take them (io.cpp).
std::vector<StudyRun> study_runs(const std::vector<std::pair<std::uint64_t, Result>>& runs);

// ---- each file's part of the module ----

void bind_enums(py::module_& m);
void bind_problem(py::module_& m);      // problem.cpp: geometry, robot, world, problem, options, kinematics
void bind_result(py::module_& m);       // result.cpp: joint path, trajectory, result, plan, verify
void bind_io(py::module_& m);           // io.cpp: scenes, result.json, trajectory.csv, study rows
void bind_report(py::module_& m);       // report.cpp: figures and report.html
void bind_obstruction(py::module_& m);  // obstruction.cpp: PathReport.obstruction's classes

}  // namespace heptaplan::python

namespace pybind11::detail {
template <>
struct type_caster<heptaplan::Optimizer> : heptaplan::python::StrEnumCaster<heptaplan::Optimizer> {};
template <>
struct type_caster<heptaplan::DurationSearch> : heptaplan::python::StrEnumCaster<heptaplan::DurationSearch> {};
template <>
struct type_caster<heptaplan::Objective> : heptaplan::python::StrEnumCaster<heptaplan::Objective> {};
template <>
struct type_caster<heptaplan::PathFamily> : heptaplan::python::StrEnumCaster<heptaplan::PathFamily> {};
template <>
struct type_caster<heptaplan::Status> : heptaplan::python::StrEnumCaster<heptaplan::Status> {};
template <>
struct type_caster<heptaplan::Elbow> : heptaplan::python::StrEnumCaster<heptaplan::Elbow> {};
}  // namespace pybind11::detail
