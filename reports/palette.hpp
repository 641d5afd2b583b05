// Okabe–Ito colours (Okabe & Ito 2008, "Color Universal Design"): eight colours that stay
// distinct under the common colour-vision deficiencies. Engines keep one colour everywhere.
#pragma once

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
// bullet's hue yet told apart from it), mujoco sky blue, exact bluish green; anything else
// reddish purple.
inline std::string engine(const std::string& name) {
    if (name == "model") return blue;
    if (name == "bullet") return vermillion;
    if (name == "bullet_native") return orange;
    if (name == "mujoco") return sky_blue;
    if (name == "exact") return bluish_green;
    if (name == "baseline") return grey;
    return reddish_purple;
}

}  // namespace tramp::reports::palette
