#include "util/allocator.h"

#include <cstdlib>
#include <cstring>
#include <string>

#include <unistd.h>

namespace shadelab {

void apply_malloc_tunables(char** argv) {
    const char* opt_out = std::getenv("SHADELAB_NO_TUNE");
    if (opt_out && std::strcmp(opt_out, "0") != 0) return;
    const char* current = std::getenv("GLIBC_TUNABLES");
    if (current && std::strstr(current, "glibc.malloc.hugetlb")) return;  // tuned already, by us or the user
    // What the user had, for the programs `bench` runs beside shadelab (glmark2), which run as they ship.
    setenv("SHADELAB_USER_GLIBC_TUNABLES", current ? current : "", 1);
    std::string value = current && *current ? std::string(current) + ":" + kMallocTunables : kMallocTunables;
    if (setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0) return;
    execv("/proc/self/exe", argv);
    // exec failed (no /proc, say): carry on with the defaults.
}

} // namespace shadelab
