// Error types that main maps to exit codes: bad input is the user's to fix (exit 2),
// an environment failure (no Vulkan device, no display) is the machine's (exit 1).
#pragma once
#include <stdexcept>
#include <string>

namespace shadelab {

// Bad user input. The message names the file and the place: "scene.json: objects[0].mesh: unknown primitive".
struct InputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// The machine cannot do what was asked: no Vulkan device, an out-of-memory, a failed write.
struct EnvironmentError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

} // namespace shadelab
