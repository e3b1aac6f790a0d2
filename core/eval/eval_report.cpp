#include "core/eval/eval_report.h"

#include <cmath>
#include <cstdio>

namespace manimo {

namespace {

// JSON has no infinity: an impossible match is null.
nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

std::string format(const char* f, double a, double b = 0, double c = 0, double d = 0) {
  char line[256];
  std::snprintf(line, sizeof line, f, a, b, c, d);
  return line;
}

}  // namespace

nlohmann::json eval_report_json(const EvalReport& r) {
  using nlohmann::json;
  const EvalTotals t = eval_totals(r);
  json held = json::array();
  for (const HeldOutResult& h : r.held_out) {
    std::vector<double> point(h.point.data(), h.point.data() + h.point.size());
    std::vector<double> isomap(h.isomap_point.data(),
                               h.isomap_point.data() + h.isomap_point.size());
    held.push_back({{"name", h.name},
                    {"label", h.label},
                    {"point", point},
                    {"isomap_point", isomap},
                    {"outside", h.outside},
                    {"synthesis_error", number(h.synthesis_error)},
                    {"nearest_clip_error", number(h.nearest_clip_error)},
                    {"nearest_sample_error", number(h.nearest_sample_error)},
                    {"no_resampling_error", number(h.no_resampling_error)},
                    {"nearest_clip", h.nearest_clip},
                    {"nearest_style_matches", h.nearest_style_matches},
                    {"jitter_ratio", h.jitter_ratio},
                    {"world_jitter_ratio", h.world_jitter_ratio},
                    {"speed_ratio", h.speed_ratio},
                    {"cadence_ratio", h.cadence_ratio},
                    {"foot_skating", h.foot_skating},
                    {"seam_ratio", h.seam_ratio}});
  }
  json prepared = json::array();
  for (const PreparedResult& p : r.prepared)
    prepared.push_back({{"name", p.name},
                        {"rate_mean", p.rate.mean_step},
                        {"rate_min_ratio", p.rate.min_ratio},
                        {"rate_max_ratio", p.rate.max_ratio},
                        {"frozen", p.rate.frozen},
                        {"skipped", p.rate.skipped},
                        {"jitter_ratio", p.jitter_ratio},
                        {"world_jitter_ratio", p.world_jitter_ratio},
                        {"speed_ratio", p.speed_ratio},
                        {"cadence_ratio", p.cadence_ratio},
                        {"foot_skating", p.foot_skating},
                        {"raw_foot_skating", p.raw_foot_skating},
                        {"seam_ratio", p.seam_ratio},
                        {"raw_seam_ratio", p.raw_seam_ratio}});
  return {{"clips", r.clip_count},
          {"samples", r.sample_count},
          {"frames", r.frames},
          {"cyclic", r.cyclic},
          {"residual_variance", r.residual_variance},
          {"style_nearest_clip", {{"matches", r.style_matches}, {"labelled", r.labelled_clips}}},
          {"coverage",
           {{"grid_points", r.coverage.grid_points},
            {"uncovered", r.coverage.uncovered},
            {"fraction", r.coverage.fraction()},
            {"threshold", r.coverage.threshold}}},
          {"totals",
           {{"held_out", r.held_out.size()},
            {"synthesis_error", number(t.synthesis_error)},
            {"nearest_clip_error", number(t.nearest_clip_error)},
            {"nearest_sample_error", number(t.nearest_sample_error)},
            {"no_resampling_error", number(t.no_resampling_error)},
            {"synthesis_wins", t.synthesis_wins},
            {"held_out_style_1nn", t.style_1nn},
            {"synthesis_jitter_ratio", t.jitter_ratio},
            {"synthesis_world_jitter_ratio", t.world_jitter_ratio},
            {"synthesis_speed_worst_deviation", t.speed_ratio_worst},
            {"synthesis_cadence_worst_deviation", t.cadence_ratio_worst},
            {"prepared_jitter_ratio", t.prepared_jitter_ratio},
            {"prepared_world_jitter_ratio", t.prepared_world_jitter_ratio},
            {"frozen_steps", t.frozen},
            {"skipped_steps", t.skipped},
            {"rate_min_ratio", t.rate_min},
            {"rate_max_ratio", t.rate_max}}},
          {"held_out", held},
          {"prepared", prepared},
          {"notes", r.notes}};
}

std::string eval_summary_text(const EvalReport& r) {
  const EvalTotals t = eval_totals(r);
  std::string s;
  s += format("held out %.0f clips; mean DTW joint error: synthesis %.3f, nearest clip %.3f, ",
              double(r.held_out.size()), t.synthesis_error, t.nearest_clip_error);
  s += format("nearest sample %.3f, no resampling %.3f\n", t.nearest_sample_error,
              t.no_resampling_error);
  const double gain =
      t.nearest_clip_error > 0 ? 100.0 * (1.0 - t.synthesis_error / t.nearest_clip_error) : 0.0;
  s += format(
      "synthesis below the nearest clip by %.1f %%, better on %.0f %% of clips; "
      "held-out 1-NN style %.0f %%\n",
      gain, 100.0 * t.synthesis_wins, 100.0 * t.style_1nn);
  s += format("prepared clips: warp step %.2f-%.2f x mean, %.0f frozen, %.0f skipped; ", t.rate_min,
              t.rate_max, double(t.frozen), double(t.skipped));
  s += format("jitter %.2f x raw (world %.2f x)\n", t.prepared_jitter_ratio,
              t.prepared_world_jitter_ratio);
  s += format(
      "synthesis: jitter %.2f x raw blend (world %.2f x); speed within %.1f %%, "
      "cadence within %.1f %% of the raw blend\n",
      t.jitter_ratio, t.world_jitter_ratio, 100.0 * t.speed_ratio_worst,
      100.0 * t.cadence_ratio_worst);
  s += format("space of all clips: %.0f samples, nearest clip of the same style %.0f",
              double(r.sample_count), double(r.style_matches));
  s += format("/%.0f, residual variance %.4f, uncovered %.2f %% of the hull grid\n",
              double(r.labelled_clips), r.residual_variance, 100.0 * r.coverage.fraction());
  return s;
}

}  // namespace manimo
