// `manimo embed INPUT... --coords Y.csv [--distances D.csv] [--dims 2] [--neighbors K]
// [--cycle auto|none] [--frames L] [--print-weights]`: ISOMAP of the input clips alone (no
// dense resampling). With --from-distances D.npy|D.csv or --from-points X.npy|X.csv instead
// of clips: ISOMAP (or landmark ISOMAP, --landmarks M) of that matrix (app/embed_matrix.h). Read ->
// preprocess -> features -> feature distances -> ISOMAP; writes the coordinates and, on request,
// the distance matrix that was fed to ISOMAP, so an independent ISOMAP
// (scripts/isomap_reference.py) can be run on exactly the same input.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/cli_support.h"
#include "app/commands.h"
#include "app/embed_matrix.h"
#include "core/base/atomic_file.h"
#include "core/base/output_path.h"
#include "core/base/utf8.h"
#include "core/bvh/bvh.h"
#include "core/bvh/clip_inputs.h"
#include "core/embed/features.h"
#include "core/embed/isomap.h"
#include "core/prep/preprocess.h"
#include "core/space/space_limits.h"

namespace manimo::app {

namespace {

namespace fs = std::filesystem;

struct EmbedArgs {
  std::vector<std::string> inputs;
  std::string coords_path;
  std::string distances_path;
  int dims = 2;
  int neighbors = 0;
  int frames = 0;
  std::string cycle = "auto";
  bool print_weights = false;
  ConventionArgs convention;
};

std::string csv_number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string coords_csv(const std::vector<std::string>& names, const Eigen::MatrixXd& y) {
  std::string s = "name";
  for (Eigen::Index k = 0; k < y.cols(); ++k) s += ",x" + std::to_string(k + 1);
  s += '\n';
  for (size_t i = 0; i < names.size(); ++i) {
    s += names[i];
    for (Eigen::Index k = 0; k < y.cols(); ++k)
      s += "," + csv_number(y(static_cast<Eigen::Index>(i), k));
    s += '\n';
  }
  return s;
}

std::string distances_csv(const std::vector<std::string>& names, const Eigen::MatrixXd& d) {
  std::string s = "name";
  for (const auto& n : names) s += "," + n;
  s += '\n';
  for (size_t i = 0; i < names.size(); ++i) {
    s += names[i];
    for (Eigen::Index j = 0; j < d.cols(); ++j)
      s += "," + csv_number(d(static_cast<Eigen::Index>(i), j));
    s += '\n';
  }
  return s;
}

void print_weights(const PreparedSet& set, const FeatureBasis& basis) {
  std::printf("joint,depth_below_body_root,weight\n");
  const int root_depth = set.skeleton.depth(set.body_root);
  for (int j = 0; j < set.skeleton.joint_count(); ++j)
    std::printf("%s,%d,%.6g\n", utf8_replacing_invalid(set.skeleton.joints[j].name).c_str(),
                set.skeleton.depth(j) - root_depth, basis.weights[j]);
  std::fflush(stdout);
}

int run_embed(const EmbedArgs& a) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  if (a.coords_path.empty() && !a.print_weights) return fail("embed: --coords Y.csv is required");
  for (const std::string* out : {&a.coords_path, &a.distances_path})
    if (!out->empty())
      if (auto w = check_writable_target(*out); !w) return fail(w.error());
  auto files = expand_bvh_inputs(a.inputs);
  if (!files) return fail(files.error());
  auto read = read_clips(*files, a.convention, "embed");
  if (!read) return fail(read.error());
  std::vector<SourceClip> clips = std::move(*read);
  std::fprintf(stderr, "embed: read %zu clips\n", clips.size());

  PreprocessOptions po;
  po.cycle = a.cycle == "none" ? CycleMode::None : CycleMode::Auto;
  po.frames = a.frames;
  auto set = preprocess(clips, po);
  if (!set) return fail(set.error());
  for (const auto& n : set->notes) std::fprintf(stderr, "embed: %s\n", n.c_str());
  std::fprintf(stderr, "embed: preprocessed to %d frames (reference clip %s)\n", set->frames,
               set->clips[set->reference].name.c_str());

  const FeatureBasis basis = feature_basis(*set);
  if (a.print_weights) print_weights(*set, basis);
  if (a.coords_path.empty()) return 0;

