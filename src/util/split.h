// Comma-separated option values ("flat,phong", "8,16,32"), as the command line takes them.
#pragma once
#include <sstream>
#include <string>
#include <vector>

namespace shadelab {

// The non-empty items of `text` between commas, in order.
inline std::vector<std::string> split_commas(const std::string& text) {
    std::vector<std::string> out;
    std::stringstream in(text);
    for (std::string item; std::getline(in, item, ',');)
        if (!item.empty()) out.push_back(item);
    return out;
}

// The items with `separator` between them: the other way round.
inline std::string join(const std::vector<std::string>& items, const std::string& separator) {
    std::string out;
    for (const std::string& item : items) out += (out.empty() ? "" : separator) + item;
    return out;
}

} // namespace shadelab
