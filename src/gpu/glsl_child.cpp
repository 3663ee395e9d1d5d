#include "gpu/glsl_child.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string>

#include <fcntl.h>
#include <poll.h>
#include <pthread.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "util/error.h"

extern char** environ;

// AddressSanitizer reserves terabytes of address space for its shadow memory, so RLIMIT_AS would stop
// it before main; under it the child's memory is bounded by ASan's own allocator instead.
#if defined(__SANITIZE_ADDRESS__)
#define SHADELAB_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SHADELAB_ASAN 1
#endif
#endif

namespace shadelab {
namespace {

// The child's exit codes besides 0 (SPIR-V on stdout).
constexpr int kCompileErrors = 10;  // glslang's messages on stdout
constexpr int kOutOfMemory = 11;    // an allocation failed under the limit
constexpr int kBadRequest = 12;

// Length-prefixed fields ("SIZE\nBYTES"): the source may hold any bytes, NULs included.
void put(std::string& out, const std::string& field) {
    out += std::to_string(field.size());
    out += '\n';
    out += field;
}

bool take(const std::string& in, size_t& at, std::string& field) {
    const size_t end = in.find('\n', at);
    if (end == std::string::npos) return false;
    size_t size = 0;
    const auto [p, ec] = std::from_chars(in.data() + at, in.data() + end, size);
    if (ec != std::errc() || p != in.data() + end || size > in.size() - end - 1) return false;
    field = in.substr(end + 1, size);
    at = end + 1 + size;
    return true;
}

bool take_count(const std::string& in, size_t& at, size_t& count) {
    std::string field;
    if (!take(in, at, field)) return false;
    const auto [p, ec] = std::from_chars(field.data(), field.data() + field.size(), count);
    return ec == std::errc() && p == field.data() + field.size() && count < 1000;
}

double now_s() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

std::string too_large(const std::string& name, const std::string& bound) {
    return name + ": shader too large to compile (" + bound + "; SHADELAB_GLSL_LIMITS=MIB,SECONDS sets the bound)";
}

// The environment the child starts with: this one, and under ASan a limit on its allocator.
std::vector<std::string> child_environment([[maybe_unused]] size_t memory_mib) {
    std::vector<std::string> env;
    std::string asan = "ASAN_OPTIONS=";
    for (char** e = environ; *e; ++e) {
        if (std::strncmp(*e, "ASAN_OPTIONS=", 13) == 0) asan = *e;
        else env.emplace_back(*e);
    }
#ifdef SHADELAB_ASAN
    // malloc_limit_mb makes an allocation past it fail (allocator_may_return_null: as std::bad_alloc,
    // which the child reports as out of memory); hard_rss_limit_mb catches memory it takes otherwise.
    const std::string mib = std::to_string(memory_mib);
    asan += std::string(asan.size() > 13 ? ":" : "") + "malloc_limit_mb=" + mib + ":hard_rss_limit_mb=" + mib +
            ":allocator_may_return_null=1";
#endif
    if (asan.size() > 13) env.push_back(asan);
    return env;
}

// Moves `request` into `in` and everything the child writes out of `out`, until `out` closes or the
// deadline passes (false). Both are non-blocking; a child that dies early closes its end (EPIPE).
bool exchange(int in, int out, const std::string& request, std::string& reply, double deadline) {
    size_t sent = 0;
    if (request.empty()) ::close(in), in = -1;
    char buffer[65536];
    while (true) {
        pollfd fds[2] = {{out, POLLIN, 0}, {in, POLLOUT, 0}};
        const double left = deadline - now_s();
        if (left <= 0) {
            if (in >= 0) ::close(in);
            return false;
        }
        const int n = ::poll(fds, in >= 0 ? 2 : 1, int(std::ceil(left * 1000)));
        if (n < 0 && errno != EINTR) break;
        if (in >= 0 && (fds[1].revents & (POLLOUT | POLLERR | POLLHUP))) {
            const ssize_t w = ::write(in, request.data() + sent, request.size() - sent);
            if (w > 0) sent += size_t(w);
            if ((w < 0 && errno != EAGAIN && errno != EINTR) || sent == request.size()) ::close(in), in = -1;
        }
        if (fds[0].revents & (POLLIN | POLLERR | POLLHUP)) {
            const ssize_t r = ::read(out, buffer, sizeof buffer);
            if (r > 0) reply.append(buffer, size_t(r));
            if (r == 0 || (r < 0 && errno != EAGAIN && errno != EINTR)) break;
        }
    }
    if (in >= 0) ::close(in);
    return true;
}

// waitpid until the deadline; then SIGKILL. Returns the status and whether the deadline passed.
int reap(pid_t pid, double deadline, bool& late) {
    int status = 0;
    while (::waitpid(pid, &status, WNOHANG) == 0) {
        if (now_s() >= deadline) {
            late = true;
            ::kill(pid, SIGKILL);
            ::waitpid(pid, &status, 0);
            break;
        }
        ::usleep(1000);
    }
    return status;
}

} // namespace

CompileBound compile_bound_from_env() {
    CompileBound bound;
    const char* text = std::getenv("SHADELAB_GLSL_LIMITS");
    if (!text || !*text) return bound;
    char* end = nullptr;
    const unsigned long long mib = std::strtoull(text, &end, 10);
    const double seconds = *end == ',' ? std::strtod(end + 1, &end) : 0;
    if (*end != 0 || mib < 64 || mib > (1u << 20) || !(seconds > 0 && seconds <= 3600))
        throw InputError(std::string("SHADELAB_GLSL_LIMITS=") + text + ": expected MIB,SECONDS (64 to 1048576 MiB, up to 3600 s), such as 1024,10");
    bound.memory_mib = size_t(mib);
    bound.seconds = seconds;
    return bound;
}

GlslResult compile_glsl_bounded(const std::string& source, const std::string& name, VkShaderStageFlagBits stage,
                                const std::vector<std::filesystem::path>& include_dirs, const std::vector<std::string>& defines,
                                const CompileBound& bound) {
    std::string request;
    put(request, std::to_string(int(stage)));
    put(request, name);
    put(request, std::to_string(include_dirs.size()));
    for (const auto& d : include_dirs) put(request, d.string());
    put(request, std::to_string(defines.size()));
    for (const auto& d : defines) put(request, d);
    put(request, source);

    int to_child[2], from_child[2];
    if (::pipe2(to_child, O_CLOEXEC) != 0) throw EnvironmentError(std::string("cannot start the GLSL compiler: ") + std::strerror(errno));
    if (::pipe2(from_child, O_CLOEXEC) != 0) {
        ::close(to_child[0]), ::close(to_child[1]);
        throw EnvironmentError(std::string("cannot start the GLSL compiler: ") + std::strerror(errno));
    }
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, to_child[0], 0);
    posix_spawn_file_actions_adddup2(&actions, from_child[1], 1);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);  // the child speaks through its exit code
    const std::string exe = bound.executable.string(), mib = std::to_string(bound.memory_mib), secs = std::to_string(bound.seconds);
    std::vector<char*> argv = {const_cast<char*>(exe.c_str()), const_cast<char*>(kCompileChildCommand), const_cast<char*>(mib.c_str()),
                               const_cast<char*>(secs.c_str()), nullptr};
    std::vector<std::string> env = child_environment(bound.memory_mib);
    std::vector<char*> envp;
    for (std::string& e : env) envp.push_back(e.data());
    envp.push_back(nullptr);
    pid_t pid = 0;
    const int spawned = ::posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), envp.data());
    posix_spawn_file_actions_destroy(&actions);
    ::close(to_child[0]);
    ::close(from_child[1]);
    if (spawned != 0) {
        ::close(to_child[1]), ::close(from_child[0]);
        throw EnvironmentError("cannot start the GLSL compiler " + exe + ": " + std::strerror(spawned));
    }
    ::fcntl(to_child[1], F_SETFL, O_NONBLOCK);
    ::fcntl(from_child[0], F_SETFL, O_NONBLOCK);

    // A child that dies before it has read the request would raise SIGPIPE here: blocked on this
    // thread for the exchange, and taken back if it came.
    sigset_t pipe_signal, before;
    sigemptyset(&pipe_signal);
    sigaddset(&pipe_signal, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &pipe_signal, &before);
    const double deadline = now_s() + bound.seconds;
    std::string reply;
    bool late = !exchange(to_child[1], from_child[0], request, reply, deadline);
    ::close(from_child[0]);
    const timespec zero{0, 0};
    while (sigtimedwait(&pipe_signal, nullptr, &zero) > 0) {
    }
    pthread_sigmask(SIG_SETMASK, &before, nullptr);
    const int status = reap(pid, late ? now_s() : deadline, late);

    GlslResult result;
    const std::string time_bound = "more than " + secs.substr(0, secs.find('.')) + " s", memory_bound = "more than " + mib + " MiB of memory";
    if (late || (WIFSIGNALED(status) && WTERMSIG(status) == SIGXCPU)) {
        result.error = too_large(name, time_bound);
    } else if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && !reply.empty() && reply.size() % 4 == 0) {
        result.spirv.resize(reply.size() / 4);
        std::memcpy(result.spirv.data(), reply.data(), reply.size());
    } else if (WIFEXITED(status) && WEXITSTATUS(status) == kCompileErrors) {
        result.error = reply;
    } else if (WIFSIGNALED(status) && (WTERMSIG(status) == SIGINT || WTERMSIG(status) == SIGTERM)) {
        result.error = name + ": compile interrupted";  // Ctrl-C reaches the child too
    } else if (WIFEXITED(status) && WEXITSTATUS(status) == kBadRequest) {
        throw EnvironmentError("internal: " + exe + " " + kCompileChildCommand + " did not understand its request");
    } else {
        // Out of memory: an allocation failed (exit 11), or glslang, which is built without exceptions,
        // aborted or faulted on one that failed; or the kernel's OOM killer.
        result.error = too_large(name, memory_bound);
    }
    return result;
}

