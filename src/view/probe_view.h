// The viewer's lighting probe: a surface point pinned by a click (or P), followed as the camera moves,
// explained in the panel (GPU against oracle, shading/probe_report.h) and drawn as the textbook's
// diagram, arrows for N, L per light, V, and R or H, at that point.
#pragma once
#include <optional>

#include <glm/glm.hpp>

#include "shading/probe_report.h"

namespace shadelab {

struct ViewState;
struct ViewRenderers;

struct ViewProbe {
    bool pinned = false;           // the renderers draw with the PROBE shaders while this is true
    bool placed = false;           // the surface point is known (the frame at the clicked pixel hit something)
    glm::ivec2 pixel{-1, -1};      // the probe pixel of the next frame: clicked, then where the point projects
    glm::dvec3 point{0.0};         // the surface point at the clicked pixel's centre, in world space
    std::optional<ProbeReport> left, right;  // the last frame's, each side's (right: split view only)
};

// Pins a probe at window pixel (x, y), or moves the pinned one there.
void pin_probe(ViewState& st, int x, int y);
void remove_probe(ViewState& st);

// Before a frame: the probe pixel where the point projects now, in every renderer that probes.
void prepare_probe(ViewState& st, ViewRenderers& views);
// After a frame: each side's report; the first one after a click places the point (or, on the
// background, unpins with a status line).
void read_probes(ViewState& st, ViewRenderers& views);

// The panel's section (inside the panel's window) and the arrows (on the foreground draw list).
void probe_section(ViewState& st);
void draw_probe_arrows(const ViewState& st);

} // namespace shadelab
