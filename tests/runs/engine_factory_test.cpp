#include "runs/engine_factory.hpp"

#include "core/engine_names.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace tramp {
namespace {

// Every engine of the table that this build has states its memory (an engine without its figure
// would be refused nothing and estimated as the bare process), is built or solved as its traits
// say, and refuses a dt exactly when its traits say it does.
TEST(EngineFactory, EveryBuiltEngineStatesWhatItsTraitsPromise) {
    int built = 0;
    for (const EngineTraits& e : kEngines) {
        const EngineRegistration* r = registration_of(e.id);
        if (!r) continue;
        ++built;
        EXPECT_EQ(r->id, e.id) << e.name;
        EXPECT_NE(r->memory_bytes, nullptr) << e.name;
        EXPECT_EQ(r->make != nullptr, e.dynamic) << e.name;
        EXPECT_EQ(r->solve_static != nullptr, !e.dynamic) << e.name;
        EXPECT_EQ(r->require_stable_dt != nullptr, e.refuses_unstable_dt) << e.name;
        for (const std::string& scheme : e.schemes()) {
            if (!e.dynamic || e.integrators.empty()) break;
            Scene seed;
            seed.trampolines = {TrampolineSpec{}};
            EXPECT_GT(r->memory_bytes(seed, scheme), 0) << e.name << " " << scheme;
        }
    }
    // The model and exact are always built: a build with no rows would pass the loop vacuously.
    EXPECT_GE(built, 2);
}

TEST(EngineFactory, TheModelHasAMemoryFigureForEveryIntegrator) {
    Scene seed;
    seed.trampolines = {TrampolineSpec{}};
    const EngineRegistration* model = registration_of(EngineId::model);
    ASSERT_NE(model, nullptr);
    for (std::string_view name : kIntegratorNames) EXPECT_GT(model->memory_bytes(seed, std::string(name)), 0) << name;
    EXPECT_THROW(model->memory_bytes(seed, "no_such_scheme"), std::invalid_argument);
}

TEST(EngineFactory, ANameThatIsNoEngineOrAStaticOneBuildsNothing) {
    Scene seed;
    seed.trampolines = {TrampolineSpec{}};
    RunSettings run;
    EXPECT_THROW(make_engine("no_such_engine", seed, run), std::invalid_argument);
    EXPECT_THROW(make_engine("exact", seed, run), std::invalid_argument);
    EXPECT_NE(make_engine("model", seed, run), nullptr);
}

}  // namespace
}  // namespace tramp
