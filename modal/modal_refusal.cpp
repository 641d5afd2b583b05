#include "modal/modal_refusal.hpp"

#include "core/ball_reach.hpp"
#include "modal/net_modes.hpp"
#include "modal/step_map.hpp"

#include <sstream>

namespace tramp {

std::string modal_scene_refusal(const Scene& scene, double duration_s) {
    std::ostringstream why;
    for (std::size_t t = 0; t < scene.trampolines.size(); ++t) {
        const TrampolineSpec& net = scene.trampolines[t];
        const int free = (net.n - 2) * (net.n - 2);
        if (net.rest_length != 0)
            why << "rest_length " << net.rest_length << " m (trampoline " << t
                << "): the links are linear only at rest length 0";
        else if (net.damping != 0)
            why << "damping " << net.damping << " N*s/m (trampoline " << t
                << "): the modes decouple only without dashpots";
        else if (free > kMaxModalFreeNodes)
            why << "n " << net.n << " (trampoline " << t << "): " << free << " free nodes, above the dense "
                << "eigensolver's " << kMaxModalFreeNodes << " (n <= 32)";
        if (why.tellp() > 0) return why.str();
    }
    if (scene.ball && ball_can_reach_a_net(scene, duration_s))
        why << "contact: the ball can come within reach of a node within " << duration_s
            << " s (core/ball_reach.hpp), and the modes hold only without contact";
    return why.str();
}

std::string modal_refusal(const Scene& scene, double duration_s, const std::string& integrator, bool stepping) {
    if (std::string why = modal_scene_refusal(scene, duration_s); !why.empty()) return why;
    if (stepping && !modal_scheme(integrator)) return "integrator " + integrator + ": no one-step map for it";
    return {};
}

}  // namespace tramp
