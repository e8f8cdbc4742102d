// The papilio executable's global operator new: large blocks are backed by transparent huge pages.
//
// Why: a 1 M-frame capture is ~70 MB of doubles per copy, and on the virtual machines papilio is
// measured on, the first touch of each 4 KiB page costs a fault of ~14 us (docs/performance.md). With
// the kernel's THP mode "madvise" (Debian's default), a block advised MADV_HUGEPAGE faults once per
// 2 MiB instead: reading the 133 MB text capture went from 0.53 s to 0.27 s.
//
// Contract: blocks of k_huge_block_bytes or more come from aligned_alloc(2 MiB) and are advised
// (a failed madvise only loses the speed-up); smaller ones from malloc. Every block is released with
// free(), so this pairs with every operator delete this file replaces; the variants it does not
// (aligned new/delete) come in pairs from the malloc library (tcmalloc in the executable). The library does not do
// this: replacing operator new is the executable's choice, not its users'. Sanitizer builds keep
// their own allocator, which checks new/delete pairing.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>

#include <sys/mman.h>

// The pairing of malloc/aligned_alloc with free below is this file's contract.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

#if defined(__SANITIZE_ADDRESS__)
#define PAPILIO_OWN_OPERATOR_NEW 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(memory_sanitizer)
#define PAPILIO_OWN_OPERATOR_NEW 0
#endif
#endif
#ifndef PAPILIO_OWN_OPERATOR_NEW
#define PAPILIO_OWN_OPERATOR_NEW 1
#endif

#if PAPILIO_OWN_OPERATOR_NEW
namespace {

constexpr std::size_t k_huge_page_bytes = std::size_t(2) << 20;
// One huge page: smaller blocks would gain little and pay up to 2 MiB of alignment slack each in
// address space (never in resident memory: the slack is not touched).
constexpr std::size_t k_huge_block_bytes = k_huge_page_bytes;

void* allocate(std::size_t bytes) noexcept {
  if (bytes < k_huge_block_bytes) return std::malloc(bytes == 0 ? 1 : bytes);
  // Whole huge pages, so that the block's last one can be huge too.
  const std::size_t rounded = (bytes + k_huge_page_bytes - 1) & ~(k_huge_page_bytes - 1);
  void* p = std::aligned_alloc(k_huge_page_bytes, rounded);
  if (p != nullptr) (void)madvise(p, rounded, MADV_HUGEPAGE);
  return p;
}

}  // namespace

void* operator new(std::size_t bytes) {
  for (;;) {
    if (void* p = allocate(bytes)) return p;
    const std::new_handler handler = std::get_new_handler();
    if (handler == nullptr) throw std::bad_alloc();
    handler();
  }
}
void* operator new[](std::size_t bytes) { return ::operator new(bytes); }
void* operator new(std::size_t bytes, const std::nothrow_t&) noexcept { return allocate(bytes); }
void* operator new[](std::size_t bytes, const std::nothrow_t&) noexcept { return allocate(bytes); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
#endif
