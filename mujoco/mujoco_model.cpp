// The scene as MJCF text, what MuJoCo will allocate for it, loading it, and the contact
// calibration that makes MuJoCo's soft contact docs/physics.md's penalty spring.
#include "core/byte_size.hpp"
#include "mujoco/mujoco_parts.hpp"

#include <mujoco/mjxmacro.h>

#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <numbers>
#include <stdexcept>

namespace tramp {
namespace {

// MujocoSolver::automatic: Newton up to this many degrees of freedom, CG above.
constexpr int kNewtonMaxDofs = 4000;
// The 16-bit body ids of MuJoCo 2.2.2's broadphase (it packs a body pair into one int).
constexpr int kMaxBodies = 0xFFFF;

// The model sizes mjData's arrays are dimensioned by, named as mjModel names them so that
// MuJoCo's own list of mjData arrays (MJDATA_POINTERS in mjxmacro.h) can be summed over them.
struct ModelSizes {
    int nq = 0, nv = 0, na = 0, nu = 0, nbody = 0, nmocap = 0, nuserdata = 0, nsensordata = 0;
    int njnt = 0, ngeom = 0, nsite = 0, ncam = 0, nlight = 0, ntendon = 0, nwrap = 0;
    int nM = 0, nD = 0, nconmax = 0, njmax = 0;
};

// Bytes of mjData's main buffer as mj_makeData (2.2.2) computes them: every array of
// MJDATA_POINTERS, each starting on a 64-byte boundary. In 64 bits here, where MuJoCo's sum is a
// (checked) int.
long long data_buffer_bytes(const ModelSizes* m) {
    // The column counts MJDATA_POINTERS refers to by these names (MJDATA_POINTERS_PREAMBLE).
    const long long nv = m->nv;
    const long long njmax = m->njmax;
    long long offset = 0;
    auto add = [&offset](long long bytes) {
        offset += (64 - offset % 64) % 64;
        offset += bytes;
    };
#define X(type, name, nr, nc) add(static_cast<long long>(sizeof(type)) * m->nr * (nc));
    MJDATA_POINTERS
#undef X
    return offset;
}

// The most nodes of one trampoline the ball can touch at once: the lattice points of a disc of
// the ball's radius widened by one spacing, π·(R/a + 1)² (a taut net moves its nodes mostly
// along the normal, so the nodes inside the sphere project into that disc; the extra spacing
// takes nodes pulled in towards the ball), never more than the net's n². A net that bunches
// nodes closer (a slack one, rest_length > spacing) can exceed it: step() then throws.
int touchable_nodes(const TrampolineSpec& t, double radius) {
    const double reach = radius / t.spacing + 1.0;
    const double bound = std::ceil(std::numbers::pi * reach * reach);
    return static_cast<int>(std::min(bound, static_cast<double>(t.node_count())));
}

ModelSizes model_sizes(const Scene& scene, int contact_capacity) {
    ModelSizes s;
    int free_bodies = 0;
    for (const TrampolineSpec& t : scene.trampolines) {
        free_bodies += (t.n - 2) * (t.n - 2);
        s.ntendon += t.link_count();
    }
    const int nodes = scene.total_nodes();
    const int ball = scene.ball ? 1 : 0;
    free_bodies += ball;
    s.nbody = 1 + nodes + ball;  // world, nodes, ball
    s.njnt = 3 * free_bodies;  // three slide joints each
    s.nq = s.nv = s.njnt;
    s.ngeom = nodes + ball;
    s.nsite = nodes;
    s.nwrap = 2 * s.ntendon;  // two sites per tendon
    // Per free body the three slide dofs form a chain: 1 + 2 + 3 entries of the sparse inertia,
    // and MuJoCo sets nD = 2·nM − nv.
    s.nM = 6 * free_bodies;
    s.nD = 2 * s.nM - s.nv;
    s.nconmax = s.njmax = scene.ball ? contact_capacity : 0;
    return s;
}

// Shortest text that reads back as the same double.
void append_number(std::string& out, double value) {
    char text[32];
    const auto result = std::to_chars(text, text + sizeof text, value);
    out.append(text, result.ptr);
}

void append_vec(std::string& out, const Vec3& v) {
    append_number(out, v.x());
    out += ' ';
    append_number(out, v.y());
    out += ' ';
    append_number(out, v.z());
}

}  // namespace

MujocoSizes mujoco_sizes(const Scene& scene, const MujocoSettings& settings) {
    int capacity = settings.contact_capacity;
    if (capacity <= 0 && scene.ball) {
        long long sum = 0;
        for (const TrampolineSpec& t : scene.trampolines) sum += touchable_nodes(t, scene.ball->radius);
        capacity = static_cast<int>(std::min<long long>(sum, INT_MAX / 2));
    }
    const ModelSizes m = model_sizes(scene, capacity);
    MujocoSizes out;
    out.nbody = m.nbody;
    out.nv = m.nv;
    out.ntendon = m.ntendon;
    out.contact_capacity = m.nconmax;
    out.newton =
        settings.solver == MujocoSolver::automatic ? m.nv <= kNewtonMaxDofs : settings.solver == MujocoSolver::newton;
    // Stack (mjtNums): the broadphase's body-pair list nbody·(nbody − 1)/2 (mj_collision), a
    // generous linear term for the contact Jacobians (24·nv), RK4's stage buffers (~14·nv), CG's
    // vectors and the constraint rows, Newton's 3·nv² Hessian when it is the solver, and slack.
    // Tests hold d->maxuse_stack below it; a shortfall is mju_error, which throws here.
    const long long nv = m.nv, nbody = m.nbody, rows = m.njmax;
    out.nstack = settings.nstack > 0
        ? settings.nstack
        : nbody * (nbody - 1) / 2 + 64 * (nv + nbody + rows) + (out.newton ? 3 * nv * nv + 8 * nv : 0) + 100000;
    out.data_buffer_bytes = data_buffer_bytes(&m);
    return out;
}

std::string mujoco_refusal(const Scene& scene, const MujocoSettings& settings) {
    const MujocoSizes s = mujoco_sizes(scene, settings);
    if (s.data_buffer_bytes > INT_MAX)
        return "MuJoCo 2.2.2 cannot build this scene: its mjData buffer would take " +
            gigabytes(static_cast<double>(s.data_buffer_bytes)) + " (the tendon Jacobian is dense, " +
            std::to_string(s.ntendon) + " tendons x " + std::to_string(s.nv) +
            " DOFs), above MuJoCo's 2 GB limit (2^31 bytes, a 32-bit size)";
    if (s.nstack > INT_MAX)
        return "MuJoCo 2.2.2 cannot build this scene: its mjData stack would need " + std::to_string(s.nstack) +
            " numbers, above MuJoCo's 32-bit limit";
    if (s.nbody > kMaxBodies)
        return "MuJoCo 2.2.2 cannot build this scene: " + std::to_string(s.nbody) +
            " bodies, above the 65535 its broadphase can number";
    return {};
}

std::string mujoco_integrator_refusal(const std::string& integrator) {
    try {
        mujoco_detail::integrator_option(integrator);
        return {};
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
}

namespace mujoco_detail {

const char* integrator_option(const std::string& integrator) {
    if (integrator == "symplectic_euler") return "Euler";
    if (integrator == "rk4") return "RK4";
    throw std::invalid_argument("engine 'mujoco' has no integrator '" + integrator +
                                "' (it maps symplectic_euler onto MuJoCo's Euler and rk4 onto RK4)");
}

namespace {

// <compiler>, <size>, <option> and the defaults: every attribute that would add physics is
// written out as zero.
void append_header(std::string& x, const Scene& scene, const RunSettings& run, const MujocoSizes& sizes) {
    x += "<mujoco model=\"trampoline\">\n";
    // Masses and inertias as written, never from geoms (a node geom is a 1e-6 m sphere).
    x += "<compiler inertiafromgeom=\"false\" angle=\"radian\"/>\n";
    x += "<size nconmax=\"" + std::to_string(sizes.contact_capacity) + "\" njmax=\"" +
        std::to_string(sizes.contact_capacity) + "\" nstack=\"" + std::to_string(sizes.nstack) + "\"/>\n";
    x += "<option timestep=\"";
    append_number(x, run.dt);
    x += "\" gravity=\"0 0 ";
    append_number(x, -scene.gravity);
    x += "\" integrator=\"";
    x += integrator_option(run.integrator);
    // Solver tolerance far below the default 1e-8: the contact force is the solver's answer.
    x += "\" solver=\"";
    x += sizes.newton ? "Newton" : "CG";
    x += "\" tolerance=\"1e-12\" iterations=\"200\"/>\n";
    x += "<default>\n";
    // Every attribute that would add physics is written out as zero, limits off.
    x += "<joint type=\"slide\" limited=\"false\" stiffness=\"0\" damping=\"0\" armature=\"0\" frictionloss=\"0\"/>\n";
    x += "<site size=\"0.001\"/>\n";
    // Nodes only receive contacts (conaffinity), the ball only makes them (contype): no node–node
    // and no node–world pairs. Frictionless (condim 1), no margin or gap. priority 1: the node's
    // solref and solimp are the contact's, not mixed with the ball's.
    x += "<default class=\"node\"><geom type=\"sphere\" size=\"";
    append_number(x, mujoco_detail::kNodeGeomRadius);
    x += "\" contype=\"0\" conaffinity=\"1\" condim=\"1\" priority=\"1\" margin=\"0\" gap=\"0\" "
         "solref=\"-1 0\" solimp=\"";
    append_number(x, kImpedance);
    x += ' ';
    append_number(x, kImpedance);
    x += " 0.001 0.5 2\"/></default>\n";
    x += "<default class=\"ball\"><geom type=\"sphere\" contype=\"1\" conaffinity=\"0\" condim=\"1\" margin=\"0\" "
         "gap=\"0\"/></default>\n";
    x += "</default>\n";
}

// <worldbody>: a body per node (jointless where the node is fixed) and the ball.
void append_bodies(std::string& x, const Scene& scene) {
    const std::string inertia = [] {
        std::string s;
        append_number(s, kBodyInertia);
        return s + ' ' + s + ' ' + s;
    }();
    auto slide_joints = [&x] { x += "<joint axis=\"1 0 0\"/><joint axis=\"0 1 0\"/><joint axis=\"0 0 1\"/>"; };

    x += "<worldbody>\n";
    int id = 0;
    for (const TrampolineSpec& t : scene.trampolines) {
        for (int iy = 0; iy < t.n; ++iy)
            for (int ix = 0; ix < t.n; ++ix, ++id) {
                x += "<body name=\"n" + std::to_string(id) + "\" pos=\"";
                append_vec(x, t.flat_position(ix, iy));
                x += "\">";
                // A fixed node is a body without joints: MuJoCo treats it as welded to the world.
                // (Not geoms on the world body: the broadphase then pairs the world with every body.)
                if (!t.is_boundary(ix, iy)) {
                    x += "<inertial pos=\"0 0 0\" mass=\"";
                    append_number(x, t.node_mass);
                    x += "\" diaginertia=\"" + inertia + "\"/>";
                    slide_joints();
                }
                x += "<site name=\"s" + std::to_string(id) + "\"/><geom class=\"node\"/></body>\n";
            }
    }
    if (scene.ball) {
        const BallSpec& b = *scene.ball;
        x += "<body name=\"ball\" pos=\"";
        append_vec(x, b.position);
        x += "\"><inertial pos=\"0 0 0\" mass=\"";
        append_number(x, b.mass);
        x += "\" diaginertia=\"" + inertia + "\"/>";
        slide_joints();
        x += "<geom class=\"ball\" size=\"";
        append_number(x, b.radius - kNodeGeomRadius);
        x += "\"/></body>\n";
    }
    x += "</worldbody>\n";
}

// <tendon>: a spatial tendon per link, with the link's spring and dashpot.
void append_links(std::string& x, const Scene& scene) {
    x += "<tendon>\n";
    int offset = 0;
    for (const TrampolineSpec& t : scene.trampolines) {
        std::string law = " stiffness=\"";
        append_number(law, t.stiffness);
        law += "\" damping=\"";
        append_number(law, t.damping);
        // Always written: the default −1 means "the length at qpos0", i.e. the spacing.
        law += "\" springlength=\"";
        append_number(law, t.rest_length);
        law += "\" limited=\"false\">";
        auto link = [&](int a, int b) {
            x += "<spatial" + law + "<site site=\"s" + std::to_string(offset + a) + "\"/><site site=\"s" +
                std::to_string(offset + b) + "\"/></spatial>\n";
        };
        for (int iy = 0; iy < t.n; ++iy)
            for (int ix = 0; ix < t.n; ++ix) {
                const int i = ix + t.n * iy;
                if (ix < t.n - 1) link(i, i + 1);
                if (iy < t.n - 1) link(i, i + t.n);
            }
        offset += t.node_count();
    }
    x += "</tendon>\n";
}

}  // namespace

std::string scene_mjcf(const Scene& scene, const RunSettings& run, const MujocoSizes& sizes) {
    std::string x;
    x.reserve(static_cast<std::size_t>(scene.total_nodes()) * 160 + static_cast<std::size_t>(sizes.ntendon) * 150 +
              4096);
    append_header(x, scene, run, sizes);
    append_bodies(x, scene);
    append_links(x, scene);
    x += "</mujoco>\n";
    return x;
}

ModelPtr load_mjcf(const std::string& xml) {
    install_handlers();
    // mjVFS holds 2000 file names of 1000 characters: 2 MB, not for the stack.
    auto vfs = std::make_unique<mjVFS>();
    mj_defaultVFS(vfs.get());
    struct VfsGuard {
        mjVFS* vfs;
        ~VfsGuard() { mj_deleteVFS(vfs); }
    } guard{vfs.get()};
    const char* name = "trampoline.xml";
    if (xml.size() > static_cast<std::size_t>(INT_MAX) ||
        mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0)
        throw std::runtime_error("mujoco: cannot hold the generated MJCF in a virtual file");
    std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], xml.data(), xml.size());
    char error[1024] = "";
    mjModel* model = mj_loadXML(name, vfs.get(), error, sizeof error);
    // MuJoCo keeps the parsed XML model for mj_saveLastXML; we never save, so free it now.
    mj_freeLastXML();
    if (!model) throw std::runtime_error(std::string("mujoco: MuJoCo refused the generated MJCF: ") + error);
    return ModelPtr(model);
}

void calibrate_contact(mjModel& model, const Scene& scene, int ball_body) {
    if (!scene.ball) return;
    const double ball_weight = model.body_invweight0[2 * ball_body];
    for (int g = 0; g < model.ngeom; ++g) {
        const int body = model.geom_bodyid[g];
        if (body == ball_body) continue;
        // Static force of a direct-solref soft contact (engine_core_constraint.c): stiffness
        // K = −solref[0]/d², reference acceleration −K·d·pos, regulariser R = (1 − d)/d·Â with
        // Â the diagonal approximation invweight0(b1) + invweight0(b2); at rest the force is
        // aref/R = solref[0]·pos/((1 − d)·Â). So solref[0] = −K_c·(1 − d)·Â gives −K_c·pos.
        const double a_hat = ball_weight + model.body_invweight0[2 * body];
        model.geom_solref[mjNREF * g] = -scene.ball->contact_stiffness * (1.0 - kImpedance) * a_hat;
        model.geom_solref[mjNREF * g + 1] = 0.0;  // no contact damping: docs/physics.md's spring only
    }
}

namespace {

thread_local std::string warning_text;

void throw_on_error(const char* message) { throw std::runtime_error(std::string("mujoco: MuJoCo error: ") + message); }

void keep_warning(const char* message) { warning_text = message; }

}  // namespace

void install_handlers() {
    static std::once_flag once;
    std::call_once(once, [] {
        mju_user_error = throw_on_error;
        mju_user_warning = keep_warning;
    });
}

std::string last_warning() { return warning_text; }

}  // namespace mujoco_detail
}  // namespace tramp
