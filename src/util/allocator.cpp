#include "util/allocator.h"

#include <cstdlib>
#include <cstring>

#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

namespace shadelab {

void tune_allocator() {
    const char* opt_out = std::getenv("SHADELAB_NO_TUNE");
    if (opt_out && std::strcmp(opt_out, "0") != 0) return;
    mallopt(M_ARENA_MAX, 1);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's largest; larger blocks are mapped and unmapped alone
    // Grow the heap once, by far more than a frame needs, and ask for huge pages over all of it: pages
    // are only faulted in where they are touched, so the unused address space costs nothing.
    constexpr size_t kPad = size_t(256) << 20;
    mallopt(M_TOP_PAD, int(kPad));
    char* before = static_cast<char*>(sbrk(0));
    void* volatile block = std::malloc(size_t(16) << 20);  // below the mmap threshold: from the heap;
                                                           // volatile, or the compiler drops the pair
    char* after = static_cast<char*>(sbrk(0));
    std::free(block);                              // and stays there, below the trim threshold
    mallopt(M_TOP_PAD, 0);
    if (after > before) madvise(before, size_t(after - before), MADV_HUGEPAGE);  // advice: failure is harmless
}

} // namespace shadelab
