#include "util/interrupt.h"

#include <atomic>
#include <csignal>
#include <cstring>

#include <unistd.h>

namespace shadelab {
namespace {

// The handler may run on any thread, at any moment: it touches only these lock-free atomics and the
// paths they guard, and calls only unlink and _exit, which are async-signal-safe.
constexpr int kSlots = 16;
constexpr size_t kPathBytes = 4096;
enum SlotState : int { kFree = 0, kFilling = 1, kHeld = 2 };
struct Slot {
    std::atomic<int> state{kFree};
    char path[kPathBytes];
};
Slot g_slots[kSlots];
std::atomic<int> g_signal{0};
static_assert(std::atomic<int>::is_always_lock_free);

[[noreturn]] void remove_temps_and_exit(int signal) {
    for (Slot& s : g_slots)
        if (s.state.load() == kHeld) ::unlink(s.path);
    ::_exit(128 + signal);
}

extern "C" void shadelab_exit_on_signal(int signal) { remove_temps_and_exit(signal); }

extern "C" void shadelab_note_signal(int signal) {
    int none = 0;
    if (!g_signal.compare_exchange_strong(none, signal)) remove_temps_and_exit(signal);  // the second one
}

void install(void (*handler)(int)) {
    struct sigaction action {};
    action.sa_handler = handler;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;  // a noted signal must not fail the writes and waits in progress
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
}

} // namespace

void exit_on_interrupt() { install(shadelab_exit_on_signal); }

void stop_on_interrupt() {
    g_signal = 0;
    install(shadelab_note_signal);
}

int interrupt_signal() { return g_signal.load(); }

int interrupted_exit_code(int signal) { return 128 + signal; }

int hold_temp_file(const char* path) {
    const size_t length = std::strlen(path);
    if (length >= kPathBytes) return -1;
    for (int i = 0; i < kSlots; ++i) {
        int expected = kFree;
        if (!g_slots[i].state.compare_exchange_strong(expected, kFilling)) continue;
        std::memcpy(g_slots[i].path, path, length + 1);
        g_slots[i].state = kHeld;
        return i;
    }
    return -1;
}

void release_temp_file(int slot) {
    if (slot >= 0 && slot < kSlots) g_slots[slot].state = kFree;
}

} // namespace shadelab
