// sipline._sipline — the extension module behind the `sipline` Python package (python/sipline).
// Errors: std::invalid_argument and std::domain_error (bad input, with the C++ message naming
// file, line, key / link, joint) arrive in Python as ValueError, through pybind11's translation;
// wrong argument types as TypeError.
#include <cmath>
#include <sstream>

#include "bindings.hpp"

namespace sipline::python {

namespace {

std::string shapeText(const py::array& a) {
  std::ostringstream s;
  s << "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s << (i ? ", " : "") << a.shape(i);
  s << (a.ndim() == 1 ? ",)" : ")");
  return s.str();
}

void checkFinite(const double* p, py::ssize_t size, const char* where, const char* name,
                 const py::array& a) {
  for (py::ssize_t i = 0; i < size; ++i) {
    if (std::isfinite(p[i])) continue;
    std::ostringstream s;
    s << where << ": " << name << "[";
    if (a.ndim() == 2) {
      s << i / a.shape(1) << ", " << i % a.shape(1);
    } else {
      s << i;
    }
    s << "] is " << p[i] << " (every entry must be finite)";
    throw py::value_error(s.str());
  }
}

py::array_t<double, py::array::c_style | py::array::forcecast> ensureArray(const py::handle& h,
                                                                           const char* where,
                                                                           const char* name) {
  if (h.is_none()) throw py::type_error(std::string(where) + ": " + name + " is None");
  // ensure() converts lists, tuples and other dtypes; it answers an empty handle (error
  // cleared) for what numpy cannot turn into float64.
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(h);
  if (!a) {
    throw py::type_error(std::string(where) + ": " + name + " must be an array of numbers, got " +
                         std::string(py::str(py::type::of(h).attr("__name__"))));
  }
  return a;
}

}  // namespace

Rows toRows(const py::handle& h, const char* where, const char* name, Eigen::Index n) {
  auto a = ensureArray(h, where, name);
  const bool ok = (a.ndim() == 1 && a.shape(0) == n) || (a.ndim() == 2 && a.shape(1) == n);
  if (!ok) {
    throw py::value_error(std::string(where) + ": " + name + " must have shape (" +
                          std::to_string(n) + ",) or (k, " + std::to_string(n) + "), got " +
                          shapeText(a));
  }
  checkFinite(a.data(), a.size(), where, name, a);
  Rows r;
  r.batched = a.ndim() == 2;
  const Eigen::Index k = r.batched ? a.shape(0) : 1;
  r.values =
      Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
          a.data(), k, n);
  return r;
}

Eigen::VectorXd toVector(const py::handle& h, const char* where, const char* name, Eigen::Index n) {
  auto a = ensureArray(h, where, name);
  if (a.ndim() != 1 || (n >= 0 && a.shape(0) != n)) {
    throw py::value_error(std::string(where) + ": " + name + " must have shape (" +
                          (n >= 0 ? std::to_string(n) : std::string("n")) + ",), got " +
                          shapeText(a));
  }
  checkFinite(a.data(), a.size(), where, name, a);
  return Eigen::Map<const Eigen::VectorXd>(a.data(), a.shape(0));
}

Eigen::MatrixXd toMatrix(const py::handle& h, const char* where, const char* name,
                         Eigen::Index rows, Eigen::Index cols) {
  auto a = ensureArray(h, where, name);
  if (a.ndim() != 2 || (rows >= 0 && a.shape(0) != rows) || (cols >= 0 && a.shape(1) != cols)) {
    throw py::value_error(std::string(where) + ": " + name + " must have shape (" +
                          (rows >= 0 ? std::to_string(rows) : std::string("rows")) + ", " +
                          (cols >= 0 ? std::to_string(cols) : std::string("cols")) + "), got " +
                          shapeText(a));
  }
  checkFinite(a.data(), a.size(), where, name, a);
  return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      a.data(), a.shape(0), a.shape(1));
}

py::array_t<double> toNumpy(const Eigen::VectorXd& v) {
  py::array_t<double> out(v.size());
  std::copy(v.data(), v.data() + v.size(), out.mutable_data());
  return out;
}

py::array_t<double> toNumpy(const Eigen::MatrixXd& m) {
  py::array_t<double> out({m.rows(), m.cols()});
  auto w = out.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    for (Eigen::Index j = 0; j < m.cols(); ++j) w(i, j) = m(i, j);
  }
  return out;
}

}  // namespace sipline::python

PYBIND11_MODULE(_sipline, m) {
  m.doc() =
      "sipline: rigorous intervals and Taylor models, URDF dynamics, and motion plans whose "
      "constraints are certified at every instant.";
  sipline::python::bindTaylor(m);
  sipline::python::bindBSpline(m);
  sipline::python::bindDynamics(m);
  sipline::python::bindSip(m);
  sipline::python::bindMotion(m);
}
