// Where a frame's CPU time goes, thread by thread. On lavapipe the device is the CPU: its queue
// thread runs the vertex stage, clipping, setup and binning, and its `llvmpipe-N` threads rasterise
// and shade. The kernel's per-thread scheduler statistics (/proc/self/task/*/schedstat) say how long
// each thread ran and how long it sat runnable, waiting for a core: a rasteriser that waits while a
// core is idle is the scheduler's doing, not the renderer's.
#pragma once
#include <string>
#include <vector>

namespace shadelab {

// Cumulative figures of one thread of this process, as read at one moment.
struct ThreadSample {
    int tid = 0;
    std::string name;     // its comm: lavapipe's queue thread carries the process's own name
    double run_ms = 0;    // time on a CPU
    double wait_ms = 0;   // time runnable but waiting for a CPU
};

// Every thread of this process now; empty where the kernel has no schedstat files.
std::vector<ThreadSample> sample_threads();

// One thread's share of a stretch of frames, per frame.
struct ThreadUse {
    int tid = 0;
    std::string name;
    bool main = false;    // the thread that records and submits
    double run_ms = 0;
    double wait_ms = 0;
};

// The threads present in both samples that ran at least `min_run_ms` per frame between them, each
// divided by `frames`, busiest first.
std::vector<ThreadUse> thread_use(const std::vector<ThreadSample>& before, const std::vector<ThreadSample>& after,
                                  int frames, double min_run_ms = 0.005);

} // namespace shadelab
