// Engine `mujoco`: the scene of docs/physics.md built in MuJoCo 2.2.2 (Debian libmujoco-dev) as MJCF text
// and stepped by mj_step. No MuJoCo header is included here, so nothing outside mujoco/ sees
// MuJoCo. mujoco/README.md maps every case column onto MuJoCo and lists what cannot map.
#pragma once

#include "core/engine.hpp"
#include "core/scene.hpp"

#include <memory>
#include <string>
#include <vector>

namespace tramp {

enum class MujocoSolver { automatic, newton, cg };

// MuJoCo-only knobs that have no column in the case tables.
struct MujocoSettings {
    // Constraint solver. automatic: Newton up to 4000 DOFs (a 38×38 net; its dense Hessian takes
    // 3·nv² mjtNums of stack, 384 MB there), CG above (stack linear in nv). Both solve the same
    // problem: the seed drop's apex_1 agrees to 1e-12 m (mujoco_measure).
    MujocoSolver solver = MujocoSolver::automatic;
    // Contacts MuJoCo's buffers hold (nconmax, and njmax: a frictionless contact is one
    // constraint row). 0: sized from the scene, see MujocoSizes::contact_capacity. MuJoCo drops
    // contacts beyond it silently; this engine throws instead. Tests set it small to show that.
    int contact_capacity = 0;
    // mjData stack in mjtNums. 0: sized from the scene (MujocoSizes::nstack). A shortfall is
    // mju_error("Stack overflow"), which this engine turns into std::runtime_error (MuJoCo's
    // default handler waits for Enter and exits). Tests set it small to show that.
    long long nstack = 0;
};

// What MuJoCo 2.2.2 would allocate for a scene, computed from the scene alone, before anything
// is built (a scene too large for MuJoCo must be refused before MuJoCo tries).
struct MujocoSizes {
    int nbody = 0;  // world + one body per node + the ball
    int nv = 0;  // degrees of freedom: 3 slide joints per interior node and the ball
    int ntendon = 0;  // one spatial tendon per link
    int contact_capacity = 0;  // nconmax = njmax: the most nodes the ball can touch, summed over trampolines
    bool newton = true;  // constraint solver: Newton (3·nv² of stack for its Hessian) or CG
    long long nstack = 0;  // mjData stack, mjtNums (an int in MuJoCo)
    // mjData's main buffer in bytes, summed over mjData's arrays exactly as mj_makeData does
    // (64-byte aligned). An int in MuJoCo 2.2.2, so at most 2^31 − 1; dominated by the dense
    // tendon Jacobian (12 bytes × ntendon × nv with its column indices).
    long long data_buffer_bytes = 0;
};

MujocoSizes mujoco_sizes(const Scene& scene, const MujocoSettings& settings = {});

// Empty when MuJoCo 2.2.2 can build the scene, else a one-line reason (mjData's buffer or stack
// above the 32-bit limit, or more bodies than the broadphase's 16-bit body ids).
std::string mujoco_refusal(const Scene& scene, const MujocoSettings& settings = {});

// Empty when `integrator` has a MuJoCo counterpart (symplectic_euler → Euler, rk4 → RK4), else
// the one-line reason make_mujoco_engine would throw.
std::string mujoco_integrator_refusal(const std::string& integrator);

// Builds the scene in MuJoCo. RunSettings::integrator "symplectic_euler" maps onto MuJoCo's
// `Euler` (velocity first, then position with the new velocity; explicit, since no joint carries
// damping), "rk4" onto `RK4`. RunSettings::threads and enforce_stability_estimate are ignored
// (MuJoCo 2.2.2 steps on one thread and has no stability estimate).
// Throws std::invalid_argument, before building anything, for a scene validate_scene() rejects,
// dt ≤ 0, another integrator, or a scene mujoco_refusal() refuses. step() throws
// std::runtime_error when MuJoCo's contact or constraint buffer overflowed (MuJoCo would have
// dropped contacts), or MuJoCo found a bad number and reset its state.
std::unique_ptr<Engine> make_mujoco_engine(const Scene& scene, const RunSettings& run,
                                           const MujocoSettings& settings = {});

// "MuJoCo 2.2.2": the library's run-time version (mj_versionString).
std::string mujoco_version();

// What MuJoCo holds, for tests that pin MuJoCo's silent traps. Tendons in scene order (per
// trampoline, links id–id+1 then id–id+n as they are created), nodes in State's layout.
struct MujocoIntrospection {
    std::vector<double> tendon_spring_length;  // m (tendon_lengthspring)
    std::vector<double> tendon_stiffness;  // N/m
    std::vector<double> tendon_damping;  // N·s/m
    std::vector<int> node_joint_count;  // slide joints on each node's body (0: fixed)
    std::vector<double> node_contact_solref;  // geom_solref[0] of each node's geom after calibration
    int nconmax = 0, njmax = 0;
    long long nstack = 0;  // mjtNums
    long long nbuffer = 0;  // mjData's main buffer, bytes
    long long maxuse_stack = 0;  // most stack used so far, mjtNums
    int maxuse_con = 0;  // most contacts so far
    int ncon = 0;  // contacts found in the last step
    std::string solver;  // "Newton" or "CG"
    std::string integrator;  // "Euler" or "RK4"
};

// Throws std::invalid_argument if `engine` is not made by make_mujoco_engine.
MujocoIntrospection introspect_mujoco_engine(const Engine& engine);

}  // namespace tramp
