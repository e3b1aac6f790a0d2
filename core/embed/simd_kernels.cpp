#include "core/embed/simd_kernels.h"

#include <algorithm>
#include <cmath>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define MANIMO_HAVE_AVX2_KERNEL 1
#endif

namespace manimo {

// Lanes: the main loop takes 8 entries at a time; lane l sums the entries i = l (mod 8).
double squared_column_product_portable(const double* c, const double* x, double* y, long m,
                                       double xj) {
  double acc[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  long i = 0;
  for (; i + 8 <= m; i += 8)
    for (int l = 0; l < 8; ++l) {
      const double a = c[i + l] * c[i + l];
      y[i + l] = std::fma(a, xj, y[i + l]);
      acc[l] = std::fma(a, x[i + l], acc[l]);
    }
  const double t0 = acc[0] + acc[4], t1 = acc[1] + acc[5], t2 = acc[2] + acc[6],
               t3 = acc[3] + acc[7];
  double s = (t0 + t1) + (t2 + t3);
  for (; i < m; ++i) {
    const double a = c[i] * c[i];
    y[i] = std::fma(a, xj, y[i]);
    s = std::fma(a, x[i], s);
  }
  return s;
}

void min_plus_row_portable(double* dist, const double* row, double du, long m) {
  for (long i = 0; i < m; ++i) dist[i] = std::min(dist[i], du + row[i]);
}

#ifdef MANIMO_HAVE_AVX2_KERNEL
namespace {
__attribute__((target("avx2,fma"))) double squared_column_product_avx2(const double* c,
                                                                       const double* x, double* y,
                                                                       long m, double xj) {
  __m256d acc0 = _mm256_setzero_pd(), acc1 = _mm256_setzero_pd();
  const __m256d vj = _mm256_set1_pd(xj);
  long i = 0;
  for (; i + 8 <= m; i += 8) {
    const __m256d c0 = _mm256_loadu_pd(c + i), c1 = _mm256_loadu_pd(c + i + 4);
    const __m256d a0 = _mm256_mul_pd(c0, c0), a1 = _mm256_mul_pd(c1, c1);
    _mm256_storeu_pd(y + i, _mm256_fmadd_pd(a0, vj, _mm256_loadu_pd(y + i)));
    _mm256_storeu_pd(y + i + 4, _mm256_fmadd_pd(a1, vj, _mm256_loadu_pd(y + i + 4)));
    acc0 = _mm256_fmadd_pd(a0, _mm256_loadu_pd(x + i), acc0);
    acc1 = _mm256_fmadd_pd(a1, _mm256_loadu_pd(x + i + 4), acc1);
  }
  double t[4];
  _mm256_storeu_pd(t, _mm256_add_pd(acc0, acc1));
  double s = (t[0] + t[1]) + (t[2] + t[3]);
  for (; i < m; ++i) {
    const double a = c[i] * c[i];
    y[i] = std::fma(a, xj, y[i]);
    s = std::fma(a, x[i], s);
  }
  return s;
}

__attribute__((target("avx2"))) void min_plus_row_avx2(double* dist, const double* row, double du,
                                                       long m) {
  const __m256d vd = _mm256_set1_pd(du);
  long i = 0;
  for (; i + 4 <= m; i += 4) {
    const __m256d cand = _mm256_add_pd(vd, _mm256_loadu_pd(row + i));
    _mm256_storeu_pd(dist + i, _mm256_min_pd(cand, _mm256_loadu_pd(dist + i)));
  }
  for (; i < m; ++i) dist[i] = std::min(dist[i], du + row[i]);
}

bool cpu_has_avx2_fma() {
  static const bool has = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return has;
}
}  // namespace
#endif

double squared_column_product(const double* c, const double* x, double* y, long m, double xj) {
#ifdef MANIMO_HAVE_AVX2_KERNEL
  if (cpu_has_avx2_fma()) return squared_column_product_avx2(c, x, y, m, xj);
#endif
  return squared_column_product_portable(c, x, y, m, xj);
}

}  // namespace manimo

namespace manimo {

void min_plus_row(double* dist, const double* row, double du, long m) {
#ifdef MANIMO_HAVE_AVX2_KERNEL
  if (cpu_has_avx2_fma()) return min_plus_row_avx2(dist, row, du, m);
#endif
  min_plus_row_portable(dist, row, du, m);
}

}  // namespace manimo
