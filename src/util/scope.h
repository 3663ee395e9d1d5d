// The destroy_* that goes with a create_*, run when the scope ends, by a return or a throw.
#pragma once
#include <utility>

namespace shadelab {

// Calls `end` once, from its destructor:
//     Renderer r = create_renderer(ctx, scene, options);
//     const AtScopeEnd destroy{[&] { destroy_renderer(r); }};
// The handles stay plain structs (STYLE.md); what frees them is written once, where they are made,
// instead of once after the work and again in a catch around it. `end` must not throw.
template <class End>
struct AtScopeEnd {
    explicit AtScopeEnd(End e) : end(std::move(e)) {}
    AtScopeEnd(const AtScopeEnd&) = delete;
    AtScopeEnd& operator=(const AtScopeEnd&) = delete;
    ~AtScopeEnd() { end(); }
    End end;
};

} // namespace shadelab
