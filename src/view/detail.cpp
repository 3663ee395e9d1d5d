#include "view/detail.h"

#include "mesh/bounds.h"
#include "mesh/obj.h"
#include "render/auto_detail.h"

namespace shadelab {

void ensure_chains(ViewState& st) {
    for (const Object& o : st.scene.objects)
        if (o.mesh.primitive == Primitive::File && !st.chains.count(o.mesh.file))
            st.chains[o.mesh.file] = std::make_shared<const LodChain>(build_lod_chain(load_obj(o.mesh.file)));
}

std::vector<std::shared_ptr<const LodChain>> object_chains(const ViewState& st) {
    std::vector<std::shared_ptr<const LodChain>> out;
    for (const Object& o : st.scene.objects) {
        const auto it = o.mesh.primitive == Primitive::File ? st.chains.find(o.mesh.file) : st.chains.end();
        out.push_back(it == st.chains.end() ? nullptr : it->second);
    }
    return out;
}

bool auto_detail_changed(const ViewState& st, const std::vector<DetailChoice>& drawn, int height) {
    const auto chains = object_chains(st);
    for (size_t i = 0; i < st.scene.objects.size() && i < drawn.size(); ++i) {
        const Object& o = st.scene.objects[i];
        if (!o.mesh.auto_detail || !chains[i]) continue;
        const BoundingSphere bounds = bounding_sphere(chains[i]->levels.front().mesh);
        const size_t level = auto_detail_level(*chains[i], bounds, o, st.scene.camera, height, o.mesh.max_error_px);
        if (chains[i]->levels[level].share != drawn[i].share) return true;
    }
    return false;
}

} // namespace shadelab
