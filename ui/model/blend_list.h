// The samples a synthesis blends as the plot shows them: one row per neighbour whose weight
// is non-zero at the precision printed ("0.03  sample 580"), so the list never says "0.00"
// and the lines drawn to contributing samples are exactly the rows listed.
#pragma once
#include <string>
#include <vector>

namespace manimo::ui {

struct BlendRow {
  int point = -1;     // index into the space's points
  double weight = 0;  // the synthesis weight, in (0, 1]
  std::string text;   // "0.95  sample 277"
};

// Neighbours outside [0, point_count) are left out; a missing name shows the index.
std::vector<BlendRow> blend_rows(const std::vector<int>& neighbors,
                                 const std::vector<double>& weights,
                                 const std::vector<std::string>& point_names, int point_count);

// The list box's lines: the first `max_lines` rows, the last of them replaced by
// "+ N more" when there are more rows than lines.
std::vector<std::string> blend_list_lines(const std::vector<BlendRow>& rows, size_t max_lines);

}  // namespace manimo::ui
