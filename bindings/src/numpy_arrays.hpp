#pragma once
/// @file numpy_arrays.hpp  The one numpy helper of satforge._core: float64 inputs (an array or a
/// scalar), states and vectors as (6,) and (3,) arrays, rows of 3 or 6 values ((W,) or (N, W)),
/// inputs of size 1 or N broadcast to N, element-wise maps, and a float for a scalar input.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <initializer_list>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "satforge/core/errors.hpp"
#include "satforge/core/types.hpp"

namespace satforge::python {
namespace py = pybind11;

/// A float64 input in C order: any array or scalar (a scalar is an array of ndim 0).
using input_array = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// "(a, b, ...)": an array's shape for messages.
inline std::string shape_text(const py::array& a) {
  std::ostringstream m;
  m << "(";
  for (py::ssize_t d = 0; d < a.ndim(); ++d) m << (d ? ", " : "") << a.shape(d) << (a.ndim() == 1 ? "," : "");
  m << ")";
  return m.str();
}

// --- one state or vector ----------------------------------------------------------------------

/// The state of 6 values [x, y, z, vx, vy, vz] starting at `row` [m, m/s].
inline cartesian_state state_of(const double* row) {
  return {vec3(row[0], row[1], row[2]), vec3(row[3], row[4], row[5])};
}

/// The state of a (6,) array [m, m/s]; invalid_input "<what>: expected a state [x, y, z, vx, vy,
/// vz] of shape (6,) [m, m/s], got shape (...)" otherwise.
inline cartesian_state state_of(const input_array& a, const char* what = "state") {
  if (a.ndim() != 1 || a.shape(0) != 6) {
    throw invalid_input(std::string(what) + ": expected a state [x, y, z, vx, vy, vz] of shape (6,) [m, m/s], got shape " +
                        shape_text(a));
  }
  return state_of(a.data());
}

/// The vector of a (3,) array; invalid_input "<what>: expected a vector of shape (3,)" otherwise.
inline vec3 vec3_of(const input_array& a, const char* what) {
  if (a.ndim() != 1 || a.shape(0) != 3) {
    throw invalid_input(std::string(what) + ": expected a vector of shape (3,), got shape " + shape_text(a));
  }
  return vec3(a.data()[0], a.data()[1], a.data()[2]);
}

/// Writes a state's 6 values [m, m/s] from `row`.
inline void store(const cartesian_state& s, double* row) {
  for (int j = 0; j < 3; ++j) {
    row[j] = s.r[j];
    row[j + 3] = s.v[j];
  }
}

/// Writes a vector's 3 values from `row`.
inline void store(const vec3& v, double* row) {
  for (int j = 0; j < 3; ++j) row[j] = v[j];
}

/// A (6,) array of a state [m, m/s].
inline py::array_t<double> state_array(const cartesian_state& s) {
  py::array_t<double> out(6);
  store(s, out.mutable_data());
  return out;
}

// --- rows of 3 or 6 values ----------------------------------------------------------------------

/// Rows of `width` values: one (width,) array (`single`) or an (N, width) array.
struct rows_view {
  const double* data = nullptr;
  py::ssize_t count = 0;
  py::ssize_t width = 0;
  bool single = false;
  /// Row i; a view of one row gives it for every i (one row broadcasts).
  const double* row(py::ssize_t i) const { return data + width * (count == 1 ? 0 : i); }
  vec3 vector(py::ssize_t i) const {
    const double* p = row(i);
    return vec3(p[0], p[1], p[2]);
  }
  cartesian_state state(py::ssize_t i) const { return state_of(row(i)); }
};

/// The rows of a (width,) or (N, width) array; invalid_input "<what>: expected an array of shape
/// (W,) or (N, W), got shape (...)" otherwise.
inline rows_view rows_of(const input_array& a, py::ssize_t width, const char* what) {
  if (a.ndim() == 1 && a.shape(0) == width) return {a.data(), 1, width, true};
  if (a.ndim() == 2 && a.shape(1) == width) return {a.data(), a.shape(0), width, false};
  throw invalid_input(std::string(what) + ": expected an array of shape (" + std::to_string(width) + ",) or (N, " +
                      std::to_string(width) + "), got shape " + shape_text(a));
}

/// An output of `count` rows of `width` values: (width,) when `single`, else (count, width).
inline py::array_t<double> rows_output(py::ssize_t count, py::ssize_t width, bool single) {
  return py::array_t<double>(single ? std::vector<py::ssize_t>{width} : std::vector<py::ssize_t>{count, width});
}

/// An output of `in`'s shape: (W,) for one row, else (N, W).
inline py::array_t<double> rows_like(const rows_view& in) { return rows_output(in.count, in.width, in.single); }

/// An (N, 3) array of vectors.
inline py::array_t<double> rows_array(const std::vector<vec3>& v) {
  py::array_t<double> out({static_cast<py::ssize_t>(v.size()), py::ssize_t{3}});
  double* o = out.mutable_data();
  for (std::size_t i = 0; i < v.size(); ++i) store(v[i], o + 3 * i);
  return out;
}

/// An (N, 6) array of states [m, m/s].
inline py::array_t<double> rows_array(const std::vector<cartesian_state>& s) {
  py::array_t<double> out({static_cast<py::ssize_t>(s.size()), py::ssize_t{6}});
  double* o = out.mutable_data();
  for (std::size_t i = 0; i < s.size(); ++i) store(s[i], o + 6 * i);
  return out;
}

/// Applies `convert(const double* in, double* out)` to every row of width W of a (W,) or (N, W)
/// array, with the GIL released; the result has the input's shape.
template <class Convert>
py::array_t<double> map_rows(const input_array& input, py::ssize_t width, const char* what, Convert&& convert) {
  const rows_view in = rows_of(input, width, what);
  py::array_t<double> output = rows_like(in);
  double* out = output.mutable_data();
  {
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < in.count; ++i) convert(in.row(i), out + width * i);
  }
  return output;
}