int run_compile_child(int argc, char** argv) {
    if (argc != 4) return kBadRequest;
    [[maybe_unused]] const size_t mib = std::strtoull(argv[2], nullptr, 10);  // the address-space bound, not set under ASan
    const double seconds = std::strtod(argv[3], nullptr);
#ifndef SHADELAB_ASAN
    const rlimit memory{rlim_t(mib) << 20, rlim_t(mib) << 20};
    ::setrlimit(RLIMIT_AS, &memory);
#endif
    const rlim_t cpu = rlim_t(std::ceil(seconds));
    const rlimit time{cpu, cpu + 1};
    ::setrlimit(RLIMIT_CPU, &time);
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);

    std::string request;
    char buffer[65536];
    for (ssize_t n; (n = ::read(0, buffer, sizeof buffer)) != 0;) {
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return kBadRequest;
        request.append(buffer, size_t(n));
    }
    size_t at = 0, dirs = 0, defines = 0;
    std::string stage, name, field, source;
    std::vector<std::filesystem::path> include_dirs;
    std::vector<std::string> define_list;
    if (!take(request, at, stage) || !take(request, at, name) || !take_count(request, at, dirs)) return kBadRequest;
    for (size_t i = 0; i < dirs; ++i) {
        if (!take(request, at, field)) return kBadRequest;
        include_dirs.emplace_back(field);
    }
    if (!take_count(request, at, defines)) return kBadRequest;
    for (size_t i = 0; i < defines; ++i) {
        if (!take(request, at, field)) return kBadRequest;
        define_list.push_back(field);
    }
    if (!take(request, at, source)) return kBadRequest;
    try {
        const GlslResult r = compile_glsl(source, name, VkShaderStageFlagBits(std::atoi(stage.c_str())), include_dirs, define_list);
        const char* data = r.ok() ? reinterpret_cast<const char*>(r.spirv.data()) : r.error.data();
        size_t left = r.ok() ? r.spirv.size() * 4 : r.error.size();
        while (left > 0) {
            const ssize_t w = ::write(1, data, left);
            if (w < 0 && errno == EINTR) continue;
            if (w <= 0) return kBadRequest;
            data += w;
            left -= size_t(w);
        }
        return r.ok() ? 0 : kCompileErrors;
    } catch (const std::bad_alloc&) {
        return kOutOfMemory;
    }
}

} // namespace shadelab
