#include "app/embed_matrix.h"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <nlohmann/json.hpp>
#include <string>

#include "core/base/atomic_file.h"
#include "core/embed/features.h"
#include "core/embed/isomap.h"
#include "core/embed/landmark_isomap.h"
#include "core/embed/matrix_file.h"
#include "core/embed/neighbor_graph.h"

namespace manimo::app {

namespace {

double process_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

int fail(const std::string& message) {
  std::fprintf(stderr, "%s\n", message.c_str());
  return 1;
}

std::string coords_csv(const Eigen::MatrixXd& y) {
  std::string s = "name";
  for (Eigen::Index k = 0; k < y.cols(); ++k) s += ",x" + std::to_string(k + 1);
  s += '\n';
  char buf[40];
  for (Eigen::Index i = 0; i < y.rows(); ++i) {
    s += std::to_string(i);
    for (Eigen::Index k = 0; k < y.cols(); ++k) {
      std::snprintf(buf, sizeof buf, ",%.17g", y(i, k));
      s += buf;
    }
    s += '\n';
  }
  return s;
}

}  // namespace

int run_embed_matrix(const EmbedMatrixArgs& a) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  const double c0 = process_cpu_s();
  if (a.coords_path.empty()) return fail("embed: --coords Y.csv is required");
  if (a.distances_path.empty() == a.points_path.empty())
    return fail("embed: give one of --from-distances D.npy|D.csv and --from-points X.npy|X.csv");
  if (a.neighbors > 0 && a.epsilon > 0)
    return fail("embed: give --neighbors or --epsilon, not both");
  if (a.landmarks > 0 && a.epsilon > 0)
    return fail("embed: --landmarks builds a k-NN graph; use --neighbors, not --epsilon");
  const std::string& input = a.points_path.empty() ? a.distances_path : a.points_path;
  auto matrix = read_matrix_file(input);
  if (!matrix) return fail("embed: " + matrix.error());
  const int n = static_cast<int>(matrix->rows());
  if (a.points_path.empty() && matrix->cols() != n)
    return fail("embed: " + input + ": a distance matrix must be square, got " + std::to_string(n) +
                " x " + std::to_string(matrix->cols()));
  const double load_s = std::chrono::duration<double>(clock::now() - t0).count();
  const double load_cpu = process_cpu_s() - c0;

  nlohmann::json timing = {{"n", n}, {"load", load_s}};
  nlohmann::json cpu = {{"load", load_cpu}};
  Eigen::MatrixXd coords;
  if (a.landmarks > 0) {
    const int k = a.neighbors > 0 ? a.neighbors : default_neighbor_count(n);
    const auto tg = clock::now();
    const double cg = process_cpu_s();
    NeighborGraph graph;
    if (a.points_path.empty())
      graph = knn_graph(*matrix, k);
    else
      graph = knn_graph_of_points(*matrix, k);
    timing["graph"] = std::chrono::duration<double>(clock::now() - tg).count();
    cpu["graph"] = process_cpu_s() - cg;
    const double cl = process_cpu_s();
    auto r = landmark_isomap(graph, a.landmarks, a.dims);
    if (!r) return fail("embed: " + r.error());
    timing["geodesic"] = r->geodesic_s;
    timing["mds"] = r->mds_s;
    cpu["geodesic+mds"] = process_cpu_s() - cl;
    timing["neighbors"] = k;
    timing["landmarks"] = static_cast<int>(r->landmarks.size());
    coords = std::move(r->coords);
  } else {
    Eigen::MatrixXd distances;
    if (!a.points_path.empty()) {
      const auto tp = clock::now();
      const double cp = process_cpu_s();
      distances = pairwise_distances(*matrix);
      timing["distances"] = std::chrono::duration<double>(clock::now() - tp).count();
      cpu["distances"] = process_cpu_s() - cp;
    } else {
      distances = std::move(*matrix);
    }
    IsomapOptions io;
    io.dims = a.dims;
    io.neighbors = a.neighbors;
    io.epsilon = a.epsilon;
    auto r = isomap(std::move(distances), io);  // its memory then holds the geodesics
    if (!r) return fail("embed: " + input + ": " + r.error());
    for (const auto& note : r->notes) std::fprintf(stderr, "embed: %s\n", note.c_str());
    const IsomapTimings& t = r->timings;
    timing["check"] = t.check_s;
    timing["graph"] = t.graph_s;
    timing["geodesic"] = t.geodesic_s;
    timing["mds"] = t.mds_s;
    cpu["check"] = t.check_cpu_s;
    cpu["graph"] = t.graph_cpu_s;
    cpu["geodesic"] = t.geodesic_cpu_s;
    cpu["mds"] = t.mds_cpu_s;
    timing["neighbors"] = r->neighbors_used;
    if (r->epsilon_used > 0) timing["epsilon"] = r->epsilon_used;
    coords = std::move(r->coords);
  }
  if (Status s = write_file_atomically(a.coords_path, coords_csv(coords)); !s)
    return fail(s.error());
  timing["total"] = std::chrono::duration<double>(clock::now() - t0).count();
  cpu["total"] = process_cpu_s() - c0;
  timing["cpu"] = cpu;
  if (a.json)
    std::printf("%s\n", timing.dump().c_str());
  else
    std::fprintf(stderr, "embed: %d points, wrote %s (%.3f s)\n", n, a.coords_path.c_str(),
                 timing["total"].get<double>());
  return 0;
}

}  // namespace manimo::app
