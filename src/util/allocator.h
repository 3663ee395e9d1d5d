// Process-wide allocator settings for a renderer on lavapipe, where the page faults of fresh memory,
// not the drawing, are much of the cost.
#pragma once

namespace shadelab {

// The glibc malloc tunables shadelab runs with, and why (figures on the development machine, whose
// page faults cost about 12 us each):
//  - trim_threshold, mmap_threshold: lavapipe allocates and frees megabytes of vertex and binning
//    storage every frame. With glibc's defaults the freed memory goes back to the kernel, so each
//    frame faults the same pages in again: 332 page faults per bunny frame, 0 with these settings
//    (CPU time per frame 21.8 -> 14.9 ms).
//  - hugetlb=1: malloc asks for transparent huge pages, so a fresh 4 MiB render target or readback
//    buffer is two faults instead of a thousand: a cold `render` at 512x512 faults 5,234 times
//    instead of 10,634, and its readback takes 1.8 ms instead of 32.
//  - arena_max=1: lavapipe's threads allocate their binning storage from arenas of their own, and glibc
//    unmaps such an arena's heap whenever it is wholly free, whatever the trim threshold; from 3*10^5
//    triangles on that happened every frame. With one arena: 947,717 page faults -> 5,456 for a
//    triangle sweep, and a 10^6-triangle sphere's frame 124 -> 42 ms (gouraud), 172 -> 44 (phong).
inline constexpr const char* kMallocTunables =
    "glibc.malloc.trim_threshold=1073741824:glibc.malloc.mmap_threshold=33554432:glibc.malloc.hugetlb=1:"
    "glibc.malloc.arena_max=1";

// Tunables are read only when a process starts, so the first start sets GLIBC_TUNABLES (keeping any
// the user set) and executes itself again, once: about 7 ms (`render --help`
// takes 17.8 ms without, 24.4 ms with). Returns only if it did not re-execute
// (already tuned, SHADELAB_NO_TUNE=1 set, or exec failed); argv must be main's.
void apply_malloc_tunables(char** argv);

} // namespace shadelab
