// The two inner loops of exact ISOMAP, with AVX2 + FMA versions chosen at run time (so the
// binary runs on any x86-64 and elsewhere) and portable versions that give bitwise the same
// results (same lanes, fused multiply-adds and summation order).
#pragma once

namespace manimo {

// Classical MDS's products with the squared distances (core/embed/mds.cpp), one column c of
// the lower triangle: y += (c∘c) xj, and returns (c∘c) . x.
double squared_column_product(const double* c, const double* x, double* y, long m, double xj);

// The portable version, always (for tests).
double squared_column_product_portable(const double* c, const double* x, double* y, long m,
                                       double xj);

// The geodesics' reuse of a known row (core/embed/geodesic.cpp): dist = min(dist, du + row).
void min_plus_row(double* dist, const double* row, double du, long m);
void min_plus_row_portable(double* dist, const double* row, double du, long m);

}  // namespace manimo
