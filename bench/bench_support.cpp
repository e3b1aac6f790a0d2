#include "bench/bench_support.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <numeric>

#include "core/base/atomic_file.h"
#include "core/bvh/bvh.h"
#include "core/demo/demo_spaces.h"

namespace manimo::bench {

namespace fs = std::filesystem;

const char* const kNoBandai =
    "SKIPPED: ../shared/data/bandai is absent (set MANIMO_BANDAI_DIR); this benchmark needs the "
    "real data";

std::string bandai_dir() {
  const char* env = std::getenv("MANIMO_BANDAI_DIR");
  const std::string dir = env && *env ? env : MANIMO_BANDAI_DIR;
  std::error_code ec;
  return fs::is_directory(dir, ec) ? dir : "";
}

std::vector<std::string> bvh_files(const std::string& dir, const std::string& contains) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() == ".bvh" && name.find(contains) != std::string::npos)
      out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string read_whole_file(const std::string& path) {
  Result<std::string> text = read_file(path);
  return text ? *text : std::string();
}

Result<Space> build_space_from_files(const std::vector<std::string>& files,
                                     const SpaceParameters& parameters, BuildStats* stats) {
  std::vector<SourceClip> clips;
  for (const std::string& f : files) {
    auto r = read_bvh_clip(f);
    if (!r) return Error{r.error()};
    clips.push_back({fs::path(f).stem().string(), f, std::move(r->motion)});
  }
  return build_space(clips, parameters, {}, nullptr, stats);
}

// The editor's own demo parameters, so the benchmark times what users get.
SpaceParameters demo_parameters(const std::string& group) { return demo_space_parameters(group); }

std::string demo_dir(const std::string& group) {
  return std::string(MANIMO_SOURCE_DIR) + "/assets/demo/" + group;
}

namespace {

struct Cached {
  bool done = false;
  Result<Space> space = Error{"not built"};
};

const Space* cached_build(const std::string& key, const std::vector<std::string>& files,
                          const SpaceParameters& p, std::string& why) {
  static std::mutex mutex;
  static std::map<std::string, Cached> cache;
  std::lock_guard<std::mutex> lock(mutex);
  Cached& c = cache[key];
  if (!c.done) {
    c.space =
        files.empty() ? Result<Space>(Error{key + ": no clips"}) : build_space_from_files(files, p);
    c.done = true;
  }
  if (!c.space) {
    why = key + ": " + c.space.error();
    return nullptr;
  }
  return &*c.space;
}

}  // namespace

const Space* bandai_walk_space(std::string& why) {
  const std::string dir = bandai_dir();
  if (dir.empty()) {
    why = kNoBandai;
    return nullptr;
  }
  SpaceParameters p;  // the CLI defaults, as `manimo build ... --samples 2000`
  p.samples = 2000;
  return cached_build("bandai walks", bvh_files(dir, "_walk_"), p, why);
}

const Space* demo_space(const std::string& group, std::string& why) {
  // The editor's demo parameters (600 samples, 1 s limit, cycles cut for walks, the grabs'
  // kept wrist).
  const SpaceParameters p = demo_space_parameters(group == "step_over" ? "step-over" : group);
  return cached_build("demo " + group,
                      bvh_files(std::string(MANIMO_SOURCE_DIR) + "/assets/demo/" + group), p, why);
}

double mean_of(const std::vector<double>& v) {
  return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t rank = size_t(std::ceil(p / 100.0 * double(v.size())));
  return v[std::min(v.size() - 1, rank == 0 ? 0 : rank - 1)];
}

std::string reference_dir() {
  const char* env = std::getenv("MANIMO_BENCH_OUT");
  return env && *env ? env : "";
}

bool write_npy(const std::string& path, const Eigen::MatrixXd& m) {
  // NPY format 1.0: magic, version, little-endian u16 header length, a Python dict literal
  // padded with spaces to a multiple of 64 bytes (newline last), then the raw data.
  std::string header = "{'descr': '<f8', 'fortran_order': True, 'shape': (" +
                       std::to_string(m.rows()) + ", " + std::to_string(m.cols()) + "), }";
  const size_t unpadded = 10 + header.size() + 1;
  header.append((64 - unpadded % 64) % 64, ' ');
  header += '\n';
  std::string bytes("\x93NUMPY\x01\x00", 8);
  bytes += char(header.size() & 0xff);
  bytes += char(header.size() >> 8);
  bytes += header;
  bytes.append(reinterpret_cast<const char*>(m.data()), m.size() * sizeof(double));
  return bool(write_file_atomically(path, bytes));
}

}  // namespace manimo::bench
