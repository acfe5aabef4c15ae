#include "config.h"

#include <algorithm>
#include <array>
#include <optional>

namespace tessera::egl {
namespace {

constexpr EGLint kMaxPbufferSize = 16384;  // tessera::Framebuffer's limit
constexpr EGLint kSurfaceTypes = EGL_WINDOW_BIT | EGL_PBUFFER_BIT | EGL_SWAP_BEHAVIOR_PRESERVED_BIT;

enum class Criterion { AtLeast, Exact, Mask, Ignored };

struct AttributeRule {
    EGLint attribute;
    EGLint default_value;
    Criterion criterion;
};

// Table 3.4 of EGL 1.4: every attribute eglChooseConfig accepts, its default
// and how a config matches it.
constexpr std::array kRules{
    AttributeRule{EGL_BUFFER_SIZE, 0, Criterion::AtLeast},
    AttributeRule{EGL_RED_SIZE, 0, Criterion::AtLeast},
    AttributeRule{EGL_GREEN_SIZE, 0, Criterion::AtLeast},
    AttributeRule{EGL_BLUE_SIZE, 0, Criterion::AtLeast},
    AttributeRule{EGL_LUMINANCE_SIZE, 0, Criterion::AtLeast},
    AttributeRule{EGL_ALPHA_SIZE, 0, Criterion::AtLeast},
    AttributeRule{EGL_ALPHA_MASK_SIZE, 0, Criterion::AtLeast},
    AttributeRule{EGL_BIND_TO_TEXTURE_RGB, EGL_DONT_CARE, Criterion::Exact},
    AttributeRule{EGL_BIND_TO_TEXTURE_RGBA, EGL_DONT_CARE, Criterion::Exact},
    AttributeRule{EGL_COLOR_BUFFER_TYPE, EGL_RGB_BUFFER, Criterion::Exact},
    AttributeRule{EGL_CONFIG_CAVEAT, EGL_DONT_CARE, Criterion::Exact},
    AttributeRule{EGL_CONFIG_ID, EGL_DONT_CARE, Criterion::Exact},
    AttributeRule{EGL_CONFORMANT, 0, Criterion::Mask},
    AttributeRule{EGL_DEPTH_SIZE, 0, Criterion::AtLeast},
    AttributeRule{EGL_LEVEL, 0, Criterion::Exact},
    AttributeRule{EGL_MATCH_NATIVE_PIXMAP, EGL_NONE, Criterion::Ignored},
    AttributeRule{EGL_MAX_SWAP_INTERVAL, EGL_DONT_CARE, Criterion::Exact},
    AttributeRule{EGL_MIN_SWAP_INTERVAL, EGL_DONT_CARE, Criterion::Exact},
    AttributeRule{EGL_NATIVE_RENDERABLE, EGL_DONT_CARE, Criterion::Exact},
    AttributeRule{EGL_NATIVE_VISUAL_TYPE, EGL_DONT_CARE, Criterion::Exact},
    AttributeRule{EGL_RENDERABLE_TYPE, EGL_OPENGL_ES_BIT, Criterion::Mask},
    AttributeRule{EGL_SAMPLE_BUFFERS, 0, Criterion::AtLeast},
    AttributeRule{EGL_SAMPLES, 0, Criterion::AtLeast},
    AttributeRule{EGL_STENCIL_SIZE, 0, Criterion::AtLeast},
    AttributeRule{EGL_SURFACE_TYPE, EGL_WINDOW_BIT, Criterion::Mask},
    AttributeRule{EGL_TRANSPARENT_TYPE, EGL_NONE, Criterion::Exact},
    AttributeRule{EGL_TRANSPARENT_RED_VALUE, EGL_DONT_CARE, Criterion::Exact},
    AttributeRule{EGL_TRANSPARENT_GREEN_VALUE, EGL_DONT_CARE, Criterion::Exact},
    AttributeRule{EGL_TRANSPARENT_BLUE_VALUE, EGL_DONT_CARE, Criterion::Exact},
    // Accepted and ignored by eglChooseConfig (section 3.4.1.2).
    AttributeRule{EGL_MAX_PBUFFER_WIDTH, 0, Criterion::Ignored},
    AttributeRule{EGL_MAX_PBUFFER_HEIGHT, 0, Criterion::Ignored},
    AttributeRule{EGL_MAX_PBUFFER_PIXELS, 0, Criterion::Ignored},
    AttributeRule{EGL_NATIVE_VISUAL_ID, 0, Criterion::Ignored},
};

std::optional<std::size_t> rule_index(EGLint attribute) {
    for (std::size_t i = 0; i < kRules.size(); ++i) {
        if (kRules[i].attribute == attribute) return i;
    }
    return std::nullopt;
}

bool matches(const Config& config, const AttributeRule& rule, EGLint wanted) {
    if (wanted == EGL_DONT_CARE || rule.criterion == Criterion::Ignored) return true;
    EGLint have = 0;
    config_attrib(config, rule.attribute, &have);
    switch (rule.criterion) {
    case Criterion::AtLeast: return have >= wanted;
    case Criterion::Exact: return have == wanted;
    case Criterion::Mask: return (have & wanted) == wanted;
    case Criterion::Ignored: return true;
    }
    return false;
}

}  // namespace

std::vector<Config> make_configs(EGLint native_visual_id, EGLint native_visual_type) {
    struct ColorLayout { EGLint r, g, b, a; };
    constexpr std::array kColors{ColorLayout{8, 8, 8, 8}, ColorLayout{5, 6, 5, 0}};
    std::vector<Config> configs;
    for (const ColorLayout& color : kColors) {
        for (const EGLint depth : {0, 24}) {
            for (const EGLint stencil : {0, 8}) {
                Config c;
                c.id = static_cast<EGLint>(configs.size()) + 1;
                c.red = color.r;
                c.green = color.g;
                c.blue = color.b;
                c.alpha = color.a;
                c.depth = depth;
                c.stencil = stencil;
                c.native_visual_id = native_visual_id;
                c.native_visual_type = native_visual_type;
                configs.push_back(c);
            }
        }
    }
    return configs;
}

bool config_attrib(const Config& c, EGLint attribute, EGLint* value) {
    switch (attribute) {
    case EGL_BUFFER_SIZE: *value = c.buffer_size(); return true;
    case EGL_RED_SIZE: *value = c.red; return true;
    case EGL_GREEN_SIZE: *value = c.green; return true;
    case EGL_BLUE_SIZE: *value = c.blue; return true;
    case EGL_ALPHA_SIZE: *value = c.alpha; return true;
    case EGL_LUMINANCE_SIZE: *value = 0; return true;
    case EGL_ALPHA_MASK_SIZE: *value = 0; return true;
    case EGL_BIND_TO_TEXTURE_RGB: *value = EGL_FALSE; return true;
    case EGL_BIND_TO_TEXTURE_RGBA: *value = EGL_FALSE; return true;
    case EGL_COLOR_BUFFER_TYPE: *value = EGL_RGB_BUFFER; return true;
    case EGL_CONFIG_CAVEAT: *value = EGL_NONE; return true;
    case EGL_CONFIG_ID: *value = c.id; return true;
    case EGL_CONFORMANT: *value = EGL_OPENGL_ES_BIT; return true;
    case EGL_DEPTH_SIZE: *value = c.depth; return true;
    case EGL_LEVEL: *value = 0; return true;
    case EGL_MAX_PBUFFER_WIDTH: *value = kMaxPbufferSize; return true;
    case EGL_MAX_PBUFFER_HEIGHT: *value = kMaxPbufferSize; return true;
    case EGL_MAX_PBUFFER_PIXELS: *value = kMaxPbufferSize * kMaxPbufferSize; return true;
    case EGL_MAX_SWAP_INTERVAL: *value = 1; return true;
    case EGL_MIN_SWAP_INTERVAL: *value = 0; return true;
    case EGL_NATIVE_RENDERABLE: *value = EGL_FALSE; return true;
    case EGL_NATIVE_VISUAL_ID: *value = c.native_visual_id; return true;
    case EGL_NATIVE_VISUAL_TYPE: *value = c.native_visual_type; return true;
    case EGL_RENDERABLE_TYPE: *value = EGL_OPENGL_ES_BIT; return true;
    case EGL_SAMPLE_BUFFERS: *value = 0; return true;
    case EGL_SAMPLES: *value = 0; return true;
    case EGL_STENCIL_SIZE: *value = c.stencil; return true;
    case EGL_SURFACE_TYPE: *value = kSurfaceTypes; return true;
    case EGL_TRANSPARENT_TYPE: *value = EGL_NONE; return true;
    case EGL_TRANSPARENT_RED_VALUE:
    case EGL_TRANSPARENT_GREEN_VALUE:
    case EGL_TRANSPARENT_BLUE_VALUE: *value = 0; return true;
    default: return false;
    }
}

EGLint choose_configs(std::span<const Config> configs, const EGLint* attrib_list,
                      std::vector<const Config*>& matches_out) {
    std::array<EGLint, kRules.size()> wanted{};
    for (std::size_t i = 0; i < kRules.size(); ++i) wanted[i] = kRules[i].default_value;
    for (const EGLint* a = attrib_list; a && a[0] != EGL_NONE; a += 2) {
        const std::optional<std::size_t> i = rule_index(a[0]);
        if (!i) return EGL_BAD_ATTRIBUTE;
        // EGL_LEVEL and EGL_MATCH_NATIVE_PIXMAP take no EGL_DONT_CARE; tessera
        // has no native pixmap a config could match.
        if (a[0] == EGL_LEVEL && a[1] == EGL_DONT_CARE) return EGL_BAD_ATTRIBUTE;
        if (a[0] == EGL_MATCH_NATIVE_PIXMAP && a[1] != EGL_NONE) return EGL_BAD_ATTRIBUTE;
        wanted[*i] = a[1];
    }

    const EGLint wanted_id = wanted[*rule_index(EGL_CONFIG_ID)];
    matches_out.clear();
    for (const Config& config : configs) {
        bool ok = true;
        if (wanted_id != EGL_DONT_CARE) {
            ok = config.id == wanted_id;  // all other attributes are ignored
        } else {
            for (std::size_t i = 0; i < kRules.size() && ok; ++i) ok = matches(config, kRules[i], wanted[i]);
        }
        if (ok) matches_out.push_back(&config);
    }

    // Section 3.4.1.2: the color bits counted are those the caller asked
    // for (a size greater than zero, not EGL_DONT_CARE).
    auto asked = [&](EGLint attribute) {
        const EGLint v = wanted[*rule_index(attribute)];
        return v != EGL_DONT_CARE && v > 0;
    };
    const bool red = asked(EGL_RED_SIZE), green = asked(EGL_GREEN_SIZE), blue = asked(EGL_BLUE_SIZE),
               alpha = asked(EGL_ALPHA_SIZE);
    auto color_bits = [&](const Config* c) {
        return (red ? c->red : 0) + (green ? c->green : 0) + (blue ? c->blue : 0) + (alpha ? c->alpha : 0);
    };
    // Caveat, buffer type, samples and alpha mask are equal for every config of tessera.
    std::stable_sort(matches_out.begin(), matches_out.end(), [&](const Config* x, const Config* y) {
        if (color_bits(x) != color_bits(y)) return color_bits(x) > color_bits(y);
        if (x->buffer_size() != y->buffer_size()) return x->buffer_size() < y->buffer_size();
        if (x->depth != y->depth) return x->depth < y->depth;
        if (x->stencil != y->stencil) return x->stencil < y->stencil;
        return x->id < y->id;
    });
    return EGL_SUCCESS;
}

}  // namespace tessera::egl