// --- values: scalars and arrays, broadcast ------------------------------------------------------

/// n values, or one value for all.
struct values {
  const double* data = nullptr;
  std::size_t size = 0;
  double operator[](std::size_t i) const { return data[size == 1 ? 0 : i]; }
};

/// The values of an array of any shape, flat.
inline values values_of(const input_array& a) { return {a.data(), static_cast<std::size_t>(a.size())}; }

/// Inputs of size 1 or N broadcast to N: each a number or an array of any shape (converted to
/// float64); the result has the shape of the first input of size N, or is a scalar when every
/// input has one value. Messages start with `context` (e.g. "jb2008: "; may be empty).
class broadcast {
 public:
  /// invalid_input for an input that is not numbers, sizes other than 1 and N ("<name> has k
  /// values, the other arrays N (give one value or one per point)") and, unless `empty_allowed`
  /// (then the size is 0), an empty input.
  broadcast(const std::string& context, std::initializer_list<std::pair<const char*, py::handle>> inputs,
            bool empty_allowed = false) {
    for (const auto& [name, value] : inputs) {
      input_array a = input_array::ensure(value);
      if (!a) throw invalid_input(context + name + " is not a number or an array of numbers");
      if (a.size() == 0 && !empty_allowed) throw invalid_input(context + name + " is empty");
      m_arrays.push_back(std::move(a));
      m_names.push_back(name);
    }
    for (std::size_t k = 0; k < m_arrays.size(); ++k) {
      const input_array& a = m_arrays[k];
      const auto n = static_cast<std::size_t>(a.size());
      if (n == 0) {
        m_size = 0;
        m_scalar = false;
        m_shape = {0};
        return;
      }
      if (a.ndim() == 0 || n == 1) continue;
      if (m_scalar) {
        m_scalar = false;
        m_size = n;
        m_shape.assign(a.shape(), a.shape() + a.ndim());
      } else if (n != m_size) {
        throw invalid_input(context + m_names[k] + " has " + std::to_string(n) + " values, the other arrays " +
                            std::to_string(m_size) + " (give one value or one per point)");
      }
    }
  }
  /// N (1 for scalars, 0 for an allowed empty input).
  std::size_t size() const { return m_size; }
  /// Every input had one value: the result is one value (a float).
  bool scalar() const { return m_scalar; }
  /// Input k's values.
  values view(std::size_t k) const { return values_of(m_arrays[k]); }
  /// Input k at point i.
  double operator()(std::size_t k, std::size_t i) const { return view(k)[i]; }
  /// An output of the broadcast shape, with a last axis of `extra` values when > 0.
  py::array_t<double> output(py::ssize_t extra = 0) const {
    std::vector<py::ssize_t> shape = m_shape;
    if (extra > 0) shape.push_back(extra);
    return py::array_t<double>(shape);
  }

 private:
  std::vector<input_array> m_arrays;
  std::vector<const char*> m_names;
  std::size_t m_size = 1;
  bool m_scalar = true;
  std::vector<py::ssize_t> m_shape;  // empty for scalars
};

/// The one value of a scalar result as a float, else the array.
inline py::object scalar_or_array(py::array_t<double> out, bool scalar) {
  if (scalar) return py::float_(out.data()[0]);
  return std::move(out);
}

/// f applied to each element of `x` with the GIL released: a float for a scalar, else an array of
/// x's shape. Exceptions propagate (invalid_input -> InvalidInputError).
template <class F>
py::object map_values(const input_array& x, F&& f) {
  if (x.ndim() == 0) return py::float_(f(*x.data()));
  py::array_t<double> out(std::vector<py::ssize_t>(x.shape(), x.shape() + x.ndim()));
  const double* in = x.data();
  double* o = out.mutable_data();
  const py::ssize_t n = x.size();
  {
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < n; ++i) o[i] = f(in[i]);
  }
  return std::move(out);
}

/// The values of a scalar or a 1-D array; invalid_input "<what>: expected a scalar or a 1-D array".
inline std::vector<double> vector_of(const input_array& a, const char* what) {
  if (a.ndim() > 1) throw invalid_input(std::string(what) + ": expected a scalar or a 1-D array");
  return std::vector<double>(a.data(), a.data() + a.size());
}

/// States at each of `times` (a scalar gives (6,), shape (N,) gives (N, 6)), `state_at(t)`
/// computed with the GIL released.
template <class StateAt>
py::array_t<double> states_at(const input_array& times, StateAt&& state_at) {
  if (times.ndim() > 1) throw invalid_input("expected a scalar time or a 1-D array of times [s]");
  const bool scalar = times.ndim() == 0;
  const py::ssize_t n = scalar ? 1 : times.shape(0);
  py::array_t<double> out(scalar ? std::vector<py::ssize_t>{6} : std::vector<py::ssize_t>{n, 6});
  const double* t = times.data();
  double* o = out.mutable_data();
  {
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < n; ++i) store(state_at(t[i]), o + 6 * i);
  }
  return out;
}

}  // namespace satforge::python
