#include "model/forces.hpp"

#include "model/contact_term.hpp"
#include "model/gravity_term.hpp"
#include "model/link_term.hpp"

#include <algorithm>

namespace tramp {

ForceModel::ForceModel(const Scene& scene, int threads) : scene_(scene), threads_(std::max(1, threads)) {
    validate_scene(scene);
    inverse_mass_.resize(scene.total_nodes());
    int offset = 0;
    for (const auto& t : scene.trampolines) {
        for (int iy = 0; iy < t.n; ++iy)
            for (int ix = 0; ix < t.n; ++ix)
                inverse_mass_[offset + ix + t.n * iy] = t.is_boundary(ix, iy) ? 0.0 : 1.0 / t.node_mass;
        offset += t.node_count();
    }
    if (scene.gravity != 0) terms_.push_back(std::make_unique<GravityTerm>(scene, inverse_mass_));
    offset = 0;
    for (const auto& t : scene.trampolines) {
        const LinkTerm* links = nullptr;
        if (t.stiffness != 0 || t.damping != 0) {
            auto term = std::make_unique<LinkTerm>(t, static_cast<int>(links_of_.size()), offset, threads_);
            links = term.get();
            terms_.push_back(std::move(term));
        }
        links_of_.push_back(links);
        offset += t.node_count();
    }
    if (scene.ball) {
        ball_inverse_mass_ = 1.0 / scene.ball->mass;
        auto contact = std::make_unique<ContactTerm>(scene);
        contact_ = contact.get();
        terms_.push_back(std::move(contact));
    }
    base_.resize(node_count());
    base_.clear();
    for (auto it = terms_.begin(); it != terms_.end();) {
        if (!(*it)->is_constant()) {
            ++it;
            continue;
        }
        add_to_base(**it);
        it = terms_.erase(it);
    }
}

ForceModel::~ForceModel() = default;

void ForceModel::add_to_base(const ForceTerm& constant_term) {
    constant_term.accumulate(initial_state(scene_), base_);
    constant_term_names_.push_back(constant_term.name());
    base_is_zero_[0] = (base_.node.x == 0.0).all();
    base_is_zero_[1] = (base_.node.y == 0.0).all();
    base_is_zero_[2] = (base_.node.z == 0.0).all();
}

void ForceModel::add_term(std::unique_ptr<ForceTerm> term) {
    if (term->is_constant()) {
        add_to_base(*term);
        return;
    }
    unknown_to_row_sweep_.push_back(term->name());
    terms_.push_back(std::move(term));
}

void ForceModel::evaluate(const State& state, Forces& forces) const {
    forces.node.x = base_.node.x;  // no reallocation once sized
    forces.node.y = base_.node.y;
    forces.node.z = base_.node.z;
    forces.ball = base_.ball;
    forces.contact_nodes = 0;
    forces.first_trampoline = -1;
    for (const auto& term : terms_) term->accumulate(state, forces);
}

void ForceModel::count_contacts(const State& state, Forces& forces) const {
    forces.contact_nodes = 0;
    forces.first_trampoline = -1;
    if (contact_) contact_->count(state, forces);
}

bool ForceModel::contact_within_reach(const State& state, double margin) const {
    return contact_ && contact_->within_reach(state, margin);
}

std::vector<std::string> ForceModel::term_names() const {
    std::vector<std::string> names = constant_term_names_;
    for (const auto& term : terms_) names.push_back(term->name());
    return names;
}

}  // namespace tramp
