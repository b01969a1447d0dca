#pragma once
/// Conversions between the project's types and Python objects (the GIL must be held).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "common/json_input.hpp"
#include "models/tensor.hpp"

namespace geo::python {

namespace py = pybind11;
using models::Mat3;

/// A JSON value as Python objects (dict, list, str, int, float, bool, None).
py::object json_to_py(const Json& j);

/// A 3x3 matrix as a numpy array (a copy).
py::array_t<double> mat3_to_py(const Mat3& m);
/// A 3x3 array-like (nested lists or numpy) as a matrix; throws ValueError for other shapes.
Mat3 py_to_mat3(const py::handle& h, const char* what);

/// A CSV table's body parsed column by column (shortest round-trip decimals, so the values are
/// exactly those written). `data` holds `columns` runs of `rows` values.
struct ParsedTable {
  std::vector<std::string> header;
  std::size_t rows = 0;
  std::vector<double> data;
};
/// Parses CSV text with a header line; throws std::runtime_error on a malformed table.
ParsedTable parse_csv(const std::string& text);

/// The table as a dict column name -> 1D numpy array (views of one (columns, rows) array).
py::dict table_to_py(ParsedTable&& t);

}  // namespace geo::python
