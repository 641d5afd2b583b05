// The normal modes of one linear net: links of rest length 0 and no dashpots, the boundary fixed.
// Each free node then obeys m·r'' = −k·(L·r)ᵢ + k·Σ(boundary neighbours) − m·g·ẑ in every world
// axis alike, L the link Laplacian of the free nodes (4 on the diagonal, −1 per free neighbour), so
// r = r_rest + V·δ with L = V·diag(λ)·Vᵀ and each mode δᵢ'' = −ω²ᵢ·δᵢ, ω²ᵢ = k·λᵢ/m.
#pragma once

#include "core/scene.hpp"

#include <Eigen/Core>

#include <vector>

namespace tramp {

// Size rule of the dense eigensolver: its cost grows as the cube of the free nodes (about 9·F³
// flops) and rebuilding the positions every step as 3·F², so a net of more than 900 free nodes
// (n > 32) is refused: at 900 the solve takes about a second.
inline constexpr int kMaxModalFreeNodes = 900;

struct NetModes {
    std::vector<int> free_nodes;  // indices into the scene's concatenated node arrays
    Eigen::MatrixXd shapes;  // V: orthonormal mode shapes, one column per mode (F × F)
    Eigen::VectorXd omega2;  // ω²ᵢ (rad²/s²), ascending
    Eigen::MatrixXd rest;  // static equilibrium of the free nodes, one row per node: x, y, z (m)
};

// The modes of trampoline `t` of `scene` (assumed linear: modal/modal_refusal.hpp says when).
NetModes net_modes(const Scene& scene, int t);

}  // namespace tramp
