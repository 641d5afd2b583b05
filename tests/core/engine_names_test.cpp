// core/engine_names.hpp: names parse into their ids and back, and the traits table states what
// docs/engines.md says of each engine — which is static, which schemes each offers and of what
// order (docs/integrators.md), which refuses an unstable dt, which locates contact changes.
#include "core/engine_names.hpp"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

namespace tramp {
namespace {

TEST(EngineNames, EveryNameParsesToItsOwnRowAndBack) {
    const std::vector<std::string> names = {"model", "bullet", "bullet_native", "mujoco",
                                            "exact", "modal",  "modal_exact",   "independent"};
    ASSERT_EQ(kEngines.size(), names.size());
    for (std::size_t i = 0; i < names.size(); ++i) {
        const auto id = engine_id(names[i]);
        ASSERT_TRUE(id) << names[i];
        EXPECT_EQ(engine_traits(*id).name, names[i]);
        EXPECT_EQ(engine_rank(names[i]), i) << "reports show engines in the list's order";
        EXPECT_EQ(find_engine(names[i]), &engine_traits(*id));
    }
    for (const char* other : {"converged", "baseline", "stated", "0.5", "", "Model", "model "}) {
        EXPECT_FALSE(engine_id(other)) << other;
        EXPECT_EQ(find_engine(other), nullptr) << other;
        EXPECT_EQ(engine_rank(other), kEngines.size()) << other;
    }
    EXPECT_EQ(engine_list(), "model, bullet, bullet_native, mujoco, exact, modal, modal_exact, independent");
}

TEST(EngineNames, OnlyExactIsStatic) {
    for (const EngineTraits& e : kEngines) EXPECT_EQ(e.dynamic, e.id != EngineId::exact) << e.name;
    EXPECT_EQ(engine_traits(EngineId::exact).own_order, 0) << "a static solve has no step";
    EXPECT_TRUE(engine_traits(EngineId::exact).integrators.empty());
    EXPECT_EQ(engine_traits(EngineId::modal_exact).own_order, 0) << "the exact motion has no step";
}

TEST(EngineNames, ModalOffersEveryFixedStepIntegratorAtTheModelsOrderAndLocatesNoContact) {
    const EngineTraits& modal = engine_traits(EngineId::modal);
    const EngineTraits& model = engine_traits(EngineId::model);
    // Every scheme but the error-controlled one: its step follows its error estimate, so it has no
    // one-step matrix (modal/step_map.hpp) and modal refuses it.
    for (const auto name : kIntegratorNames) {
        if (name == "adaptive") {
            EXPECT_EQ(modal.integrator(name), nullptr);
            continue;
        }
        EXPECT_EQ(modal.order(name), model.order(name)) << name;
    }
    EXPECT_EQ(modal.integrators.size() + 1, kIntegratorNames.size());
    EXPECT_FALSE(modal.locates_contact_changes()) << "it runs no scene with contact";
    EXPECT_FALSE(modal.refuses.empty());
    // One code, not the model's: a consensus counts the two as one.
    EXPECT_EQ(lineage_of("modal")->code, lineage_of("modal_exact")->code);
    EXPECT_NE(lineage_of("modal")->code, lineage_of("model")->code);
}

TEST(EngineNames, TheModelOffersEveryIntegratorWithItsOrder) {
    const EngineTraits& model = engine_traits(EngineId::model);
    ASSERT_EQ(model.integrators.size(), kIntegratorNames.size());
    for (const auto name : kIntegratorNames) EXPECT_NE(model.integrator(name), nullptr) << name;
    // docs/integrators.md: Euler and its implicit sibling first order, Verlet and the substepped
    // Verlet second, RK4 fourth, the located Dormand–Prince fifth.
    EXPECT_EQ(model.order("symplectic_euler"), 1);
    EXPECT_EQ(model.order("implicit_euler"), 1);
    EXPECT_EQ(model.order("velocity_verlet"), 2);
    EXPECT_EQ(model.order("contact_substep"), 2);
    EXPECT_EQ(model.order("rk4"), 4);
    EXPECT_EQ(model.order("contact_events"), 5);
    EXPECT_EQ(model.integrator("leapfrog"), nullptr);
}

TEST(EngineNames, OnlyContactSubstepSubstepsAndWithAnIntegratorTheModelOffers) {
    const EngineTraits& model = engine_traits(EngineId::model);
    for (const IntegratorTraits& i : model.integrators) {
        EXPECT_EQ(i.substep_scheme.empty(), i.name != "contact_substep") << i.name;
        if (!i.substep_scheme.empty()) {
            const IntegratorTraits* inner = model.integrator(i.substep_scheme);
            ASSERT_NE(inner, nullptr) << i.substep_scheme;
            EXPECT_EQ(inner->order, i.order) << "the substepped scheme keeps the order of the one it runs";
        }
    }
}

TEST(EngineNames, MujocoOffersEulerAndRk4AndBulletItsOwnFirstOrderStep) {
    const EngineTraits& mujoco = engine_traits(EngineId::mujoco);
    ASSERT_EQ(mujoco.integrators.size(), 2u);
    EXPECT_EQ(mujoco.order("symplectic_euler"), 1);
    EXPECT_EQ(mujoco.order("rk4"), 4);
    EXPECT_EQ(mujoco.integrator("contact_substep"), nullptr);
    EXPECT_FALSE(mujoco.refuses.empty()) << "MuJoCo's size limits and missing counterparts are refused";
    for (const EngineId id : {EngineId::bullet, EngineId::bullet_native}) {
        const EngineTraits& bullet = engine_traits(id);
        EXPECT_TRUE(bullet.integrators.empty()) << "Bullet ignores the case's integrator";
        EXPECT_EQ(bullet.order("rk4"), 1) << "the deformable solver's step, whatever the case names";
        EXPECT_EQ(bullet.order("symplectic_euler"), 1);
    }
}

TEST(EngineNames, OnlyTheModelRefusesAnUnstableDtAndLocatesContactChanges) {
    for (const EngineTraits& e : kEngines) {
        EXPECT_EQ(e.refuses_unstable_dt, e.id == EngineId::model) << e.name;
        EXPECT_EQ(e.locates_contact_changes(), e.id == EngineId::model) << e.name;
    }
    for (const IntegratorTraits& i : engine_traits(EngineId::model).integrators)
        EXPECT_EQ(i.locates_contact_changes, i.name == "contact_events" || i.name == "adaptive") << i.name;
}

TEST(EngineNames, OnlyTheModelsAdaptiveIsErrorControlled) {
    // docs/integrators.md: every other scheme of every engine steps at the case's dt.
    for (const EngineTraits& e : kEngines) {
        for (const IntegratorTraits& i : e.integrators)
            EXPECT_EQ(e.error_controlled(i.name), e.id == EngineId::model && i.name == "adaptive")
                << e.name << " " << i.name;
        EXPECT_FALSE(e.error_controlled(e.own_step)) << e.name << ": its own step is fixed";
    }
}

TEST(EngineNames, SourcesAreTheEnginesAndTheTwoReferenceWords) {
    for (const EngineTraits& e : kEngines) {
        const auto source = source_id(e.name);
        ASSERT_TRUE(source) << e.name;
        EXPECT_EQ(lineage_of(e.name)->source, e.name);
        EXPECT_FALSE(is_reference_word(e.name)) << e.name;
    }
    EXPECT_EQ(source_id("converged"), SourceId::converged);
    EXPECT_EQ(source_id("baseline"), SourceId::baseline);
    EXPECT_TRUE(is_reference_word("converged"));
    EXPECT_TRUE(is_reference_word("baseline"));
    for (const char* other : {"0.5", "-1", "stated", "", "Converged"}) {
        EXPECT_FALSE(source_id(other)) << other;
        EXPECT_FALSE(is_reference_word(other)) << other;
    }
    // Each id stands for its own name, and names its row of kLineages (source_id counts on the
    // enum following the table's order).
    const std::vector<std::pair<SourceId, std::string>> named = {{SourceId::model, "model"},
                                                                 {SourceId::converged, "converged"},
                                                                 {SourceId::bullet, "bullet"},
                                                                 {SourceId::bullet_native, "bullet_native"},
                                                                 {SourceId::mujoco, "mujoco"},
                                                                 {SourceId::exact, "exact"},
                                                                 {SourceId::modal, "modal"},
                                                                 {SourceId::modal_exact, "modal_exact"},
                                                                 {SourceId::independent, "independent"},
                                                                 {SourceId::baseline, "baseline"}};
    ASSERT_EQ(named.size(), kLineages.size());
    for (const auto& [id, name] : named) {
        EXPECT_EQ(source_id(name), id) << name;
        EXPECT_EQ(kLineages[static_cast<std::size_t>(id)].source, name);
    }
    EXPECT_EQ(source_list(),
              "model, converged, bullet, bullet_native, mujoco, exact, modal, modal_exact, independent, baseline");
}

TEST(EngineNames, ListsEngineFindsAnIdInAListOfNames) {
    const std::vector<std::string> engines = {"model", "mujoco"};
    EXPECT_TRUE(lists_engine(engines, EngineId::mujoco));
    EXPECT_TRUE(lists_engine(engines, EngineId::model));
    EXPECT_FALSE(lists_engine(engines, EngineId::bullet));
    EXPECT_FALSE(lists_engine(std::vector<std::string>{"converged", "mujocoo"}, EngineId::mujoco));
}

}  // namespace
}  // namespace tramp
