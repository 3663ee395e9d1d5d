#include "bench/glmark2.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include "util/error.h"

extern char** environ;

namespace shadelab {
namespace {

bool on_path(const std::string& program) {
    return std::system(("command -v " + program + " >/dev/null 2>&1").c_str()) == 0;
}

std::string run_capture(const std::string& command) {
    std::string out;
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return out;
    char buffer[4096];
    while (size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
    pclose(pipe);
    return out;
}

void stop_xvfb(pid_t pid) {
    kill(pid, SIGTERM);
    int status = 0;
    waitpid(pid, &status, 0);
}

} // namespace

Glmark2Display::Glmark2Display() {
    if (!on_path("Xvfb")) throw EnvironmentError("glmark2 side-by-side: Xvfb not found (apt-get install xvfb)");
    if (!on_path("glmark2")) throw EnvironmentError("glmark2 side-by-side: glmark2 not found (apt-get install glmark2-x11 glmark2-data)");
    int display = 90;
    while (display < 200 && (std::filesystem::exists("/tmp/.X" + std::to_string(display) + "-lock") ||
                             std::filesystem::exists("/tmp/.X11-unix/X" + std::to_string(display))))
        ++display;
    name_ = ":" + std::to_string(display);
    std::vector<std::string> args{"Xvfb", name_, "-screen", "0", "1024x768x24", "-nolisten", "tcp"};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    pid_t xvfb = 0;
    const int rc = posix_spawnp(&xvfb, "Xvfb", &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) throw EnvironmentError("glmark2 side-by-side: cannot start Xvfb");
    const std::string socket = "/tmp/.X11-unix/X" + std::to_string(display);
    for (int i = 0; i < 100 && !std::filesystem::exists(socket); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (!std::filesystem::exists(socket)) {
        stop_xvfb(xvfb);
        throw EnvironmentError("glmark2 side-by-side: Xvfb " + name_ + " did not start");
    }
    pid_ = int(xvfb);
}

Glmark2Display::~Glmark2Display() {
    stop_xvfb(pid_t(pid_));
}

Glmark2Result parse_glmark2_output(const std::string& text, const std::string& shading) {
    static const std::regex result_line(
        R"((\[shading\][^\n]*FPS:\s*([0-9.]+)\s*FrameTime:\s*([0-9.]+)\s*ms(\s*\(User:\s*([0-9.]+)\s*ms,\s*System:\s*([0-9.]+)\s*ms\))?[^\n]*))");
    Glmark2Result r;
    r.shading = shading;
    std::smatch m;
    if (std::regex_search(text, m, result_line)) {
        r.line = m[1];
        r.fps = std::stod(m[2]);
        r.frame_ms = std::stod(m[3]);
        if (m[4].matched) r.cpu_ms = std::stod(m[5]) + std::stod(m[6]);
    } else {
        r.error = "no result line in glmark2's output";
    }
    return r;
}

Glmark2Result run_glmark2(const Glmark2Display& display, const std::string& shading, const std::string& model,
                          uint32_t width, uint32_t height, double duration_s) {
    char duration[32];
    std::snprintf(duration, sizeof duration, "%.1f", duration_s);
    const std::string cmd = "DISPLAY=" + display.name() + " glmark2 --off-screen -s " + std::to_string(width) + "x" +
                            std::to_string(height) + " -b shading:shading=" + shading + ":model=" + model +
                            ":duration=" + duration + " --results fps:cpu 2>&1";
    return parse_glmark2_output(run_capture(cmd), shading);
}

} // namespace shadelab
