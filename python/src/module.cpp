// heptaplan._heptaplan: the module, its enums, and the conversions every binding file shares.
#include "bindings.hpp"

#include <cmath>
#include <filesystem>
#include <limits>

namespace heptaplan::python {

const char* to_string(Elbow elbow) { return elbow == Elbow::up ? "up" : "down"; }

std::string type_name(py::handle value) { return Py_TYPE(value.ptr())->tp_name; }

double to_number(py::handle value, const std::string& what) {
  // bool is an int to Python, but True as a length is a mistake, not a value.
  const bool number = !PyBool_Check(value.ptr()) && !PyUnicode_Check(value.ptr()) && PyNumber_Check(value.ptr()) &&
                      PyObject_HasAttrString(value.ptr(), "__float__");
  if (!number) throw py::type_error(what + ": expected a number, got " + type_name(value));
  const double v = PyFloat_AsDouble(value.ptr());
  if (v == -1.0 && PyErr_Occurred()) throw py::error_already_set();
  if (!std::isfinite(v)) throw py::value_error(what + ": must be a finite number, got " + std::to_string(v));
  return v;
}

long long to_integer(py::handle value, const std::string& what, long long min, long long max) {
  if (PyBool_Check(value.ptr()) || !PyIndex_Check(value.ptr()))
    throw py::type_error(what + ": expected an integer, got " + type_name(value));
  const py::int_ index = py::reinterpret_steal<py::int_>(PyNumber_Index(value.ptr()));
  if (!index) throw py::error_already_set();
  int overflow = 0;
  const long long v = PyLong_AsLongLongAndOverflow(index.ptr(), &overflow);
  if (overflow != 0 || v < min || v > max)
    throw py::value_error(what + ": must be an integer in [" + std::to_string(min) + ", " + std::to_string(max) +
                          "], got " + py::repr(index).cast<std::string>());
  return v;
}

std::uint64_t to_seed(py::handle value, const std::string& what) {
  constexpr auto max = std::numeric_limits<std::uint64_t>::max();
  if (PyBool_Check(value.ptr()) || !PyIndex_Check(value.ptr()))
    throw py::type_error(what + ": expected an integer, got " + type_name(value));
  const py::int_ index = py::reinterpret_steal<py::int_>(PyNumber_Index(value.ptr()));
  if (!index) throw py::error_already_set();
  const unsigned long long v = PyLong_AsUnsignedLongLong(index.ptr());
  if (PyErr_Occurred()) {
    PyErr_Clear();
    throw py::value_error(what + ": must be an integer in [0, " + std::to_string(max) + "], got " +
                          py::repr(index).cast<std::string>());
  }
  return v;
}

py::array_t<double, py::array::c_style> to_array(py::handle value, const std::string& what) {
  if (value.is_none() || PyUnicode_Check(value.ptr()) || PyBytes_Check(value.ptr()) || PyDict_Check(value.ptr()))
    throw py::type_error(what + ": expected numbers, got " + type_name(value));
  py::array raw;
  try {
    raw = py::module_::import("numpy").attr("asarray")(value);
  } catch (py::error_already_set& e) {  // e.g. a ragged list
    throw py::value_error(what + ": not an array of numbers (" + std::string(e.what()) + ")");
  }
  const char kind = raw.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
    throw py::type_error(what + ": expected numbers, got an array of dtype " +
                         py::str(raw.dtype()).cast<std::string>());
  auto out = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(raw);
  const double* data = out.data();
  for (py::ssize_t i = 0; i < out.size(); ++i)
    if (!std::isfinite(data[i]))
      throw py::value_error(what + ": must be finite numbers, got " + std::to_string(data[i]) + " at flat index " +
                            std::to_string(i));
  return out;
}

namespace {

std::string shape_text(const py::array& a) {
  std::string out = "(";
  for (py::ssize_t d = 0; d < a.ndim(); ++d) out += (d ? ", " : "") + std::to_string(a.shape(d));
  return out + (a.ndim() == 1 ? ",)" : ")");
}

}  // namespace

std::vector<double> to_vector(py::handle value, const std::string& what) {
  const auto a = to_array(value, what);
  if (a.ndim() != 1) throw py::value_error(what + ": expected a 1-D list of numbers, got shape " + shape_text(a));
  return {a.data(), a.data() + a.size()};
}

Vec2 to_vec2(py::handle value, const std::string& what) {
  const auto a = to_array(value, what);
  if (a.ndim() != 1 || a.size() != 2)
    throw py::value_error(what + ": expected a point [x, y], got shape " + shape_text(a));
  return {a.data()[0], a.data()[1]};
}

std::vector<Vec2> to_points(py::handle value, const std::string& what) {
  const auto a = to_array(value, what);
  if (a.ndim() != 2 || a.shape(1) != 2)
    throw py::value_error(what + ": expected points [[x, y], ...] of shape (n, 2), got shape " + shape_text(a));
  std::vector<Vec2> out;
  for (py::ssize_t i = 0; i < a.shape(0); ++i) out.emplace_back(a.at(i, 0), a.at(i, 1));
  return out;
}

Range to_range(py::handle value, const std::string& what) {
  const std::vector<double> ends = to_vector(value, what);
  if (ends.size() != 2)
    throw py::value_error(what + ": expected a range (lo, hi), got " + std::to_string(ends.size()) + " values");
  if (!(ends[0] < ends[1]))
    throw py::value_error(what + ": the lower end must be below the upper end, got (" + std::to_string(ends[0]) + ", " +
                          std::to_string(ends[1]) + ")");
  return {ends[0], ends[1]};
}

py::array_t<double> array_of(const std::vector<double>& values) {
  py::array_t<double> out(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

py::array_t<double> array_of(const Vec2& point) { return array_of(std::vector<double>{point.x(), point.y()}); }

py::array_t<double> array_of(const std::vector<Vec2>& points) {
  py::array_t<double> out({static_cast<py::ssize_t>(points.size()), py::ssize_t{2}});
  double* data = out.mutable_data();
  for (const Vec2& p : points) *data++ = p.x(), *data++ = p.y();
  return out;
}

py::tuple tuple_of(const Range& range) { return py::make_tuple(range.min, range.max); }

void assign_fields(py::handle self, const py::dict& fields) {
  const py::handle type = py::type::of(self);
  const py::tuple known = type.attr("_fields");
  for (auto [key, value] : fields) {
    if (!known.contains(key))
      throw py::type_error(type.attr("__name__").cast<std::string>() + "() got an unexpected keyword argument " +
                           py::repr(key).cast<std::string>() +
                           " (fields: " + py::str(", ").attr("join")(known).cast<std::string>() + ")");
    const py::object current = self.attr(key);
    if (py::isinstance<py::dict>(value) && py::hasattr(current, "_fields"))
      assign_fields(current, value.cast<py::dict>());
    else
      self.attr(key) = value;
  }
}

py::dict fields_given(const py::tuple& fields, const char* type, const py::args& args, const py::kwargs& kwargs) {
  if (args.size() > fields.size())
    throw py::type_error(std::string(type) + "() takes at most " + std::to_string(fields.size()) +
                         " positional arguments, got " + std::to_string(args.size()));
  py::dict given;
  for (std::size_t i = 0; i < args.size(); ++i) given[fields[i]] = args[i];
  for (auto [key, value] : kwargs) {
    if (given.contains(key))
      throw py::type_error(std::string(type) + "() got multiple values for argument " +
                           py::repr(key).cast<std::string>());
    given[key] = value;
  }
  return given;
}

// std::filesystem's errors are OSErrors, of the subclass their errno names (FileNotFoundError, ...).
void translate_filesystem_errors() {
  py::register_exception_translator([](std::exception_ptr thrown) {
    try {
      if (thrown) std::rethrow_exception(thrown);
    } catch (const std::filesystem::filesystem_error& e) {
      const py::object error =
          py::module_::import("builtins").attr("OSError")(e.code().value(), e.what(), e.path1().string());
      PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(error.ptr())), error.ptr());
    }
  });
}

void bind_enums(py::module_& m) {
  bind_enum<Optimizer>(m, "The path search: the paper's death-penalty GA ('paper-ga') or a pagmo2 optimizer.");
  bind_enum<DurationSearch>(m, "The duration search: the paper's GA over T ('ga') or the exact optimum ('exact').");
  bind_enum<Objective>(m, "What a plan minimises: the joint distance, then Eq. 11 ('length'), or T ('time').");
  bind_enum<PathFamily>(m, "The path's family: one polynomial per joint ('single'), a C3 chain ('pieces'), or 'auto'.");
  bind_enum<Status>(m, "How a plan ended.");
  bind_enum<Elbow>(m, "The elbow branch of a 3-link pose.");
}

}  // namespace heptaplan::python

PYBIND11_MODULE(_heptaplan, m) {
  using namespace heptaplan::python;
  m.doc() = "heptaplan's C++ core, io and report, bound with pybind11 (use the heptaplan package).";
  m.attr("__version__") = HEPTAPLAN_VERSION;
  translate_filesystem_errors();
  bind_enums(m);
  bind_problem(m);
  bind_result(m);
  bind_io(m);
  bind_report(m);
}
