// `shadelab view`: its options; the viewer itself is view/viewer.h.
#pragma once
#include <CLI/CLI.hpp>

#include "view/viewer.h"

namespace shadelab {

void add_view_command(CLI::App& app, ViewArgs& args);

} // namespace shadelab
