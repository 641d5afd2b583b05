// adaptive — error-controlled integration: Dormand–Prince 5(4) steps (dormand_prince54.hpp) whose
// length follows the embedded error estimate, with every contact start and end located inside a
// step so that no step straddles a kink of the contact force.
//
// What dt means. The case's dt is the sampling interval, not the step: step() advances the run
// to the next sample, taking as many steps as the error asks for (several per sample in contact)
// or none (a step of the flight may span many samples), and a sample between step ends is the
// pair's dense output (docs/metrics.md). The integrator keeps its own trajectory between calls
// and continues it while the state it is handed is the sample it gave; any other state (a reset,
// a state changed from outside) starts a new trajectory there.
//
// The step. Accepted when the error estimate's size is ≤ 1 (the tolerance's meaning is
// dormand_prince54.hpp's and docs/integrators.md's; kInReach of it for a step whose error reaches
// the ball's rebound undamped: one that starts with a node within the ball's reach, and every
// step on a scene with an undamped net whose ball can reach a net, adaptive.cpp's flight_share);
// the next step follows a PI controller
// (Gustafsson's: h·0.9·err^(−0.7/5)·err_prev^(0.4/5), within ×0.2 … ×5; after a rejection no
// growth), and is capped by the scene's stability bound for the pair's fifth-order method
// (shape_stable_dt.hpp): the links alone in flight, the whole scene (contact included) while any
// node is in contact.
//
// Contact. A trial over which any node's contact bit (|X − C| ≤ R, docs/physics.md) changes (at
// its end, or at one of kGrazeProbes points of its dense output for the nodes within the ball's
// reach, so a graze that enters and leaves inside it is seen) is retaken to end just past the first
// crossing, found on the dense output (regula falsi on that node's gap): the kink then falls within kSliver of the step's end, where it costs far below
// the tolerance (the force's derivative jump k_c·|V| over a sliver δ moves the state by
// ~k_c·|V|·δ³/m). The instant the ball's contact began or ended is that crossing, located inside
// the step that ends just past it (not the step's end, which lies up to kSliver of the step later).
//
// The fixed-step contract: order(), amplification() and stable_dt() are those of the pair's
// fifth-order solution at a fixed step on the whole scene (docs/integrators.md says how the order
// and stability tests treat an error-controlled scheme).
#pragma once

#include "model/integrators/dormand_prince5.hpp"
#include "model/integrators/dormand_prince54.hpp"
#include "model/integrators/integrator.hpp"

#include <cmath>
#include <vector>

namespace tramp {

class Adaptive final : public Integrator {
public:
    // The kink of a located crossing lies within this fraction of its step's end.
    static constexpr double kSliver = 1e-3;
    // A crossing is narrowed at most this many times per step (each a retaken trial).
    static constexpr int kNarrowings = 6;
    // A node's gap is probed at this many equal parts of a trial: a graze shorter than a part
    // (the ball's travel over it well below the reach) can still pass unseen.
    static constexpr int kGrazeProbes = 8;
    // The share of the tolerance a step within the ball's reach of a node is held to: there every
    // step's error enters the ball's rebound. On seed_drop at tolerance 1e-6 it brings apex_1 and
    // contact_duration_2 from 37× and 29× the tolerance to 7× and 5× (1 and 1/10 give 37× and 11×)
    // for 36% more force evaluations (docs/integrators.md). The same share holds a flight step on
    // a scene with an undamped net whose ball can reach a net: no dashpot dissipates that step's
    // error on the net before the ball meets it, so it too enters the rebound.
    static constexpr double kInReach = 0.01;

    explicit Adaptive(double tolerance = kDefaultTolerance);
    std::string name() const override { return "adaptive"; }
    int order() const override { return 5; }
    bool error_controlled() const override { return true; }
    void step(const ForceModel& model, double ball_inverse_mass, State& state, double dt) override;
    void reset() override { continuing_ = false; }
    double contact_change_time() const override { return contact_change_time_; }
    std::optional<IntegratorWork> work() const override { return IntegratorWork{steps_, dp54_.evaluations()}; }
    // Dormand–Prince 5's at a fixed step, contact included.
    Eigen::Matrix2d amplification(const DampedMode& mode, double dt) const override;
    double stable_dt(const ModeBounds& bounds) const override;

    // The longest step taken so far (s).
    double longest_step() const { return longest_step_; }
    // The step cap (s) in flight and while any node is in contact, in this model's scene.
    double step_cap(bool in_contact) const { return in_contact ? cap_contact_ : cap_flight_; }

private:
    struct ContactChange {
        double time;  // s, the crossing located inside the step that ends past it
        bool ball_in_contact;  // after it
    };
    bool continues_from(const ForceModel& model, double ball_inverse_mass, const State& state) const;
    void restart(const ForceModel& model, double ball_inverse_mass, const State& state);
    void take_step(const ForceModel& model, double ball_inverse_mass);
    // `crossing` is the fraction of the step at its first located contact crossing (1 for none).
    void accept(double h, double error, double crossing, bool narrowed, bool rejected);
    // The fraction of the last trial at which the first of candidates_ changes its contact bit (1
    // for none).
    double first_crossing(const ForceModel& model) const;
    // contact_change_time_ of the sample at `sample` s from the changes located up to it.
    void consume_contact_changes(double sample, double dt);

    double tolerance_;
    DormandPrince5 dp5_;  // the fixed-step method of the contract
    DormandPrince54 dp54_;
    State from_, now_, trial_, sample_;  // the last step's start and end, a trial, the last sample given
    std::vector<int> in_now_, in_trial_, candidates_, probe_;
    std::vector<ContactChange> changes_;
    const ForceModel* model_ = nullptr;
    double ball_inverse_mass_ = 0, cap_flight_ = 0, cap_contact_ = 0;
    double flight_share_ = 1;  // of the tolerance, for a step out of the ball's reach (flight_share)
    double h_ = 0, error_before_ = 1e-4;  // the next step's length (s); the last accepted error size
    double longest_step_ = 0, contact_change_time_ = NAN;
    bool continuing_ = false;
    long steps_ = 0;
};

}  // namespace tramp
