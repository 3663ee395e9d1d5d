// JSON text for hand-edited files: a DOM with a file:line:column for every syntax error and no
// silently dropped duplicate keys, and the helpers that build one-line messages about it.
#pragma once
#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

namespace shadelab {

// Parses `text`. Throws InputError("NAME:LINE:COL: parse error: reason") for bad syntax (including
// numbers that overflow a double) and InputError("NAME: path: duplicate key") for a repeated key.
nlohmann::json parse_json_text(const std::string& text, const std::string& name);

// User text for a message: quoted, control characters escaped, cut at about 64 characters.
std::string quote_text(const std::string& s);
// JSON paths as messages print them: child("objects[0]", "mesh") = "objects[0].mesh";
// a key that is not a plain name is quoted: camera["a.b"].
std::string child(const std::string& path, const std::string& key);
std::string element(const std::string& path, std::size_t i);
// A number as %g prints it.
std::string num(double v);

} // namespace shadelab
