#include "core/space/space_file.h"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/base/atomic_file.h"
#include "core/base/fnv1a.h"
#include "core/base/number_text.h"
#include "core/motion/frame_time.h"
#include "core/space/sample_root_tracks.h"
#include "core/space/space_limits.h"

namespace manimo {
namespace {

constexpr char kMagic[12] = {'M', 'A', 'N', 'I', 'M', 'O', '-', 'S', 'P', 'A', 'C', 'E'};
constexpr size_t kHeaderBytes = kSpaceFileHeaderBytes;
static_assert(kHeaderBytes == 12 + 4 + 8 + 8, "magic, version, size, checksum");
// The payload checksum is FNV-1a 64 seeded with this value (the standard offset basis with
// its last digit lost when the format was written); it is part of the format, so it stays.
constexpr std::uint64_t kChecksumSeed = 1469598103934665603ull;

struct Writer {
  std::string out;
  template <class T>
  void pod(T v) {
    static_assert(std::is_trivially_copyable<T>::value, "pod only");
    out.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  void i32(int v) { pod<std::int32_t>(v); }
  void u32(size_t v) { pod<std::uint32_t>(static_cast<std::uint32_t>(v)); }
  void f64(double v) { pod<double>(v); }
  void str(const std::string& s) {
    u32(s.size());
    out += s;
  }
  void vec3(const Eigen::Vector3d& v) { f64(v.x()), f64(v.y()), f64(v.z()); }
  void doubles(const std::vector<double>& v) {
    u32(v.size());
    for (double d : v) f64(d);
  }
  void matrix(const Eigen::MatrixXd& m) {
    u32(m.rows());
    u32(m.cols());
    for (int r = 0; r < m.rows(); ++r)
      for (int c = 0; c < m.cols(); ++c) f64(m(r, c));
  }
};

// A name from the file as an error message shows it: control bytes (a newline would break
// the one-line message) become '?'.
std::string shown(std::string name) {
  for (char& c : name)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  return name;
}

// Every read is bounds-checked; the first failure sticks and reads return zeros after it.
struct Reader {
  const char* p;
  size_t left;
  std::string problem;

