// The Bullet build this engine is compiled against, for reports and run metadata.
#include "reference/bullet_engine.hpp"

#include <LinearMath/btScalar.h>

namespace tramp {

std::string bullet_version() {
    const int version = btGetVersion();  // e.g. 324
    const int minor = version % 100;
    return "Bullet " + std::to_string(version / 100) + "." + (minor < 10 ? "0" : "") + std::to_string(minor) +
        " (float" + std::to_string(8 * sizeof(btScalar)) + ")";
}

}  // namespace tramp
