// Shared pieces of the benchmarks: where the real data is, the data sets built once per run,
// latency percentiles, and .npy files for the Python references (scripts/bench.sh).
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/space/space.h"
#include "core/space/space_builder.h"

namespace manimo::bench {

// ../shared/data/bandai (or $MANIMO_BANDAI_DIR), "" when absent.
std::string bandai_dir();
// Sorted .bvh files of `dir` whose names contain `contains`.
std::vector<std::string> bvh_files(const std::string& dir, const std::string& contains = "");
// What a benchmark reports (SkipWithError) when the real data is absent.
extern const char* const kNoBandai;

std::string read_whole_file(const std::string& path);

// The editor's demo build parameters for a group ("grab", "walk", "step_over"), as
// ui/actions/demo_library.cpp demo_build_params: 600 samples, 1 s limit, cycles cut for walks.
SpaceParameters demo_parameters(const std::string& group);
std::string demo_dir(const std::string& group);  // assets/demo/GROUP
// Reads the files (file stems as names) and builds a space.
Result<Space> build_space_from_files(const std::vector<std::string>& files,
                                     const SpaceParameters& parameters,
                                     BuildStats* stats = nullptr);

// Built once per process and shared by the benchmarks that need them. Each returns nullptr
// (and sets `why`) when its data is absent or the build fails.
// The 35 Bandai walks, parameters as the reference `manimo build --samples 2000`.
const Space* bandai_walk_space(std::string& why);
// The demo grab and walk spaces with the editor's demo parameters (600 samples, 1 s limit).
const Space* demo_space(const std::string& group, std::string& why);

// Mean and p-th percentile (p in [0, 100], nearest rank) of latencies.
double mean_of(const std::vector<double>& v);
double percentile(std::vector<double> v, double p);

// $MANIMO_BENCH_OUT, or "" (then nothing is written for the references).
std::string reference_dir();
// Writes `m` as a NumPy .npy file (float64, Fortran order: Eigen's layout). False on failure.
bool write_npy(const std::string& path, const Eigen::MatrixXd& m);

}  // namespace manimo::bench
