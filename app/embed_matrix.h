// `manimo embed --from-distances D.npy|D.csv` / `--from-points X.npy|X.csv`: ISOMAP of a
// given matrix instead of BVH clips, so Manimo's ISOMAP can be compared with other
// implementations on any data (bench/swiss_roll.py runs it beside scikit-learn).
#pragma once
#include <string>

namespace manimo::app {

struct EmbedMatrixArgs {
  std::string distances_path;  // n x n symmetric distances
  std::string points_path;     // n x D points (Euclidean distances; landmarks need no n x n)
  std::string coords_path;     // output CSV: name (the row index), x1..xd
  int dims = 2;
  int neighbors = 0;     // 0: default_neighbor_count(n)
  double epsilon = 0.0;  // > 0: epsilon-ball graph
  int landmarks = 0;     // > 0: landmark ISOMAP with this many landmarks
  bool json = false;     // stage timings as one JSON object on stdout
};

// Exit code; one-line errors on stderr.
int run_embed_matrix(const EmbedMatrixArgs& args);

}  // namespace manimo::app