  std::vector<const Motion*> motions;
  std::vector<std::string> names;
  for (const auto& c : set->clips) {
    motions.push_back(&c.motion);
    names.push_back(c.name);
  }
  const auto t1 = clock::now();
  const Eigen::MatrixXd features = feature_matrix(motions, basis);
  const Eigen::MatrixXd distances = pairwise_distances(features);
  IsomapOptions io;
  io.dims = a.dims;
  io.neighbors = a.neighbors;
  auto iso = isomap(distances, io);
  if (!iso) return fail(iso.error());
  const auto t2 = clock::now();
  for (const auto& n : iso->notes) std::fprintf(stderr, "embed: %s\n", n.c_str());
  std::string rv;
  for (size_t d = 0; d < iso->residual_variance.size(); ++d)
    rv += (d ? ", " : "") + std::to_string(d + 1) + ": " +
          csv_number(iso->residual_variance[d]).substr(0, 8);
  std::fprintf(stderr,
               "embed: %d clips, %ld features each, k = %d; residual variance by dimension {%s}\n",
               static_cast<int>(names.size()), static_cast<long>(features.cols()),
               iso->neighbors_used, rv.c_str());

  if (Status s = write_file_atomically(a.coords_path, coords_csv(names, iso->coords)); !s)
    return fail(s.error());
  if (!a.distances_path.empty())
    if (Status s = write_file_atomically(a.distances_path, distances_csv(names, distances)); !s)
      return fail(s.error());
  const double prep_s = std::chrono::duration<double>(t1 - t0).count();
  const double iso_s = std::chrono::duration<double>(t2 - t1).count();
  std::fprintf(stderr, "embed: wrote %s (read + preprocess %.3f s, features + ISOMAP %.3f s)\n",
               a.coords_path.c_str(), prep_s, iso_s);
  return 0;
}

}  // namespace

void add_embed_command(CLI::App& cli, Action& action) {
  auto a = std::make_shared<EmbedArgs>();
  auto m = std::make_shared<EmbedMatrixArgs>();
  CLI::App* embed = cli.add_subcommand(
      "embed", "ISOMAP of the input clips alone (no resampling): write their coordinates as CSV");
  embed->add_option("inputs", a->inputs,
                    "BVH files or folders of them (folders: their .bvh files, sorted)");
  embed->add_option("--from-distances", m->distances_path,
                    "instead of clips: ISOMAP of this N x N distance matrix (.npy or .csv)");
  embed->add_option("--from-points", m->points_path,
                    "instead of clips: ISOMAP of these N points (rows of a .npy or .csv), "
                    "Euclidean distances");
  embed->add_option("--epsilon", m->epsilon, "with --from-*: epsilon-ball graph instead of k-NN")
      ->check(CLI::PositiveNumber);
  embed
      ->add_option("--landmarks", m->landmarks,
                   "with --from-*: landmark ISOMAP with M landmarks (de Silva & Tenenbaum 2003)")
      ->check(CLI::Range(2, 100000000));
  embed->add_flag("--json", m->json,
                  "with --from-*: print the stage timings as JSON (load, graph, geodesic, mds, "
                  "total; seconds, and under \"cpu\" the process CPU time)");
  embed->add_option("--coords", a->coords_path,
                    "output CSV: name,x1,x2,... one row per clip in input order");
  embed->add_option("--distances", a->distances_path,
                    "output CSV: the N x N feature distances fed to ISOMAP");
  embed->add_option("--dims", a->dims, "dimensions of the space")->check(CLI::Range(1, 100));
  embed
      ->add_option("--neighbors", a->neighbors,
                   "k of the k-NN graph (default: round(sqrt(N)) in [4, 12])")
      ->check(CLI::Range(1, 1000000));
  embed
      ->add_option("--cycle", a->cycle,
                   "auto: cut one cycle of cyclic motions; none: keep clips whole")
      ->check(CLI::IsMember({"auto", "none"}));
  embed->add_option("--frames", a->frames, "common length L (default: the reference clip's)")
      ->check(CLI::Range(2, kMaxSpaceFrames));
  add_convention_options(embed, a->convention);
  embed->add_flag("--print-weights", a->print_weights,
                  "print the joint weights of the pose distance (CSV on stdout)");
  embed->callback([&action, a, m] {
    if (!m->distances_path.empty() || !m->points_path.empty()) {
      if (!a->inputs.empty())
        throw CLI::ValidationError("embed",
                                   "give BVH inputs or --from-distances/--from-points, not both");
      m->coords_path = a->coords_path;
      m->dims = a->dims;
      m->neighbors = a->neighbors;
      action = [m] { return run_embed_matrix(*m); };
      return;
    }
    if (a->inputs.empty()) throw CLI::RequiredError("inputs (BVH files or folders)");
    action = [a] { return run_embed(*a); };
  });
}

}  // namespace manimo::app
