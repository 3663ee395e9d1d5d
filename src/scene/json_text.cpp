// JSON text to a DOM, with positions for every error and duplicate keys refused; and the pieces of
// messages (JSON paths, quoted user text) that the scene reader builds from it.
#include "scene/json_text.h"

#include <algorithm>
#include <cstdio>
#include <string_view>
#include <vector>

#include "util/error.h"

namespace shadelab {
namespace {
using json = nlohmann::json;
} // namespace

// User text echoed in a message: quotes and control characters escaped so that the message stays one
// line, and cut short (at a character boundary) so that a huge key does not make a huge message.
std::string quote_text(const std::string& s) {
    std::string out = "\"";
    std::size_t i = 0;
    for (; i < s.size(); ++i) {
        const auto c = static_cast<unsigned char>(s[i]);
        if (out.size() > 64 && (c & 0xC0) != 0x80) break;
        if (c == '"' || c == '\\') {
            out += '\\';
            out += static_cast<char>(c);
        } else if (c < 0x20 || c == 0x7F) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
            out += buf;
        } else {
            out += static_cast<char>(c);
        }
    }
    return out + (i < s.size() ? "...\"" : "\"");
}

// JSON paths as the messages print them: objects[0].mesh.segments, camera.eye[2]. A key that is not a
// plain name (only possible for unknown keys) is printed quoted, so the path stays unambiguous.
std::string child(const std::string& path, const std::string& key) {
    const bool plain = !key.empty() && std::all_of(key.begin(), key.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    });
    if (!plain) return path + "[" + quote_text(key) + "]";
    return path.empty() ? key : path + "." + key;
}

std::string element(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

// Builds the DOM through nlohmann's SAX interface rather than json::parse, for two things json::parse
// does not give: the byte offset of every error (a number overflow such as 1e999 is thrown without
// one), and duplicate keys, which json::parse resolves silently to the last one. A user who adds a
// corrected line below the old one should be told, not have one of them ignored.
struct DomBuilder {
    struct Frame {
        json* node;       // an object or array under construction
        std::string key;  // objects: the key of the value being read
    };
    json root;
    std::vector<Frame> stack;
    std::size_t error_at = 0;     // index of the byte the parse error points at
    std::string error_reason;     // set when the text does not parse
    std::string duplicate_path;   // set when an object repeats a key

    json* add(json v) {
        if (stack.empty()) {
            root = std::move(v);
            return &root;
        }
        Frame& f = stack.back();
        if (f.node->is_array()) {
            f.node->push_back(std::move(v));
            return &f.node->back();
        }
        json& slot = (*f.node)[f.key];
        slot = std::move(v);
        return &slot;
    }
    // Pointers to open containers stay valid: a parent is never appended to while its child is open.
    bool open(json v) {
        json* node = add(std::move(v));
        stack.push_back({node, {}});
        return true;
    }
    bool close() {
        stack.pop_back();
        return true;
    }
    std::string path_to_top() const {
        std::string p;
        for (std::size_t i = 0; i + 1 < stack.size(); ++i) {
            const Frame& f = stack[i];
            p = f.node->is_array() ? element(p, f.node->size() - 1) : child(p, f.key);
        }
        return p;
    }

    bool null() { return add(nullptr) != nullptr; }
    bool boolean(bool b) { return add(b) != nullptr; }
    bool number_integer(json::number_integer_t v) { return add(v) != nullptr; }
    bool number_unsigned(json::number_unsigned_t v) { return add(v) != nullptr; }
    bool number_float(json::number_float_t v, const json::string_t&) { return add(v) != nullptr; }
    bool string(json::string_t& s) { return add(std::move(s)) != nullptr; }
    bool binary(json::binary_t& b) { return add(json::binary(std::move(b))) != nullptr; }
    bool start_object(std::size_t) { return open(json::object()); }
    bool key(json::string_t& k) {
        Frame& f = stack.back();
        // Scene keys sit at most 4 objects deep; anything deeper is rejected by the reader anyway, and
        // not looking there keeps the path in this message short.
        if (stack.size() <= 8 && f.node->contains(k)) {
            duplicate_path = child(path_to_top(), k);
            return false;
        }
        f.key = std::move(k);
        return true;
    }
    bool end_object() { return close(); }
    bool start_array(std::size_t) { return open(json::array()); }
    bool end_array() { return close(); }
    // `byte` counts the bytes read, the offending one included. For a number overflow (406) that is
    // the number's last byte, and the number's start is the better place to point at.
    bool parse_error(std::size_t byte, const std::string& token, const json::exception& e) {
        error_at = byte > 0 ? byte - 1 : 0;
        if (e.id == 406) error_at = byte >= token.size() ? byte - token.size() : 0;
        error_reason = e.what();
        return false;
    }
};

// "NAME:LINE:COL: parse error: reason" from what nlohmann reports. Columns count characters, not bytes,
// as editors do.
std::string parse_error_message(const std::string& text, const std::string& name, const DomBuilder& dom) {
    const std::size_t at = std::min(dom.error_at, text.size());  // at the end of input: just past it
    std::size_t line = 1, col = 1;
    for (std::size_t i = 0; i < at; ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c == '\n') {
            line++;
            col = 1;
        } else if ((c & 0xC0) != 0x80) {
            col++;
        }
    }
    // "[json.exception.parse_error.101] parse error at line 1, column 2: syntax error while parsing
    // value - invalid literal; last read: '...'": keep what went wrong. nlohmann's own line and column
    // count bytes, and the last-read token is often a confusing run of earlier text.
    std::string reason = dom.error_reason;
    if (auto p = reason.find("] "); p != std::string::npos) reason.erase(0, p + 2);
    if (reason.rfind("parse error", 0) == 0) {
        if (auto p = reason.find(": "); p != std::string::npos) reason.erase(0, p + 2);
    }
    if (auto p = reason.find(" - "); p != std::string::npos) reason.erase(0, p + 3);
    if (auto p = reason.find("; last read: '"); p != std::string::npos) {
        const auto q = reason.find("'; expected", p);
        reason.erase(p, q == std::string::npos ? std::string::npos : q + 1 - p);
    }
    // One line of plain text, whatever bytes the token held.
    for (char& c : reason) {
        const auto u = static_cast<unsigned char>(c);
        if (u < 0x20 || u >= 0x7F) c = '?';
    }
    if (reason.size() > 120) reason = reason.substr(0, 117) + "...";
    return name + ":" + std::to_string(line) + ":" + std::to_string(col) + ": parse error: " + reason;
}

json parse_json_text(const std::string& text, const std::string& name) {
    DomBuilder dom;
    if (!json::sax_parse(text, &dom)) {
        if (!dom.duplicate_path.empty()) throw InputError(name + ": " + dom.duplicate_path + ": duplicate key");
        throw InputError(parse_error_message(text, name, dom));
    }
    return std::move(dom.root);
}

} // namespace shadelab
