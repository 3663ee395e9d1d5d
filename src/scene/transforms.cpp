#include "scene/transforms.h"

#include <glm/gtc/matrix_transform.hpp>

namespace shadelab {

glm::dmat4 model_matrix(const Object& o) {
    glm::dmat4 m = glm::translate(glm::dmat4(1.0), o.translate);
    m = glm::rotate(m, glm::radians(o.rotate.z), glm::dvec3(0, 0, 1));
    m = glm::rotate(m, glm::radians(o.rotate.y), glm::dvec3(0, 1, 0));
    m = glm::rotate(m, glm::radians(o.rotate.x), glm::dvec3(1, 0, 0));
    return glm::scale(m, o.scale);
}

glm::dmat3 normal_matrix(const glm::dmat4& model) {
    return glm::transpose(glm::inverse(glm::dmat3(model)));
}

glm::dmat4 view_matrix(const Camera& c) {
    return glm::lookAt(c.eye, c.target, c.up);
}

glm::dmat4 projection_matrix(const Camera& c, double aspect) {
    glm::dmat4 p = glm::perspective(glm::radians(c.fov_y), aspect, c.near, c.far);
    p[1][1] = -p[1][1];  // Vulkan's framebuffer Y points down
    return p;
}

} // namespace shadelab
