#include "convert.h"

#include <cmath>

#include <yieldtrack/model/errors.h>

namespace yieldtrack::python {
namespace {

std::string child(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

io::Json number(const py::handle& value, const std::string& path) {
  const double x = py::float_(py::reinterpret_borrow<py::object>(value)).cast<double>();
  if (!std::isfinite(x)) throw InputError(path, format_number(x), "must be a finite number");
  return x;
}

void convert(const py::handle& value, const std::string& path, JsonInput& out, io::Json& json);

void convert_dict(const py::dict& dict, const std::string& path, JsonInput& out, io::Json& json) {
  json = io::Json::object();
  for (auto item : dict) {
    if (!py::isinstance<py::str>(item.first)) {
      throw InputError(path, brief_repr(item.first), "keys must be strings");
    }
    const std::string key = item.first.cast<std::string>();
    convert(item.second, child(path, key), out, json[key]);
  }
}

void convert_sequence(const py::handle& value, const std::string& path, JsonInput& out,
                      io::Json& json) {
  json = io::Json::array();
  std::size_t i = 0;
  for (auto element : value) {
    json.push_back(nullptr);
    convert(element, path + "[" + std::to_string(i++) + "]", out, json.back());
  }
}

void convert(const py::handle& value, const std::string& path, JsonInput& out, io::Json& json) {
  static_assert(sizeof(long long) == 8);
  if (value.is_none()) {
    json = nullptr;
  } else if (py::isinstance<py::bool_>(value) ||
             py::isinstance(value, py::module_::import("numpy").attr("bool_"))) {
    json = value.cast<bool>();
  } else if (py::isinstance<py::int_>(value) ||
             py::isinstance(value, py::module_::import("numpy").attr("integer"))) {
    json = py::int_(py::reinterpret_borrow<py::object>(value)).cast<long long>();
  } else if (py::isinstance<py::float_>(value) ||
             py::isinstance(value, py::module_::import("numpy").attr("floating"))) {
    json = number(value, path);
  } else if (py::isinstance<py::str>(value)) {
    json = value.cast<std::string>();
  } else if (py::isinstance(value, py::module_::import("os").attr("PathLike"))) {
    json = py::str(py::module_::import("os").attr("fspath")(value)).cast<std::string>();
  } else if (py::isinstance<py::dict>(value)) {
    convert_dict(value.cast<py::dict>(), path, out, json);
  } else if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    convert_sequence(value, path, out, json);
  } else if (py::isinstance<py::array>(value)) {
    convert_sequence(value.attr("tolist")(), path, out, json);
  } else if (py::hasattr(value, "_yieldtrack_document")) {  // a yieldtrack input object
    convert(value.attr("_yieldtrack_document")(path), path, out, json);
  } else if (PyCallable_Check(value.ptr())) {
    out.callables.push_back({path, py::reinterpret_borrow<py::object>(value)});
    json = "1";
  } else {
    throw InputError(path, brief_repr(value),
                     "must be a JSON value (dict, list, str, number, bool or None) or a callable "
                     "where a formula is accepted");
  }
}

}  // namespace

std::string brief_repr(const py::handle& value) {
  std::string text = py::repr(value).cast<std::string>();
  return text.size() > 60 ? text.substr(0, 57) + "..." : text;
}

JsonInput to_json(const py::handle& value, const std::string& path) {
  JsonInput out;
  convert(value, path, out, out.json);
  return out;
}

py::object from_json(const io::Json& json) {
  switch (json.type()) {
    case io::Json::value_t::null:
      return py::none();
    case io::Json::value_t::boolean:
      return py::bool_(json.get<bool>());
    case io::Json::value_t::number_integer:
      return py::int_(json.get<long long>());
    case io::Json::value_t::number_unsigned:
      return py::int_(json.get<unsigned long long>());
    case io::Json::value_t::number_float:
      return py::float_(json.get<double>());
    case io::Json::value_t::string:
      return py::str(json.get<std::string>());
    case io::Json::value_t::array: {
      py::list list;
      for (const auto& element : json) list.append(from_json(element));
      return list;
    }
    case io::Json::value_t::object: {
      py::dict dict;
      for (auto it = json.begin(); it != json.end(); ++it) dict[py::str(it.key())] = from_json(*it);
      return dict;
    }
    default:
      return py::none();
  }
}

py::array_t<double> view(const std::vector<double>& values, const py::handle& owner) {
  py::array_t<double> array({static_cast<py::ssize_t>(values.size())}, {sizeof(double)},
                            values.data(), owner);
  py::detail::array_proxy(array.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return array;
}

py::array finite_array(const py::handle& values, const std::string& field) {
  py::array array;
  try {
    py::module_ numpy = py::module_::import("numpy");
    if (py::isinstance<py::str>(values) || py::isinstance<py::bytes>(values)) {
      throw py::type_error("text");
    }
    array = py::reinterpret_borrow<py::array>(
        numpy.attr("array")(values, "float64", py::arg("order") = "C"));
  } catch (const py::error_already_set&) {
    throw InputError(field, brief_repr(values), "must be a number or an array of numbers");
  } catch (const py::type_error&) {
    throw InputError(field, brief_repr(values), "must be a number or an array of numbers");
  }
  const double* data = static_cast<const double*>(array.data());
  for (py::ssize_t i = 0; i < array.size(); ++i) {
    if (!std::isfinite(data[i])) {
      throw InputError(field, format_number(data[i]), "must be finite");
    }
  }
  return array;
}

double finite_number(const py::handle& value, const std::string& field) {
  py::array array = finite_array(value, field);
  if (array.ndim() != 0) throw InputError(field, brief_repr(value), "must be a number");
  return *static_cast<const double*>(array.data());
}

std::string fspath(const py::handle& path) {
  return py::str(py::module_::import("os").attr("fspath")(path)).cast<std::string>();
}

}  // namespace yieldtrack::python
