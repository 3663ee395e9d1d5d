// Process-wide allocator settings for a renderer on lavapipe.
#pragma once
#include <malloc.h>

namespace shadelab {

// lavapipe allocates and frees its per-frame vertex and binning storage (megabytes) every frame. With
// glibc's defaults the freed memory goes back to the kernel (heap trimming, or munmap of chunks above
// the mmap threshold), so each frame faults the same pages in again: 151,549 page faults for 320 bunny
// frames, against 21,187 with these settings. Keeping freed memory in the heap costs at most the
// largest frame's storage, which the next frame needs again anyway.
inline void keep_freed_memory() {
    mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's largest allowed value
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
}

} // namespace shadelab
