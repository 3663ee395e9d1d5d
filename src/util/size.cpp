#include "util/size.h"

#include <regex>

#include "util/error.h"

namespace shadelab {

void parse_size(const std::string& text, uint32_t& width, uint32_t& height) {
    static const std::regex form(R"((\d{1,9})x(\d{1,9}))");
    std::smatch m;
    if (!std::regex_match(text, m, form)) throw InputError("--size " + text + ": expected WxH, for example 512x512");
    width = uint32_t(std::stoul(m[1]));
    height = uint32_t(std::stoul(m[2]));
    if (width == 0 || height == 0) throw InputError("--size " + text + ": width and height must be at least 1");
}

} // namespace shadelab
