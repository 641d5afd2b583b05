// Okabe–Ito colours (Okabe & Ito 2008, "Color Universal Design"): eight colours that stay
// distinct under the common colour-vision deficiencies. Engines keep one colour everywhere.
#pragma once

#include "core/engine_names.hpp"

#include <string>

namespace tramp::reports::palette {

inline constexpr const char* black = "#000000";
inline constexpr const char* orange = "#E69F00";
inline constexpr const char* sky_blue = "#56B4E9";
inline constexpr const char* bluish_green = "#009E73";
inline constexpr const char* yellow = "#F0E442";
inline constexpr const char* blue = "#0072B2";
inline constexpr const char* vermillion = "#D55E00";
inline constexpr const char* reddish_purple = "#CC79A7";

inline constexpr const char* pass = bluish_green;
inline constexpr const char* fail = vermillion;
inline constexpr const char* grey = "#777777";

// The i-th series colour, cycling; yellow comes last because it is faint on white.
inline const char* series(int i) {
    static const char* const order[] = {blue,   vermillion, bluish_green, reddish_purple,
                                        orange, sky_blue,   black,        yellow};
    return order[((i % 8) + 8) % 8];
}

// model blue, bullet vermillion, bullet_native orange (Bullet's other contact law, next to
// bullet's hue yet told apart from it), mujoco sky blue, exact bluish green, the modal engines
// black (one code, shown apart by their names), baseline grey; anything else (the converged truth, a name that is no source) reddish purple.
inline std::string engine(const std::string& name) {
    const auto source = source_id(name);
    if (!source) return reddish_purple;
    switch (*source) {
        case SourceId::model:
            return blue;
        case SourceId::bullet:
            return vermillion;
        case SourceId::bullet_native:
            return orange;
        case SourceId::mujoco:
            return sky_blue;
        case SourceId::exact:
            return bluish_green;
        case SourceId::modal:
        case SourceId::modal_exact:
            return black;
        case SourceId::baseline:
            return grey;
        case SourceId::converged:
            break;
    }
    return reddish_purple;
}

}  // namespace tramp::reports::palette
