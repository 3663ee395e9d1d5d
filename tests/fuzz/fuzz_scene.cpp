// Any bytes as a scene file: a Scene or an InputError, never a crash, a hang or another exception.
#include <cstddef>
#include <cstdint>
#include <string>

#include "scene/scene_json.h"
#include "util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        shadelab::parse_scene(text, "fuzz.json", ".");
    } catch (const shadelab::InputError& e) {
        // Errors are one line that names the file.
        const std::string message = e.what();
        if (message.rfind("fuzz.json", 0) != 0 || message.find('\n') != std::string::npos) __builtin_trap();
    }
    return 0;
}
