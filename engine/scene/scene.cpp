// parse_scene / load_scene: the top level of tessera-scene/1, and the Frame
// a Scene draws.
#include "camera.h"
#include "json_reader.h"
#include "lighting.h"
#include "mesh_spec.h"
#include "object_parser.h"

#include <tessera/framebuffer.h>
#include <tessera/scene/scene.h>

#include <fstream>
#include <sstream>

namespace tessera::scene {

namespace {

using namespace detail;

Scene parse_document(std::string_view text, const std::filesystem::path& base_dir, const std::string& source_name) {
    const Json document = parse_json_text(text, source_name);
    const Value root{&document, ""};
    const ObjectReader top(root, {"format", "width", "height", "clear", "camera", "light_model", "lights", "objects"});

    const Value format = top.require("format");
    if (!format->is_string() || format->get_ref<const std::string&>() != "tessera-scene/1")
        fail(format.path, "must be \"tessera-scene/1\"");

    Scene scene;
    scene.width = static_cast<int>(as_integer_in(top.require("width"), 1, Framebuffer::kMaxSize));
    scene.height = static_cast<int>(as_integer_in(top.require("height"), 1, Framebuffer::kMaxSize));
    if (auto clear = top.find("clear")) {
        const ObjectReader c(*clear, {"color", "depth"});
        scene.clear_color = glm::clamp(c.get_color("color", scene.clear_color), glm::vec4(0.0f), glm::vec4(1.0f));
        if (auto depth = c.find("depth")) scene.clear_depth = static_cast<float>(as_number_in(*depth, 0, 1));
    }
    const Camera camera = parse_camera(top.require("camera"), scene.width, scene.height);
    scene.projection = camera.projection;
    scene.view = camera.view;
    if (auto lm = top.find("light_model")) scene.light_model = parse_light_model(*lm);

    SceneState state{scene.projection, scene.view, scene.light_model, {}};
    if (auto lights = top.find("lights")) {
        const Json::array_t& array = as_array(*lights);
        if (array.size() > static_cast<std::size_t>(kMaxLights))
            fail(lights->path, "at most " + std::to_string(kMaxLights) + " lights, got " + std::to_string(array.size()));
        for (std::size_t i = 0; i < array.size(); ++i) {
            scene.world_lights.push_back(parse_light(lights->element(i)));
            state.eye_lights.push_back(light_to_eye_space(scene.world_lights.back(), scene.view));
        }
    }

    const Value objects = top.require("objects");
    const Json::array_t& array = as_array(objects);
    MeshContext meshes{base_dir, {}};
    scene.objects.reserve(array.size());
    for (std::size_t i = 0; i < array.size(); ++i) scene.objects.push_back(parse_object(objects.element(i), state, meshes));
    return scene;
}

}  // namespace

tessera::Frame Scene::make_frame() const {
    tessera::Frame frame;
    frame.clear_color = clear_color;
    frame.clear_depth = clear_depth;
    frame.clear = true;
    frame.draws.reserve(objects.size());
    for (const Object& o : objects) {
        tessera::Draw draw{o.mesh.view(), o.state};
        if (o.texture) {
            TextureUnit& unit = draw.state.texture_unit;
            unit.texture = o.texture->image.get();
            unit.min_filter = o.texture->min_filter;
            unit.mag_filter = o.texture->mag_filter;
            unit.wrap_s = o.texture->wrap_s;
            unit.wrap_t = o.texture->wrap_t;
            unit.env = o.texture->env;
            unit.env_color = o.texture->env_color;
        }
        if (o.fog) {
            draw.state.fog.enabled = true;
            draw.state.fog.mode = o.fog->mode;
            draw.state.fog.color = o.fog->color;
            draw.state.fog.density = o.fog->density;
            draw.state.fog.start = o.fog->start;
            draw.state.fog.end = o.fog->end;
        }
        if (o.alpha_test) draw.state.alpha_test = tessera::AlphaTest{true, o.alpha_test->func, o.alpha_test->ref};
        if (o.scissor)
            draw.state.scissor = tessera::Scissor{true, o.scissor->x, o.scissor->y, o.scissor->z, o.scissor->w};
        frame.draws.push_back(draw);
    }
    return frame;
}

Scene parse_scene(std::string_view json, const std::filesystem::path& base_dir) {
    return parse_document(json, base_dir, "<scene text>");
}

Scene load_scene(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw SceneError("cannot open scene file '" + file.string() + "'");
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw SceneError("cannot read scene file '" + file.string() + "'");
    return parse_document(text.str(), file.parent_path(), file.string());
}

}  // namespace tessera::scene
