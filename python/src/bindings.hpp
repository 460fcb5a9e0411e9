// The sipline Python module: one binding function per layer (each in its own translation unit,
// so that the template instantiations of a layer compile once) and the numpy helpers they share.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <sipline/dynamics/model.hpp>
#include <string>

namespace sipline::python {

namespace py = pybind11;

// An argument that numpy turns into an array (a list, a tuple, an array of any dtype): checked
// and converted by toRows / toVector / toMatrix, so that a bad one gets their messages. In
// signatures (help(), the .pyi stubs) it is numpy.typing.ArrayLike.
class ArrayLike : public py::object {
 public:
  static bool anyObject(PyObject* /*unused*/) { return true; }
  PYBIND11_OBJECT_DEFAULT(ArrayLike, py::object, anyObject)
};

void bindTaylor(py::module_& m);
void bindBSpline(py::module_& m);
void bindDynamics(py::module_& m);
void bindSip(py::module_& m);
void bindMotion(py::module_& m);  // motion_bindings.cpp: motions planned elsewhere

// A Python sipline.Model owning `model`, remembering the URDF (a path, whose file is read, or
// the XML text), root link and base (fixed or free) it was read with: what its pickle holds
// (sipline/_travel.py).
py::object modelObject(Model model, const std::string& urdf, const std::string& root_link,
                       bool free_base = false);

// A float64 array of shape (n,) or (k, n) as rows of a row-major matrix, checked: the shape
// (ValueError "where: name must have shape (n,) or (k, n) with n = ..., got (...)") and every
// entry finite (ValueError naming the entry). `batched` tells which shape came in.
struct Rows {
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> values;
  bool batched = false;
};
Rows toRows(const py::handle& array, const char* where, const char* name, Eigen::Index n);

// A finite float64 vector of length n (n < 0: any length), else ValueError naming the argument.
Eigen::VectorXd toVector(const py::handle& array, const char* where, const char* name,
                         Eigen::Index n = -1);
// A finite float64 matrix (rows x cols, -1: any), else ValueError naming the argument.
Eigen::MatrixXd toMatrix(const py::handle& array, const char* where, const char* name,
                         Eigen::Index rows = -1, Eigen::Index cols = -1);

// A fresh numpy array holding a copy of v / m.
py::array_t<double> toNumpy(const Eigen::VectorXd& v);
py::array_t<double> toNumpy(const Eigen::MatrixXd& m);

}  // namespace sipline::python

namespace pybind11::detail {
template <>
struct handle_type_name<sipline::python::ArrayLike> {
  static constexpr auto name = const_name("numpy.typing.ArrayLike");
};
}  // namespace pybind11::detail