  bool ok() const { return problem.empty(); }
  void fail(const std::string& why) {
    if (problem.empty()) problem = why;
  }
  template <class T>
  T pod() {
    T v{};
    if (!ok()) return v;
    if (left < sizeof(T)) {
      fail("payload ends early");
      return v;
    }
    std::memcpy(&v, p, sizeof(T));
    p += sizeof(T);
    left -= sizeof(T);
    return v;
  }
  int i32() { return pod<std::int32_t>(); }
  // A count whose elements take at least `min_bytes` each, so it cannot exceed the data
  // (compared by division: n * min_bytes may not fit in 64 bits).
  size_t count(std::uint64_t min_bytes) {
    const std::uint32_t n = pod<std::uint32_t>();
    if (ok() && min_bytes > 0 && n > left / min_bytes) fail("a count exceeds the data");
    return ok() ? n : 0;
  }
  double f64() {
    const double d = pod<double>();
    if (ok() && !std::isfinite(d)) fail("a non-finite number");
    return d;
  }
  std::string str() {
    const size_t n = count(1);
    if (!ok()) return {};
    std::string s(p, n);
    p += n;
    left -= n;
    return s;
  }
  Eigen::Vector3d vec3() {
    const double x = f64(), y = f64(), z = f64();
    return {x, y, z};
  }
  std::vector<double> doubles() {
    const size_t n = count(8);
    std::vector<double> v(n);
    for (auto& d : v) d = f64();
    return v;
  }
  Eigen::MatrixXd matrix() {
    const size_t rows = count(0);
    const size_t cols = count(0);
    // rows * cols * 8 may wrap around 2^64 (2^31 x 2^30 does): compare by division.
    if (ok() && cols > 0 && rows > left / 8 / cols)
      fail("a matrix of " + std::to_string(rows) + " x " + std::to_string(cols) +
           " exceeds the data");
    // An empty dimension passes the data check; 4e9 x 0 would still loop 4e9 times.
    if (ok() && (rows > static_cast<size_t>(kMaxSpaceSamples) || cols > 16))
      fail("a matrix of " + std::to_string(rows) + " x " + std::to_string(cols) +
           " is larger than any space's");
    if (!ok()) return {};
    Eigen::MatrixXd m(rows, cols);
    for (size_t r = 0; r < rows; ++r)
      for (size_t c = 0; c < cols; ++c) m(r, c) = f64();
    return m;
  }
};

void write_skeleton(Writer& w, const Skeleton& s) {
  w.u32(s.joints.size());
  for (const Joint& j : s.joints) {
    w.str(j.name);
    w.i32(j.parent);
    w.vec3(j.offset);
    w.u32(j.channels.size());
    for (Channel c : j.channels) w.pod<std::uint8_t>(static_cast<std::uint8_t>(c));
    w.pod<std::uint8_t>(j.has_end_site ? 1 : 0);
    w.str(j.end_site_name);
    w.vec3(j.end_site_offset);
  }
}

Skeleton read_skeleton(Reader& r) {
  Skeleton s;
  const size_t n = r.count(40);
  s.joints.resize(n);
  for (size_t i = 0; i < n && r.ok(); ++i) {
    Joint& j = s.joints[i];
    j.name = r.str();
    j.parent = r.i32();
    if (r.ok() && (j.parent < -1 || j.parent >= static_cast<int>(i) || (i > 0 && j.parent < 0) ||
                   (i == 0 && j.parent != -1)))
      r.fail("joint '" + shown(j.name) + "' has a bad parent index");
    j.offset = r.vec3();
    const size_t channels = r.count(1);
    if (channels > 6) r.fail("joint '" + shown(j.name) + "' has more than 6 channels");
    for (size_t c = 0; c < channels && r.ok(); ++c) {
      const auto v = r.pod<std::uint8_t>();
      if (v > static_cast<std::uint8_t>(Channel::Zrotation)) r.fail("bad channel code");
      j.channels.push_back(static_cast<Channel>(v));
    }
    const auto end = r.pod<std::uint8_t>();
    if (end > 1) r.fail("bad end-site flag");
    j.has_end_site = end == 1;
    j.end_site_name = r.str();
    j.end_site_offset = r.vec3();
  }
  return s;
}

void write_projection_terms(Writer& w, const ProjectionTerms& t) {
  w.i32(t.samples);
  if (!t.stored()) return;
  const NeighborGraph& g = t.graph;
  for (int i = 0; i < t.samples; ++i) {
    // Each edge once, from its lower end; sorted, as knn_graph() and epsilon_graph() keep them.
    std::vector<std::pair<int, double>> up;
    for (int e = g.offsets[i]; e < g.offsets[i + 1]; ++e)
      if (g.targets[e] > i) up.push_back({g.targets[e], g.weights[e]});
    std::sort(up.begin(), up.end());
    w.u32(up.size());
    for (const auto& [j, weight] : up) w.i32(j), w.f64(weight);
  }
  w.u32(t.mean_sq_geodesic.size());
  for (Eigen::Index i = 0; i < t.mean_sq_geodesic.size(); ++i) w.f64(t.mean_sq_geodesic[i]);
  w.matrix(t.axis_weights);
  w.u32(t.offset.size());
  for (Eigen::Index k = 0; k < t.offset.size(); ++k) w.f64(t.offset[k]);
  w.u32(t.pivots.size());
  for (int p : t.pivots) w.i32(p);
  for (Eigen::Index p = 0; p < t.pivot_distances.rows(); ++p)
    for (Eigen::Index i = 0; i < t.pivot_distances.cols(); ++i) w.f64(t.pivot_distances(p, i));
}

// Reads what write_projection_terms() wrote; the caller validates the result against the
// space (validate_projection_terms).
ProjectionTerms read_projection_terms(Reader& r) {
  ProjectionTerms t;
  t.samples = r.i32();
  if (!r.ok() || t.samples == 0) return t;
  if (t.samples < 0 || t.samples > kMaxSpaceSamples) {
    r.fail("projection terms for " + std::to_string(t.samples) + " samples");
    return t;
  }
  const int n = t.samples;
  std::vector<std::pair<int, int>> edges;  // (lower, higher)
  std::vector<double> edge_weights;
  for (int i = 0; i < n && r.ok(); ++i) {
    const size_t k = r.count(12);
    int last = i;
    for (size_t e = 0; e < k && r.ok(); ++e) {
      const int j = r.i32();
      const double weight = r.f64();
      if (r.ok() && (j <= last || j >= n || !(weight >= 0)))
        r.fail("projection graph edge " + std::to_string(i) + "-" + std::to_string(j) +
               " is out of order or out of range");
      last = j;
      edges.push_back({i, j});
      edge_weights.push_back(weight);
    }
  }
  if (!r.ok()) return t;
  // Both directions, each node's edges in increasing target order.
  NeighborGraph& g = t.graph;
  g.node_count = n;
  g.offsets.assign(static_cast<size_t>(n) + 1, 0);
  for (const auto& [a, b] : edges) ++g.offsets[a + 1], ++g.offsets[b + 1];
  for (int i = 0; i < n; ++i) g.offsets[i + 1] += g.offsets[i];
  g.targets.resize(2 * edges.size());
  g.weights.resize(2 * edges.size());
  std::vector<int> fill(g.offsets.begin(), g.offsets.end() - 1);
  for (size_t e = 0; e < edges.size(); ++e) {  // lower ends first: targets below i come sorted
    const auto [a, b] = edges[e];
    g.targets[fill[b]] = a, g.weights[fill[b]++] = edge_weights[e];
  }
  for (size_t e = 0; e < edges.size(); ++e) {
    const auto [a, b] = edges[e];
    g.targets[fill[a]] = b, g.weights[fill[a]++] = edge_weights[e];
  }
  const size_t means = r.count(8);
  if (r.ok() && means != static_cast<size_t>(n))
    r.fail(std::to_string(means) + " projection geodesic means for " + std::to_string(n) +
           " samples");
  t.mean_sq_geodesic.resize(static_cast<Eigen::Index>(means));
  for (size_t i = 0; i < means && r.ok(); ++i) t.mean_sq_geodesic[i] = r.f64();
  t.axis_weights = r.matrix();
  const size_t dims = r.count(8);
  if (r.ok() && dims > 16) r.fail("a projection offset of " + std::to_string(dims) + " values");
  t.offset.resize(static_cast<Eigen::Index>(r.ok() ? dims : 0));
  for (Eigen::Index k = 0; k < t.offset.size() && r.ok(); ++k) t.offset[k] = r.f64();
  const size_t pivots = r.count(4);
  if (r.ok() && (pivots < 1 || pivots > static_cast<size_t>(kMaxProjectionPivots)))
    r.fail(std::to_string(pivots) + " projection pivots (1 to " +
           std::to_string(kMaxProjectionPivots) + ")");
  for (size_t p = 0; p < pivots && r.ok(); ++p) t.pivots.push_back(r.i32());
  // pivots <= 32 and n <= kMaxSpaceSamples: the product cannot overflow.
  if (r.ok() && pivots * static_cast<size_t>(n) > r.left / 8) r.fail("payload ends early");
  if (!r.ok()) return t;
  t.pivot_distances.resize(static_cast<Eigen::Index>(pivots), n);
  for (size_t p = 0; p < pivots; ++p)
    for (int i = 0; i < n; ++i) t.pivot_distances(p, i) = r.f64();
  return t;
}

void write_motion_frames(Writer& w, const Motion& m) {
  for (const auto& q : m.rotations) w.f64(q.w()), w.f64(q.x()), w.f64(q.y()), w.f64(q.z());
  for (const auto& t : m.translations) w.vec3(t);
}

}  // namespace

std::string encode_space(const Space& s) {
  Writer w;
  const SpaceParameters& p = s.parameters;
  w.i32(p.dims);
  w.i32(p.neighbors);
  w.f64(p.epsilon);
  w.i32(p.samples);
  w.f64(p.lambda);
  w.f64(p.time_limit_s);
  w.i32(p.frames);
  w.pod<std::uint8_t>(p.cycle == CycleMode::Auto ? 0 : 1);
  w.pod<std::uint64_t>(p.seed);
  w.i32(p.passes);

  w.f64(s.frame_time_s);
  w.i32(s.frames);
  w.i32(s.body_root);
  w.vec3(s.body_forward_local);
  w.i32(s.reference);
  w.pod<std::uint8_t>(s.cyclic ? 1 : 0);
  w.i32(s.neighbors_used);
  write_skeleton(w, s.skeleton);

  w.u32(s.clips.size());
  for (size_t i = 0; i < s.clips.size(); ++i) {
    const SpaceClip& c = s.clips[i];
    w.str(c.name);
    w.str(c.file);
    w.str(c.label);
    w.i32(c.source_frames);
    w.i32(c.cycle_begin);
    w.i32(c.cycle_end);
    w.doubles(c.warp);
    w.f64(s.samples[i].frame_time_s);
    write_motion_frames(w, s.samples[i]);
  }
  w.u32(s.recipes.size());
  for (const SampleRecipe& r : s.recipes) {
    w.u32(r.sources.size());
    for (size_t k = 0; k < r.sources.size(); ++k) w.i32(r.sources[k]), w.f64(r.weights[k]);
  }
  w.matrix(s.coords);
  w.matrix(s.clip_coords);
  w.matrix(s.resample_coords);
  w.doubles(s.residual_variance);
  w.doubles(s.clip_residual_variance);
  w.u32(s.notes.size());
  for (const auto& n : s.notes) w.str(n);
  w.pod<std::uint8_t>(static_cast<std::uint8_t>(s.source_convention.up));
  w.pod<std::uint8_t>(static_cast<std::uint8_t>(s.source_convention.unit));
  w.i32(s.placed_samples);
  write_projection_terms(w, s.projection);
  w.str(p.keep_effector);

  return space_file_with_payload(w.out, kSpaceFileVersion);
}

std::string space_file_with_payload(std::string_view payload, unsigned version) {
  Writer file;
  file.out.reserve(kHeaderBytes + payload.size());
  file.out.append(kMagic, sizeof(kMagic));
  file.pod<std::uint32_t>(version);
  file.pod<std::uint64_t>(payload.size());
  file.pod<std::uint64_t>(fnv1a64(payload, kChecksumSeed));
  file.out += payload;
  return file.out;
}

Result<Space> decode_space(const std::string& bytes, const std::string& name, DenseSamples dense) {
  if (bytes.size() < sizeof(kMagic) || std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0)
    return Error{name + ": not a Manimo space file (no MANIMO-SPACE header)"};
  if (bytes.size() < kHeaderBytes)
    return Error{name + ": truncated space file (the header is incomplete)"};
  std::uint32_t version;
  std::uint64_t size, checksum;
  std::memcpy(&version, bytes.data() + 12, 4);
  std::memcpy(&size, bytes.data() + 16, 8);
  std::memcpy(&checksum, bytes.data() + 24, 8);
  if (version < kSpaceFileVersionFirst || version > kSpaceFileVersion)
    return Error{name + ": space file version " + std::to_string(version) +
                 " is not supported (this build reads versions " +
                 std::to_string(kSpaceFileVersionFirst) + " to " +
                 std::to_string(kSpaceFileVersion) + ")"};
  const bool kept_effector = version >= kSpaceFileVersionKeptEffector;
  const bool projection_terms = version >= kSpaceFileVersionProjectionTerms;
  const bool clip_frame_times = version >= kSpaceFileVersionClipFrameTimes;
  const bool with_convention = version >= kSpaceFileVersionWithConvention;
  const std::uint64_t have = bytes.size() - kHeaderBytes;
  if (have < size)
    return Error{name + ": truncated space file (" + std::to_string(have) + " of " +
                 std::to_string(size) + " payload bytes)"};
  if (have > size)
    return Error{name + ": corrupt space file (" + std::to_string(have - size) +
                 " unexpected bytes after the payload)"};
  if (size > kMaxSpaceFileBytes)
    return Error{name + ": " + std::to_string(bytes.size()) +
                 " bytes is larger than any space file (at most " +
                 std::to_string(kMaxSpaceFileBytes) + ")"};
  const char* payload = bytes.data() + kHeaderBytes;
  if (fnv1a64(std::string_view(payload, size), kChecksumSeed) != checksum)
    return Error{name + ": corrupt space file (checksum mismatch; the file was damaged)"};

  Reader r{payload, static_cast<size_t>(size), {}};
  Space s;
  s.file_version = static_cast<int>(version);
  SpaceParameters& p = s.parameters;
  p.dims = r.i32();
  p.neighbors = r.i32();
  p.epsilon = r.f64();
  p.samples = r.i32();
  p.lambda = r.f64();
  p.time_limit_s = r.f64();
  p.frames = r.i32();
  const auto cycle = r.pod<std::uint8_t>();
  if (cycle > 1) r.fail("bad cycle mode");
  p.cycle = cycle == 0 ? CycleMode::Auto : CycleMode::None;
  p.seed = r.pod<std::uint64_t>();
  p.passes = r.i32();
  if (r.ok() && (p.dims < 1 || p.dims > 16 || p.neighbors < 0 || p.epsilon < 0 || p.samples < 0 ||
                 p.lambda < 0 || p.time_limit_s < 0 || p.frames < 0 || p.passes < 1))
    r.fail("bad build parameters");

  s.frame_time_s = r.f64();
  if (r.ok() && !(s.frame_time_s >= kMinFrameTimeS && s.frame_time_s <= kMaxFrameTimeS))
    r.fail("frame time " + number_text(s.frame_time_s) + " s is out of range (" +
           number_text(kMinFrameTimeS) + " to " + number_text(kMaxFrameTimeS) + " seconds)");
  s.frames = r.i32();
  if (r.ok() && s.frames > kMaxSpaceFrames)
    r.fail(std::to_string(s.frames) + " frames; a space holds at most " +
           std::to_string(kMaxSpaceFrames));
  s.body_root = r.i32();
  s.body_forward_local = r.vec3();
  s.reference = r.i32();
  const auto cyclic = r.pod<std::uint8_t>();
  if (cyclic > 1) r.fail("bad cyclic flag");
  s.cyclic = cyclic == 1;
  s.neighbors_used = r.i32();
  s.skeleton = read_skeleton(r);
  const int joints = s.skeleton.joint_count();
  const SharedSkeleton skeleton = share_skeleton(s.skeleton);  // one for every sample
  if (r.ok() && (s.frames < 1 || joints < 1)) r.fail("no frames or no joints");
  // A clip's bytes in the file: names (>= 12), 3 ints, a warp count, and 7 doubles per
  // joint frame. In 64 bits: frames <= kMaxSpaceFrames and joints < 2^32, so it cannot wrap.
  const std::uint64_t per_clip_in_file =
      static_cast<std::uint64_t>(std::max(s.frames, 0)) * static_cast<std::uint64_t>(joints) * 56 +
      28;
  // Refuses a space whose decoded motions would pass the limit, before allocating them.
  auto check_decoded_size = [&](std::uint64_t samples) {
    if (!r.ok()) return;
    if (Status fits = validate_space_size(samples, s.frames, joints); !fits) r.fail(fits.error());
  };

  const size_t clips = r.count(per_clip_in_file + (clip_frame_times ? 8 : 0));
  check_decoded_size(clips);
  for (size_t i = 0; i < clips && r.ok(); ++i) {
    SpaceClip c;
    c.name = r.str();
    c.file = r.str();
    c.label = r.str();
    c.source_frames = r.i32();
    c.cycle_begin = r.i32();
    c.cycle_end = r.i32();
    c.warp = r.doubles();
    const double frame_time_s = clip_frame_times ? r.f64() : s.frame_time_s;
    if (r.ok() && !(frame_time_s >= kMinFrameTimeS && frame_time_s <= kMaxFrameTimeS))
      r.fail("clip " + std::to_string(i) + "'s frame time " + number_text(frame_time_s) +
             " s is out of range");
    Motion m;
    m.set_skeleton(skeleton);
    m.frame_time_s = frame_time_s;
    m.frame_count = s.frames;
    m.rotations.resize(static_cast<size_t>(s.frames) * joints);
    m.translations.resize(m.rotations.size());
    for (auto& q : m.rotations) {
      const double w = r.f64(), x = r.f64(), y = r.f64(), z = r.f64();
      q = Eigen::Quaterniond(w, x, y, z);
    }
    for (auto& t : m.translations) t = r.vec3();
    s.clips.push_back(std::move(c));
    s.samples.push_back(std::move(m));
  }
  const size_t recipes = r.count(4);
  check_decoded_size(static_cast<std::uint64_t>(clips) + recipes);
  for (size_t i = 0; i < recipes && r.ok(); ++i) {
    SampleRecipe rec;
    const size_t k = r.count(12);
    if (k > static_cast<size_t>(kMaxRecipeSources))
      r.fail("a recipe blends " + std::to_string(k) + " samples; at most " +
             std::to_string(kMaxRecipeSources));
    for (size_t j = 0; j < k && r.ok(); ++j) {
      rec.sources.push_back(r.i32());
      rec.weights.push_back(r.f64());
    }
    s.recipes.push_back(std::move(rec));
  }
  s.coords = r.matrix();
  s.clip_coords = r.matrix();
  s.resample_coords = r.matrix();
  s.residual_variance = r.doubles();
  s.clip_residual_variance = r.doubles();
  const size_t notes = r.count(4);
  for (size_t i = 0; i < notes && r.ok(); ++i) s.notes.push_back(r.str());
  if (with_convention && r.ok()) {
    const unsigned up = r.pod<std::uint8_t>(), unit = r.pod<std::uint8_t>();
    if (r.ok() &&
        (up > static_cast<unsigned>(UpAxis::Z) || unit > static_cast<unsigned>(LengthUnit::Inch)))
      r.fail("unknown source convention " + std::to_string(up) + "/" + std::to_string(unit));
    s.source_convention = {static_cast<UpAxis>(up), static_cast<LengthUnit>(unit)};
  }
  if (clip_frame_times && r.ok()) {
    s.placed_samples = r.i32();
    if (r.ok() &&
        (s.placed_samples < 0 || static_cast<size_t>(s.placed_samples) > s.recipes.size()))
      r.fail(std::to_string(s.placed_samples) + " placed samples but " +
             std::to_string(s.recipes.size()) + " dense samples");
  }
  if (projection_terms && r.ok()) s.projection = read_projection_terms(r);
  if (kept_effector && r.ok()) p.keep_effector = r.str();
  if (r.ok() && r.left != 0) r.fail("unread bytes at the end of the payload");
  if (!r.ok()) return Error{name + ": corrupt space file (" + r.problem + ")"};

  // Validate before replaying recipes (they index samples); dense samples are still empty.
  s.samples.resize(s.clips.size() + s.recipes.size());
  std::string problem = validate_space(s).error();
  // k of the ISOMAP graph, which projection rebuilds (0 only for an epsilon graph).
  const int n = s.sample_count();
  const int k_min = p.epsilon > 0 ? 0 : 1;
  if (problem.empty() && (s.neighbors_used < k_min || s.neighbors_used > n - 1))
    problem = "neighbors_used " + std::to_string(s.neighbors_used) + " is not between " +
              std::to_string(k_min) + " and " + std::to_string(n - 1);
  if (problem.empty() && s.projection.stored())
    problem = validate_projection_terms(s.projection, s.clip_count(), s.embedded_count(), s.dims())
                  .error();
  // The kept effector, with the clips' tracks, before the dense samples are replayed with it.
  if (problem.empty()) problem = prepare_effector(s).error();
  if (!problem.empty()) return Error{name + ": corrupt space file (" + problem + ")"};
  if (dense == DenseSamples::Replay) {
    rebuild_dense_samples(s);
  } else if (!s.recipes.empty()) {
    s.pending.assign(s.samples.size(), true);
    std::fill(s.pending.begin(), s.pending.begin() + s.clip_count(), false);
  }
  s.max_spacing = max_nearest_spacing(s.coords);
  update_root_tracks(s);  // the ready samples' (all of them after a replay)
  return s;
}

Status save_space(const std::string& path, const Space& space) {
  return write_file_atomically(path, encode_space(space));
}

Result<Space> load_space(const std::string& path, DenseSamples dense) {
  struct stat st;
  if (::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) &&
      static_cast<std::uint64_t>(st.st_size) > kMaxSpaceFileBytes)
    return Error{path + ": " + std::to_string(st.st_size) +
                 " bytes is larger than any space file (at most " +
                 std::to_string(kMaxSpaceFileBytes) + ")"};
  auto bytes = read_file(path);
  if (!bytes) return Error{bytes.error()};
  return decode_space(*bytes, path, dense);
}

}  // namespace manimo
