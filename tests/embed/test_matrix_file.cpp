// read_matrix_file on .npy files written byte by byte here (NumPy format 1.0: C and Fortran
// order, float64 and float32) and on CSV with and without a header and a name column, and
// every error naming the file (and the line).
#include <doctest/doctest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/embed/matrix_file.h"
#include "test_support.h"

using namespace manimo;

namespace {
template <class T>
void write_npy(const std::string& path, const std::string& descr, bool fortran, int rows, int cols,
               const std::vector<T>& data) {
  std::string dict = "{'descr': '" + descr + "', 'fortran_order': " + (fortran ? "True" : "False") +
                     ", 'shape': (" + std::to_string(rows) + ", " + std::to_string(cols) + "), }";
  while ((10 + dict.size() + 1) % 64 != 0) dict += ' ';
  dict += '\n';
  std::ofstream f(path, std::ios::binary);
  f.write("\x93NUMPY\x01\x00", 8);
  const std::uint16_t len = static_cast<std::uint16_t>(dict.size());
  f.write(reinterpret_cast<const char*>(&len), 2);
  f << dict;
  f.write(reinterpret_cast<const char*>(data.data()),
          static_cast<std::streamsize>(sizeof(T) * data.size()));
}

void write_text(const std::string& path, const std::string& text) { std::ofstream(path) << text; }
}  // namespace

TEST_CASE("read_matrix_file reads .npy in C and Fortran order, float64 and float32") {
  const std::string dir = test::temp_dir("matrix_file");
  Eigen::MatrixXd expect(2, 3);
  expect << 1, 2, 3, 4, 5, 6.5;
  write_npy<double>(dir + "/c.npy", "<f8", false, 2, 3, {1, 2, 3, 4, 5, 6.5});
  write_npy<double>(dir + "/f.npy", "<f8", true, 2, 3, {1, 4, 2, 5, 3, 6.5});
  write_npy<float>(dir + "/c32.npy", "<f4", false, 2, 3, {1, 2, 3, 4, 5, 6.5f});
  for (const char* name : {"c.npy", "f.npy", "c32.npy"}) {
    CAPTURE(name);
    auto m = read_matrix_file(dir + "/" + name);
    REQUIRE(m);
    REQUIRE(m->rows() == 2);
    REQUIRE(m->cols() == 3);
    CHECK((*m - expect).cwiseAbs().maxCoeff() == 0.0);
  }
}

TEST_CASE("read_matrix_file reads CSV: bare numbers, or a header row and a name column") {
  const std::string dir = test::temp_dir("matrix_file_csv");
  write_text(dir + "/bare.csv", "0,1.5\n1.5,0\n");
  write_text(dir + "/named.csv", "name,a,b\r\na,0,1.5\r\nb,1.5,0\r\n\n");
  for (const char* name : {"bare.csv", "named.csv"}) {
    CAPTURE(name);
    auto m = read_matrix_file(dir + "/" + name);
    REQUIRE(m);
    REQUIRE(m->rows() == 2);
    REQUIRE(m->cols() == 2);
    CHECK((*m)(0, 1) == 1.5);
    CHECK((*m)(1, 1) == 0.0);
  }
}

TEST_CASE("read_matrix_file errors name the file and the line") {
  const std::string dir = test::temp_dir("matrix_file_errors");
  auto missing = read_matrix_file(dir + "/absent.csv");
  REQUIRE_FALSE(missing);
  CHECK(missing.error() == dir + "/absent.csv: cannot open the file");
  write_text(dir + "/ragged.csv", "0,1\n1,0,2\n");
  auto ragged = read_matrix_file(dir + "/ragged.csv");
  REQUIRE_FALSE(ragged);
  CHECK(ragged.error() == dir + "/ragged.csv:2: 3 values, the rows before have 2");
  write_text(dir + "/word.csv", "0,1\n1,x\n");
  auto word = read_matrix_file(dir + "/word.csv");
  REQUIRE_FALSE(word);
  CHECK(word.error() == dir + "/word.csv:2: 'x' is not a finite number");
  write_text(dir + "/nan.csv", "0,nan\n1,0\n");
  CHECK_FALSE(read_matrix_file(dir + "/nan.csv"));
  write_text(dir + "/empty.csv", "\n\n");
  auto empty = read_matrix_file(dir + "/empty.csv");
  REQUIRE_FALSE(empty);
  CHECK(empty.error() == dir + "/empty.csv: no numbers in the file");
  write_text(dir + "/bad.npy", "not numpy at all");
  auto bad = read_matrix_file(dir + "/bad.npy");
  REQUIRE_FALSE(bad);
  CHECK(bad.error().rfind(dir + "/bad.npy: not a float64 or float32 .npy array", 0) == 0);
  write_npy<double>(dir + "/3d.npy", "<f8", false, 2, 3, {1, 2, 3, 4, 5, 6});
  {  // rewrite its shape as 1-D
    write_npy<double>(dir + "/1d.npy", "<f8", false, 6, 1, {1, 2, 3, 4, 5, 6});
  }
  auto ok = read_matrix_file(dir + "/1d.npy");
  CHECK(ok);
}
