#include "model/integrators/stability.hpp"

#include "model/integrators/integrator.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace tramp {

namespace {

// Free neighbours of the free node with the most of them: every free node has four links, and its
// Gershgorin row counts each link once on the diagonal and once more towards a free neighbour.
// Largest eigenvalue of the link Laplacian of an n×n grid's free nodes (boundary fixed):
// 4 + 4·cos(π/(n − 1)), below the Gershgorin row sum 8 of a node with four free neighbours (4 for
// n = 3, 6 for n = 4).
double laplacian_max(int n) { return 4.0 + 4.0 * std::cos(3.14159265358979323846 / (n - 1)); }

// A lower bound on the distance between two flat plates: a 33 × 33 grid of points on the first,
// each exact to the second, less half a grid cell's diagonal (distance is 1-Lipschitz).
double distance_between_plates(const TrampolineSpec& a, const TrampolineSpec& b) {
    constexpr int kSamples = 32;
    const double h = a.half_width(), cell = 2 * h / kSamples;
    double nearest = INFINITY;
    for (int i = 0; i <= kSamples; ++i)
        for (int j = 0; j <= kSamples; ++j)
            nearest = std::min(nearest, distance_to_plate(b, a.to_world(-h + i * cell, -h + j * cell, 0)));
    return std::max(0.0, nearest - cell * std::sqrt(0.5));
}

std::string number(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

}  // namespace

int nodes_within_radius(const TrampolineSpec& t, double radius) {
    const double rho = radius / t.spacing;
    const double all = static_cast<double>(t.n) * t.n;
    // A large disk: every node's unit cell around it lies in the disk grown by half a diagonal.
    if (rho > 12)
        return static_cast<int>(std::min(all, std::ceil(3.14159265358979323846 * std::pow(rho + std::sqrt(0.5), 2))));
    // Exactly: a disk holding the most lattice points can be moved until two of them lie on its
    // circle (or it holds at most one), so the circles of radius ρ through the origin and a point q
    // within 2ρ cover every best placement.
    const int reach = static_cast<int>(std::ceil(2 * rho)) + 1;
    const double limit = rho * rho * (1 + 1e-12);
    auto count_at = [&](double cx, double cy) {
        int count = 0;
        for (int i = static_cast<int>(std::floor(cx - rho)); i <= static_cast<int>(std::ceil(cx + rho)); ++i)
            for (int j = static_cast<int>(std::floor(cy - rho)); j <= static_cast<int>(std::ceil(cy + rho)); ++j)
                if ((i - cx) * (i - cx) + (j - cy) * (j - cy) <= limit) ++count;
        return count;
    };
    int most = 1;
    for (int qx = 0; qx <= reach; ++qx)
        for (int qy = -reach; qy <= reach; ++qy) {
            const double d2 = double(qx) * qx + double(qy) * qy;
            if (d2 == 0 || d2 > 4 * rho * rho) continue;
            const double along = std::sqrt(std::max(0.0, rho * rho / d2 - 0.25));  // from the midpoint, per unit |q|
            for (double side : {-1.0, 1.0})
                most = std::max(most, count_at(0.5 * qx - side * along * qy, 0.5 * qy + side * along * qx));
        }
    return static_cast<int>(std::min<double>(all, most));
}

double omega2_contact_pair(const Scene& scene, double ball_inverse_mass) {
    double lightest = INFINITY;
    for (const auto& t : scene.trampolines) lightest = std::min(lightest, t.node_mass);
    return scene.ball->contact_stiffness * (1.0 / lightest + ball_inverse_mass);
}

namespace {

// The links' and dashpots' bounds of every net, each with the net that sets it.
void link_bounds(const Scene& scene, ModeBounds& b) {
    for (std::size_t i = 0; i < scene.trampolines.size(); ++i) {
        const TrampolineSpec& t = scene.trampolines[i];
        const double rows = laplacian_max(t.n);
        const double stretch = 1.0 - t.rest_length / t.spacing;
        const double link_norm = t.stiffness * std::max(1.0, std::abs(stretch));
        const double omega2 = rows * link_norm / t.node_mass;
        const std::string net = " on " + number(t.node_mass) + " kg nodes of trampoline " + std::to_string(i);
        if (omega2 > b.omega2_links) {
            b.omega2_links = omega2;
            b.links_from = "links of " + number(t.stiffness) + " N/m" +
                (t.rest_length > 0 ? " (rest length " + number(t.rest_length) + " m)" : std::string()) + net;
        }
        b.omega2_compression =
            std::max(b.omega2_compression, rows * t.stiffness * std::max(0.0, -stretch) / t.node_mass);
        const double damping = rows * t.damping / t.node_mass;
        if (damping > b.damping) {
            b.damping = damping;
            b.damping_from = "dashpots of " + number(t.damping) + " N*s/m" + net;
        }
    }
}

// Nodes in contact at once: those of one net within the radius, plus those of every net close
// enough for the ball to touch both.
long contact_nodes_at_once(const Scene& scene) {
    const BallSpec& ball = *scene.ball;
    const int nets = static_cast<int>(scene.trampolines.size());
    std::vector<int> held(nets);
    std::vector<double> excursion(nets);
    for (int t = 0; t < nets; ++t) {
        held[t] = nodes_within_radius(scene.trampolines[t], ball.radius);
        excursion[t] = node_excursion_bound(scene.trampolines[t], scene.gravity);
    }
    // Plates whose bounding spheres are too far apart are not compared point by point; past 64
    // nets every net is counted as touchable at once (conservative, and no quadratic cost).
    auto near = [&](int t, int u) {
        const TrampolineSpec &a = scene.trampolines[t], &c = scene.trampolines[u];
        const double reach = 2 * ball.radius + excursion[t] + excursion[u];
        const double apart =
            (a.translation - c.translation).norm() - std::sqrt(2.0) * (a.half_width() + c.half_width());
        return !(apart > reach) && (nets > 64 || distance_between_plates(a, c) <= reach);
    };
    long most = 0;
    for (int t = 0; t < nets; ++t) {
        long together = held[t];
        for (int u = 0; u < nets; ++u)
            if (u != t && near(t, u)) together += held[u];
        most = std::max(most, together);
    }
    return most;
}

}  // namespace

ModeBounds mode_bounds(const Scene& scene, double duration) {
    ModeBounds b;
    link_bounds(scene, b);
    if (!scene.ball || !(scene.ball->contact_stiffness > 0)) {
        b.contact_from = "no contact";
        return b;
    }
    const BallSpec& ball = *scene.ball;
    b.contact_reachable = ball_can_reach_a_net(scene, duration);
    if (!b.contact_reachable) {
        b.contact_from = "no contact: the ball cannot reach a net within " + number(duration) + " s";
        return b;
    }
    b.contact_nodes = std::max(b.contact_nodes, contact_nodes_at_once(scene));
    double lightest = INFINITY;
    for (const auto& t : scene.trampolines) lightest = std::min(lightest, t.node_mass);
    // A ball held for the whole run does not move: its row of the system is gone, each node in
    // contact is pressed against a fixed sphere (k_c/m).
    const bool fixed = ball.release_time >= duration;
    const double ball_inverse_mass = fixed ? 0.0 : 1.0 / ball.mass;
    b.omega2_contact = ball.contact_stiffness * (1.0 / lightest + b.contact_nodes * ball_inverse_mass);
    b.omega2_contact_pair = omega2_contact_pair(scene, ball_inverse_mass);
    b.contact_from = "contact_stiffness " + number(ball.contact_stiffness) + " N/m, " +
        (fixed ? std::string("the ball held for the whole run")
               : "up to " + std::to_string(b.contact_nodes) + " nodes under the " + number(ball.mass) + " kg ball");
    return b;
}

std::string ModeBounds::describe() const {
    std::ostringstream s;
    s << "omega_max = " << std::sqrt(omega2()) << " rad/s from " << (links_from.empty() ? "no links" : links_from)
      << "; " << contact_from;
    if (damping > 0) s << "; damping up to " << damping << " 1/s from " << damping_from;
    return s.str();
}

double leapfrog_dt(double omega2, double damping, double bound) {
    // The positive root of Ω²h² + 2Γh − bound, written without cancellation.
    if (!(bound > 0)) return 0;
    const double root = damping + std::sqrt(damping * damping + bound * omega2);
    return root > 0 ? bound / root : INFINITY;
}

double suggested_dt(double dt_limit) {
    const double target = 0.9 * dt_limit;
    const double decade = std::pow(10.0, std::floor(std::log10(target)));
    for (double mantissa : {5.0, 2.0, 1.0})
        if (mantissa * decade <= target) return mantissa * decade;
    return decade;
}

void require_stable_dt(const Scene& scene, double dt, double duration, const Integrator& integrator) {
    if (!(dt > 0) || !std::isfinite(dt)) throw std::invalid_argument("dt must be > 0 (got " + std::to_string(dt) + ")");
    const ModeBounds bounds = mode_bounds(scene, duration);
    const double limit = integrator.stable_dt(bounds);
    if (dt <= limit) return;
    std::ostringstream message;
    message << "dt = " << dt << " s exceeds the stability estimate " << limit << " s of " << integrator.name() << " ("
            << bounds.describe() << ")";
    // A stiffness near the double range overflows ω_max, and then no dt > 0 would do.
    if (limit > 0 && std::isfinite(limit))
        message << "; use dt <= " << suggested_dt(limit);
    else
        message << "; no dt > 0 is stable: lower that stiffness or raise the node mass";
    throw StabilityRefusal(message.str());
}

}  // namespace tramp
