#include "bench/threads.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <time.h>
#include <unistd.h>

namespace shadelab {

std::vector<ThreadSample> sample_threads() {
    std::vector<ThreadSample> out;
    const int caller = int(gettid());
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator("/proc/self/task", ec)) {
        ThreadSample s;
        try {
            s.tid = std::stoi(entry.path().filename().string());
        } catch (...) {
            continue;
        }
        std::ifstream comm(entry.path() / "comm");
        std::getline(comm, s.name);
        // schedstat: ns on a CPU, ns runnable on a run queue, time slices.
        std::ifstream stat(entry.path() / "schedstat");
        unsigned long long run = 0, wait = 0;
        if (!(stat >> run >> wait)) continue;  // exited meanwhile, or no schedstat in this kernel
        s.run_ms = double(run) * 1e-6;
        s.wait_ms = double(wait) * 1e-6;
        // A running thread's schedstat is only as fresh as its last tick or switch, up to a tick
        // behind, and the caller is running. Its own CPU clock is exact (it is what getrusage counts).
        if (s.tid == caller) {
            timespec now{};
            if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now) == 0) s.run_ms = double(now.tv_sec) * 1e3 + double(now.tv_nsec) * 1e-6;
        }
        out.push_back(std::move(s));
    }
    return out;
}

std::vector<ThreadUse> thread_use(const std::vector<ThreadSample>& before, const std::vector<ThreadSample>& after,
                                  int frames, double min_run_ms) {
    std::vector<ThreadUse> out;
    if (frames <= 0) return out;
    const int self = int(getpid());
    for (const ThreadSample& a : after) {
        const auto b = std::find_if(before.begin(), before.end(), [&](const ThreadSample& x) { return x.tid == a.tid; });
        if (b == before.end()) continue;  // started in between: its earlier time is not known
        ThreadUse u{a.tid, a.name, a.tid == self, (a.run_ms - b->run_ms) / frames, (a.wait_ms - b->wait_ms) / frames};
        if (u.run_ms >= min_run_ms) out.push_back(std::move(u));
    }
    std::sort(out.begin(), out.end(), [](const ThreadUse& x, const ThreadUse& y) { return x.run_ms > y.run_ms; });
    return out;
}

} // namespace shadelab
