#include "lighting.h"

namespace tessera::scene::detail {

LightModel parse_light_model(const Value& v) {
    const ObjectReader o(v, {"ambient", "local_viewer", "two_sided"});
    LightModel m;
    m.ambient = o.get_color("ambient", m.ambient);
    m.local_viewer = o.get_bool("local_viewer", m.local_viewer);
    m.two_sided = o.get_bool("two_sided", m.two_sided);
    return m;
}

Light parse_light(const Value& v) {
    const ObjectReader o(v, {"position", "ambient", "diffuse", "specular", "spot_direction", "spot_exponent",
                             "spot_cutoff", "attenuation"});
    Light l;
    if (auto p = o.find("position")) l.position = glm::vec4(as_dvec4(*p));
    l.ambient = o.get_color("ambient", l.ambient);
    l.diffuse = o.get_color("diffuse", l.diffuse);
    l.specular = o.get_color("specular", l.specular);
    if (auto e = o.find("spot_exponent")) l.spot_exponent = static_cast<float>(as_number_in(*e, 0, 128));
    if (auto c = o.find("spot_cutoff")) {
        const double cutoff = as_number(*c);
        if (cutoff != 180 && !(cutoff >= 0 && cutoff <= 90)) fail(c->path, "must be 180 or in [0, 90]");
        l.spot_cutoff = static_cast<float>(cutoff);
    }
    if (auto d = o.find("spot_direction")) {
        const glm::dvec3 dir = as_dvec3(*d);
        if (l.spot_cutoff != 180.0f && dir == glm::dvec3(0.0)) fail(d->path, "must not be zero on a spot light");
        l.spot_direction = glm::vec3(dir);
    }
    if (auto a = o.find("attenuation")) {
        as_array_of_size(*a, 3, "3 finite numbers (k_c, k_l, k_q)");
        glm::dvec3 k;
        for (int i = 0; i < 3; ++i) k[i] = as_number_at_least(a->element(static_cast<std::size_t>(i)), 0);
        if (k == glm::dvec3(0.0)) fail(a->path, "must not be all 0");
        l.attenuation = glm::vec3(k);
    }
    return l;
}

Material parse_material(const Value& v) {
    const ObjectReader o(v, {"ambient", "diffuse", "specular", "emission", "shininess"});
    Material m;
    m.ambient = o.get_color("ambient", m.ambient);
    m.diffuse = o.get_color("diffuse", m.diffuse);
    m.specular = o.get_color("specular", m.specular);
    m.emission = o.get_color("emission", m.emission);
    if (auto s = o.find("shininess")) m.shininess = static_cast<float>(as_number_at_least(*s, 0));
    return m;
}

Light light_to_eye_space(const Light& world, const glm::mat4& view) {
    // Computed in double, rounded to float once.
    const glm::dmat4 v(view);
    Light eye = world;
    eye.position = glm::vec4(v * glm::dvec4(world.position));
    eye.spot_direction = glm::vec3(glm::dmat3(v) * glm::dvec3(world.spot_direction));
    return eye;
}

}  // namespace tessera::scene::detail
