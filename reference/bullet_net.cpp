// A trampoline (docs/physics.md) as a Bullet soft body. Built node by node rather than with
// btSoftBodyHelpers::CreatePatch: CreatePatch interpolates corner positions (round-off off the
// spec's positions) and adds triangle faces that node contact does not need; the constructor
// takes our positions and masses verbatim and appendLink gives exactly the four-neighbour links.
#include "reference/bullet_parts.hpp"

#include <vector>

namespace tramp::bullet {

std::unique_ptr<btSoftBody> make_net(btSoftBodyWorldInfo& world_info, const TrampolineSpec& spec,
                                     double collision_margin) {
    const int n = spec.n;
    std::vector<btVector3> position(spec.node_count());
    std::vector<btScalar> mass(spec.node_count());  // kg; 0 makes Bullet's inverse mass 0 (fixed)
    for (int iy = 0; iy < n; ++iy)
        for (int ix = 0; ix < n; ++ix) {
            const int id = ix + n * iy;
            position[id] = to_bt(spec.flat_position(ix, iy));
            mass[id] = spec.is_boundary(ix, iy) ? 0.0 : spec.node_mass;
        }
    auto net = std::make_unique<btSoftBody>(&world_info, spec.node_count(), position.data(), mass.data());

    // Each link once: id–id+1 (ix < n−1) and id–id+n (iy < n−1).
    for (int iy = 0; iy < n; ++iy)
        for (int ix = 0; ix < n; ++ix) {
            const int id = ix + n * iy;
            if (ix < n - 1) net->appendLink(id, id + 1);
            if (iy < n - 1) net->appendLink(id, id + n);
        }

    // Node–rigid contact through the sphere's signed-distance field. The default flags and
    // SDF_RD alone let the ball fall through; face contact (SDF_RDF) would rest the ball on
    // triangles, which is not our per-node contact. No soft–soft flag: trampolines never touch.
    // Engine `bullet` builds the same net and turns this contact off by collision groups (World),
    // so the two engines differ only in contact.
    net->m_cfg.collisions = btSoftBody::fCollision::SDF_RD | btSoftBody::fCollision::SDF_RDN;
    net->m_cfg.kDF = 0;  // dynamic friction coefficient: our contact is frictionless
    net->getCollisionShape()->setMargin(collision_margin);
    net->setActivationState(DISABLE_DEACTIVATION);  // a net at rest must not fall asleep

    pin_link_rest_length(*net, spec.rest_length);  // last: appendLink re-arms the reset
    return net;
}

void pin_link_rest_length(btSoftBody& net, double rest_length) {
    net.updateConstants();  // what the first step would do; afterwards we own m_rl
    for (int i = 0; i < net.m_links.size(); ++i) {
        btSoftBody::Link& link = net.m_links[i];
        link.m_rl = rest_length;  // m
        link.m_c1 = rest_length * rest_length;  // Bullet caches m_rl² alongside
    }
    // Clearing the flag also skips initializeFaceTree(); the net has no faces, so nothing is lost.
    net.m_bUpdateRtCst = false;
}

}  // namespace tramp::bullet
