// Reading a matrix given on the command line (`manimo embed --from-distances D.npy|D.csv`,
// `--from-points X.npy|X.csv`): NumPy's .npy (float64 or float32, C or Fortran order, read
// with xtensor) or CSV (numbers separated by commas, one row a line; a header row and a first
// column of names, as `manimo embed --distances` writes them, are skipped).
#pragma once
#include <Eigen/Core>
#include <string>

#include "core/base/result.h"

namespace manimo {

// Errors name the file (and for CSV the line): unreadable, not a 2-D numeric array, ragged
// rows, an empty matrix, or a value that is not a finite number.
Result<Eigen::MatrixXd> read_matrix_file(const std::string& path);

}  // namespace manimo
