// The viewer's levels of detail: each mesh file's chain made once, and "detail": "auto" chosen again as
// the camera moves.
#pragma once
#include <memory>
#include <vector>

#include "view/ui.h"

namespace shadelab {

// Makes the chain of every mesh file the scene draws that has none yet (InputError for a bad file).
void ensure_chains(ViewState& state);
// The chains by object index, for PrepareOptions::chains.
std::vector<std::shared_ptr<const LodChain>> object_chains(const ViewState& state);
// True if an object with "detail": "auto" would now be drawn at another level than `drawn` says
// (after the camera moved, for an image `height` pixels high).
bool auto_detail_changed(const ViewState& state, const std::vector<DetailChoice>& drawn, int height);

} // namespace shadelab
