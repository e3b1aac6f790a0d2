#include "core/embed/column_isomap.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "core/base/number_text.h"
#include "core/embed/isomap_graph.h"
#include "core/embed/large_isomap.h"

namespace manimo {

Result<ColumnIsomap> isomap_of_columns(RowProjection plan, const IsomapOptions& options) {
  const int n = static_cast<int>(plan.by_column.cols());
  if (plan.basis.cols() == 0) return Error{"ISOMAP of columns: the rows have no projection"};
  if (options.dims < 1)
    return Error{"ISOMAP needs at least 1 dimension, got " + std::to_string(options.dims)};
  const int min_n = std::max(3, options.dims + 1);
  if (n < min_n)
    return Error{"ISOMAP in " + std::to_string(options.dims) + " dimensions needs at least " +
                 std::to_string(min_n) + " clips, got " + std::to_string(n)};
  if (options.neighbors < 0)
    return Error{"ISOMAP: the neighbour count must be positive, got " +
                 std::to_string(options.neighbors)};
  if (options.epsilon < 0 || !std::isfinite(options.epsilon))
    return Error{"ISOMAP: epsilon must be a positive distance, got " +
                 number_text(options.epsilon)};
  if (!plan.by_column.allFinite()) return Error{"ISOMAP: the features are not finite"};
  // (A plan with a basis has rows that differ: all identical rows have no variance.)
  auto chosen = isomap_graph_of_columns(plan, options);
  if (!chosen) return Error{chosen.error()};
  plan = RowProjection();
  if (cancel_requested(options.cancel)) return Error{kCancelledError};
  auto iso = isomap_of_graph(*chosen, options);
  if (!iso) return Error{iso.error()};
  ColumnIsomap r;
  r.iso = std::move(*iso);
  r.graph = std::move(chosen->graph);
  return r;
}

}  // namespace manimo
