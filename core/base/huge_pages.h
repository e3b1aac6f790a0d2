// Asks the kernel to back a large, not yet touched buffer with transparent huge pages.
// A fresh 128 MB matrix costs about 0.4 s of CPU in 4 KB page faults on this machine and
// 0.02 s with huge pages (NumPy does the same for its large arrays). Only a hint: a no-op
// off Linux, for buffers under 2 MB, or when the kernel has huge pages disabled.
#pragma once
#include <cstddef>
#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace manimo {

inline void advise_huge_pages(void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kPage = 4096;
  if (bytes < (std::size_t{2} << 20)) return;
  std::uintptr_t begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t end = (begin + bytes) & ~(kPage - 1);
  begin = (begin + kPage - 1) & ~(kPage - 1);  // madvise wants page-aligned ranges
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

}  // namespace manimo
