// Names of the scene enums as files and the command line spell them.
#include "scene/scene.h"

namespace shadelab {

const char* to_string(Shading s) {
    switch (s) {
    case Shading::Flat: return "flat";
    case Shading::Gouraud: return "gouraud";
    case Shading::Phong: return "phong";
    case Shading::BlinnPhong: return "blinn-phong";
    }
    // Only a value cast from outside the enum gets here; a name is still better than a null pointer.
    return "unknown";
}

bool parse_shading(const std::string& name, Shading& out) {
    for (Shading s : {Shading::Flat, Shading::Gouraud, Shading::Phong, Shading::BlinnPhong}) {
        if (name == to_string(s)) {
            out = s;
            return true;
        }
    }
    return false;
}

} // namespace shadelab
