// Private to mujoco/*.cpp (MuJoCo inside): the MJCF text of a scene, loading it, and the
// handlers that keep MuJoCo from exiting the process or writing MUJOCO_LOG.TXT.
#pragma once

#include "core/scene.hpp"
#include "mujoco/mujoco_engine.hpp"

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

namespace tramp::mujoco_detail {

// Contact impedance d of the node geoms: MuJoCo's smallest (mjMINIMP). With d this small the
// constraint is force-level: its force is K_c·penetration (at rest exactly) instead of an
// acceleration-level spring per unit of MuJoCo's approximate effective mass (README).
constexpr double kImpedance = mjMINIMP;
// Node geom radius (m): a point mass needs a geom to collide; the ball's sphere is this much
// smaller than ball_radius, so MuJoCo's surface distance |X − C| − (R − r) − r is |X − C| − R.
constexpr double kNodeGeomRadius = 1e-6;
// Rotational inertia of a node or ball body (kg·m²): MuJoCo requires one for a moving body;
// slide joints never rotate, so it enters nothing.
constexpr double kBodyInertia = 1e-6;

struct ModelDeleter {
    void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
    void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// MuJoCo's option names for the suite's integrator; throws std::invalid_argument for others.
const char* integrator_option(const std::string& integrator);

// The whole scene as MJCF (README: the mapping table). Bodies in scene order: world, every node
// of trampoline 0, 1, … in State's layout, then the ball; tendons per trampoline, each link once.
// Node geoms carry a placeholder solref; calibrate_contact() sets the real one after loading.
std::string scene_mjcf(const Scene& scene, const RunSettings& run, const MujocoSizes& sizes);

// mj_loadXML through a virtual file (nothing on disk); throws std::runtime_error with MuJoCo's
// message when the compiler refuses.
ModelPtr load_mjcf(const std::string& xml);

// Sets geom_solref of every node geom to (−K_c·(1 − d)·Â, 0), Â = body_invweight0 of the ball
// plus that of the node, so MuJoCo's static contact force is K_c·penetration.
void calibrate_contact(mjModel& model, const Scene& scene, int ball_body);

// Installs, once per process, an error handler that throws std::runtime_error (MuJoCo's default
// exits the process) and a warning handler that keeps the message for the next exception
// instead of printing it and appending it to MUJOCO_LOG.TXT in the working directory.
void install_handlers();
// The last warning MuJoCo gave on this thread, "" if none.
std::string last_warning();

}  // namespace tramp::mujoco_detail
