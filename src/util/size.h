// An image or window size as the command line gives it: "WxH".
#pragma once
#include <cstdint>
#include <string>

namespace shadelab {

// "WxH" -> width and height, each 1 to 999999999; throws InputError("--size TEXT: ...") if malformed or
// zero. The device's own limits are checked where the target or the window is made.
void parse_size(const std::string& text, uint32_t& width, uint32_t& height);

// An image pixel as --probe gives it: "X,Y", from the top-left corner; throws InputError naming
// `option` if malformed or outside a width x height image.
void parse_pixel(const std::string& option, const std::string& text, uint32_t width, uint32_t height, int& x, int& y);

} // namespace shadelab
