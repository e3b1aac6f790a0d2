#include "ui/model/blend_list.h"

#include <algorithm>
#include <cstdio>

namespace manimo::ui {

std::vector<BlendRow> blend_rows(const std::vector<int>& neighbors,
                                 const std::vector<double>& weights,
                                 const std::vector<std::string>& point_names, int point_count) {
  std::vector<BlendRow> rows;
  for (size_t i = 0; i < neighbors.size() && i < weights.size(); ++i) {
    const int n = neighbors[i];
    const double w = std::min(weights[i], 1.0);
    if (n < 0 || n >= point_count || !(w > 0)) continue;
    char number[32];
    std::snprintf(number, sizeof number, "%.2f", w);
    if (std::string(number) == "0.00") continue;  // below what the list can show
    const std::string name = n < static_cast<int>(point_names.size()) && !point_names[n].empty()
                                 ? point_names[n]
                                 : "#" + std::to_string(n);
    rows.push_back({n, w, std::string(number) + "  " + name});
  }
  return rows;
}

std::vector<std::string> blend_list_lines(const std::vector<BlendRow>& rows, size_t max_lines) {
  std::vector<std::string> lines;
  if (max_lines == 0) return lines;
  const bool more = rows.size() > max_lines;
  for (size_t i = 0; i < rows.size() && lines.size() < max_lines - (more ? 1 : 0); ++i)
    lines.push_back(rows[i].text);
  if (more) lines.push_back("+ " + std::to_string(rows.size() - lines.size()) + " more");
  return lines;
}

}  // namespace manimo::ui
