// An image or window size as the command line gives it: "WxH".
#pragma once
#include <cstdint>
#include <string>

namespace shadelab {

// "WxH" -> width and height, each 1 to 999999999; throws InputError("--size TEXT: ...") if malformed or
// zero. The device's own limits are checked where the target or the window is made.
void parse_size(const std::string& text, uint32_t& width, uint32_t& height);

} // namespace shadelab
