#include "util/size.h"

#include <charconv>
#include <string_view>

#include "util/error.h"

namespace shadelab {
namespace {

// 1 to 9 decimal digits and nothing else, as a number.
bool digits_of(std::string_view text, uint32_t& out) {
    if (text.empty() || text.size() > 9) return false;
    for (char c : text)
        if (c < '0' || c > '9') return false;
    return std::from_chars(text.data(), text.data() + text.size(), out).ec == std::errc{};
}

// "A<sep>B", each of A and B 1 to 9 decimal digits, and nothing else.
bool two_numbers(std::string_view text, char sep, uint32_t& a, uint32_t& b) {
    const size_t at = text.find(sep);
    return at != std::string_view::npos && digits_of(text.substr(0, at), a) && digits_of(text.substr(at + 1), b);
}

} // namespace

void parse_size(const std::string& text, uint32_t& width, uint32_t& height) {
    if (!two_numbers(text, 'x', width, height)) throw InputError("--size " + text + ": expected WxH, for example 512x512");
    if (width == 0 || height == 0) throw InputError("--size " + text + ": width and height must be at least 1");
}

void parse_pixel(const std::string& option, const std::string& text, uint32_t width, uint32_t height, int& x, int& y) {
    uint32_t px = 0, py = 0;
    if (!two_numbers(text, ',', px, py))
        throw InputError(option + " " + text + ": expected X,Y, a pixel from the top-left corner, for example 256,256");
    if (px >= width || py >= height)
        throw InputError(option + " " + text + ": outside the " + std::to_string(width) + "x" + std::to_string(height) + " image");
    x = int(px);
    y = int(py);
}

} // namespace shadelab
