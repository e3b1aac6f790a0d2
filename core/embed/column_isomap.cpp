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
  if (Status valid = check_isomap_options(n, options); !valid) return Error{valid.error()};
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
