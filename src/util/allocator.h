// Process-wide allocator settings for a renderer on lavapipe, where the page faults of fresh memory,
// not the drawing, are much of the cost.
#pragma once

namespace shadelab {

// Sets glibc malloc's options for the whole process; call first thing in main, before any thread
// starts. Figures from the development machine, whose page faults cost about 12 us each:
//  - M_TRIM_THRESHOLD, M_MMAP_THRESHOLD: lavapipe allocates and frees megabytes of vertex and binning
//    storage every frame. With glibc's defaults the freed memory goes back to the kernel, so each frame
//    faults the same pages in again: 332 page faults per bunny frame, 0 with these (CPU time per frame
//    21.8 -> 14.9 ms).
//  - M_ARENA_MAX = 1: lavapipe's threads allocate from arenas of their own otherwise, and glibc unmaps
//    such an arena's heap whenever it is wholly free, whatever the trim threshold; from 3*10^5 triangles
//    on that happened every frame. With one arena: 947,717 page faults -> 5,456 for a triangle sweep,
//    and a 10^6-triangle sphere's frame 124 -> 42 ms (gouraud), 172 -> 44 (phong).
//  - transparent huge pages for the heap: it is grown once by 256 MiB of address space (M_TOP_PAD) and
//    that range advised MADV_HUGEPAGE, so a fresh 4 MiB render target or readback buffer is two faults
//    instead of a thousand: a cold 512x512 `render` faults 4,742 times instead of 10,448, and its
//    readback takes 7.5 ms instead of 25 (medians of 9).
// SHADELAB_NO_TUNE=1 leaves glibc's defaults.
void tune_allocator();

} // namespace shadelab
