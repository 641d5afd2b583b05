// A small output folder written by hand, shaped like what `tramp validate` leaves: two cases with
// a scene table (one with a description full of markup characters), one case the tables do not
// know, a PASS, a FAIL and a MISSING check, trajectories with bounces, snapshots and a replay.
#pragma once

#include "tests/support/test_folder.hpp"

#include <cmath>
#include <string>

namespace tramp::test {

inline const std::string kHostileDescription = "A ball <&> \"quoted\" drop";

// A ball dropped from 2 m bouncing twice on a net at z = 0 (radius 0.5: contact below 0.5 m),
// with a few samples of contact chatter at its first landing.
inline std::string bounce_csv(double restitution) {
    std::string csv = "t,x,y,z,vx,vy,vz,contacts,energy\n";
    const double g = 9.8;
    double z0 = 2, v = 0, t0 = 0;
    double z = z0;
    for (int i = 0; i <= 1500; ++i) {
        const double t = i * 1e-3;
        const double s = t - t0;
        z = z0 + v * s - 0.5 * g * s * s;
        if (z < 0.4) {  // bounce: restart the parabola upwards
            const double impact = std::sqrt(std::max(0.0, v * v + 2 * g * (z0 - 0.4)));
            z0 = 0.4, v = restitution * impact, t0 = t, z = 0.4;
        }
        int contacts = z < 0.5 ? 3 : 0;
        if (i == 555) contacts = 0;  // chatter: a 1 ms gap inside the first contact
        csv += std::to_string(t) + ",0,0," + std::to_string(z) + ",0,0,0," + std::to_string(contacts) + ",10\n";
    }
    return csv;
}

// Flat 5×5 net with spacing 0.5 (u, v from −1 to 1), two moments.
inline std::string snapshots_csv() {
    std::string csv = "t,node,x,y,z,ball_x,ball_y,ball_z\n";
    for (const double t : {0.0, 1.5})
        for (int id = 0; id < 25; ++id) {
            const double u = (id % 5) * 0.5 - 1, v = (id / 5) * 0.5 - 1;
            csv += std::to_string(t) + "," + std::to_string(id) + "," + std::to_string(u) + "," + std::to_string(v) +
                "," + (t > 0 && id == 12 ? "-0.1" : "0") + ",0,0," + (t > 0 ? "0.6" : "2") + "\n";
        }
    return csv;
}

// The same net in replay.csv: three moments of the ball falling onto it, the centre node (12)
// pushed down at the last.
inline std::string replay_csv() {
    std::string csv = "t,node,x,y,z,ball_x,ball_y,ball_z\n";
    for (const double t : {0.0, 0.5, 1.0})
        for (int id = 0; id < 25; ++id) {
            const double u = (id % 5) * 0.5 - 1, v = (id / 5) * 0.5 - 1;
            csv += std::to_string(t) + "," + std::to_string(id) + "," + std::to_string(u) + "," + std::to_string(v) +
                "," + (t == 1.0 && id == 12 ? "-0.1" : "0") + ",0,0," + std::to_string(2 - 1.4 * t) + "\n";
        }
    return csv;
}

inline void write_sample_out(const fs::path& out) {
    write_text(out / "run_info.csv",
               "key,value\ncommand,tramp validate --out x\ndate_utc,2030-01-02T03:04:05Z\ngit_commit,abc123def456\n"
               "bullet_version,Bullet 3.24 (float64)\n");
    write_text(out / "cases" / "scenes.csv", "scene,n,spacing\nnet,5,0.5\n");
    write_text(out / "cases" / "cases.csv",
               "case,scene,ball_mass,ball_radius,ball_z,duration,engines,description\n"
               "drop,net,1,0.5,2,1.5,model;bullet;exact,\"A ball <&> \"\"quoted\"\" drop\"\n"
               "still,net,0,,,0.2,model;exact,The net alone\n");
    write_text(out / "cases" / "baseline.csv", "case,engine,metric,value\ndrop,model,apex_1,1.52\n");
    write_text(out / "metrics.csv",
               "case,engine,metric,value\n"
               "drop,model,rest_sag,-0.0051\ndrop,model,apex_1,1.52\ndrop,model,apex_2,1.1\ndrop,model,apex_10,0.5\n"
               "drop,model,steps,1500\n"
               "drop,bullet,rest_sag,-0.0051\ndrop,bullet,apex_1,1.45\n"
               "drop,exact,rest_sag,-0.00509\n"
               "still,model,rest_sag,-0.0051\nstill,exact,rest_sag,-0.00509\n"
               "orphan_case,model,steps,10\n");
    write_text(out / "checks.csv",
               "case,metric,reference,candidate,reference_value,candidate_value,difference,tolerance,kind,status\n"
               "drop,rest_sag,exact,model,-0.00509,-0.0051,1e-05,0.001,abs,PASS\n"
               "drop,apex_1,bullet,model,1.45,1.52,0.0482758620689655,0.01,rel,FAIL\n"
               "still,rest_sag,baseline,model,,-0.0051,,1e-09,rel,MISSING\n");
    write_text(out / "drop" / "model" / "ball.csv", bounce_csv(0.8));
    write_text(out / "drop" / "bullet" / "ball.csv", bounce_csv(0.75));
    write_text(out / "drop" / "model" / "snapshots.csv", snapshots_csv());
    write_text(out / "drop" / "model" / "replay.csv", replay_csv());
}

}  // namespace tramp::test
