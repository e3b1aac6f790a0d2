#include "core/embed/matrix_file.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>
#include <xtensor/xarray.hpp>
#include <xtensor/xnpy.hpp>

#include "core/base/huge_pages.h"

namespace manimo {

namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

template <class Array>
Result<Eigen::MatrixXd> from_xarray(const Array& a, const std::string& path) {
  if (a.dimension() != 2)
    return Error{path + ": a 2-D array is needed, got " + std::to_string(a.dimension()) + "-D"};
  const Eigen::Index rows = static_cast<Eigen::Index>(a.shape()[0]);
  const Eigen::Index cols = static_cast<Eigen::Index>(a.shape()[1]);
  if (rows == 0 || cols == 0) return Error{path + ": the matrix is empty"};
  using T = typename Array::value_type;
  Eigen::MatrixXd m(rows, cols);
  advise_huge_pages(m.data(), sizeof(double) * m.size());
  const auto& strides = a.strides();
  if (rows == 1 || cols == 1) {
    for (Eigen::Index i = 0; i < rows; ++i)
      for (Eigen::Index j = 0; j < cols; ++j) m(i, j) = static_cast<double>(a(i, j));
  } else if (strides[0] == 1)
    m = Eigen::Map<const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>>(a.data(), rows, cols)
            .template cast<double>();
  else
    m = Eigen::Map<const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
            a.data(), rows, cols)
            .template cast<double>();
  if (!m.allFinite())
    for (Eigen::Index j = 0; j < cols; ++j)
      for (Eigen::Index i = 0; i < rows; ++i)
        if (!std::isfinite(m(i, j)))
          return Error{path + ": entry (" + std::to_string(i) + ", " + std::to_string(j) +
                       ") is not a finite number"};
  return m;
}

Result<Eigen::MatrixXd> read_npy(const std::string& path) {
  std::ifstream probe(path, std::ios::binary);
  if (!probe) return Error{path + ": cannot open the file"};
  char head[128] = {};
  probe.read(head, sizeof head);
  const std::string header(head, static_cast<size_t>(probe.gcount()));
  try {
    if (header.find("'<f4'") != std::string::npos)
      return from_xarray(xt::load_npy<float>(path), path);
    return from_xarray(xt::load_npy<double>(path), path);
  } catch (const std::exception& e) {
    return Error{path + ": not a float64 or float32 .npy array (" + e.what() + ")"};
  }
}

// One CSV field as a number; false when it is not one.
bool parse_number(const std::string& field, double& out) {
  const char* begin = field.c_str();
  while (*begin == ' ' || *begin == '\t') ++begin;
  char* end = nullptr;
  out = std::strtod(begin, &end);
  if (end == begin) return false;
  while (*end == ' ' || *end == '\t' || *end == '\r') ++end;
  return *end == '\0';
}

Result<Eigen::MatrixXd> read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) return Error{path + ": cannot open the file"};
  std::vector<double> values;
  Eigen::Index cols = -1, rows = 0;
  int skip_first_field = -1;  // decided on the first data row
  std::string line, field;
  for (int line_no = 1; std::getline(in, line); ++line_no) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    std::vector<std::string> fields;
    std::stringstream ss(line);
    while (std::getline(ss, field, ',')) fields.push_back(field);
    if (line.back() == ',') fields.emplace_back();
    double v = 0;
    if (rows == 0 && skip_first_field < 0 && fields.size() > 1 && !parse_number(fields[1], v))
      continue;  // a header row
    if (skip_first_field < 0) skip_first_field = parse_number(fields[0], v) ? 0 : 1;
    const Eigen::Index n = static_cast<Eigen::Index>(fields.size()) - skip_first_field;
    if (cols < 0) cols = n;
    if (n != cols)
      return Error{path + ":" + std::to_string(line_no) + ": " + std::to_string(n) +
                   " values, the rows before have " + std::to_string(cols)};
    for (size_t f = static_cast<size_t>(skip_first_field); f < fields.size(); ++f) {
      if (!parse_number(fields[f], v) || !std::isfinite(v))
        return Error{path + ":" + std::to_string(line_no) + ": '" + fields[f] +
                     "' is not a finite number"};
      values.push_back(v);
    }
    ++rows;
  }
  if (rows == 0 || cols <= 0) return Error{path + ": no numbers in the file"};
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index i = 0; i < rows; ++i)
    for (Eigen::Index j = 0; j < cols; ++j) m(i, j) = values[static_cast<size_t>(i * cols + j)];
  return m;
}

}  // namespace

Result<Eigen::MatrixXd> read_matrix_file(const std::string& path) {
  if (ends_with(path, ".npy")) return read_npy(path);
  return read_csv(path);
}

}  // namespace manimo
