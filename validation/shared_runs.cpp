#include "validation/shared_runs.hpp"

#include "core/engine_names.hpp"
#include "core/metric_families.hpp"
#include "truth/truth.hpp"

#include <map>

namespace tramp {

namespace {

const std::string kIndependent(engine_traits(EngineId::independent).name);

// The physics a job's run depends on, with the stages it runs; empty for a job of another engine.
std::string physics_key(const RunJob& job) {
    if (job.engine != kIndependent) return {};
    const auto& s = job.stages;
    return truth_fingerprint(job.spec->as_run_by(job.engine)) + "stages " + std::to_string(s.rest) +
        std::to_string(s.loaded) + std::to_string(s.dynamic) + std::to_string(s.order);
}

}  // namespace

std::vector<std::size_t> standing_jobs(const std::vector<RunJob>& jobs) {
    std::vector<std::size_t> stands_for(jobs.size());
    std::map<std::string, std::size_t> first;
    for (std::size_t i = 0; i < jobs.size(); ++i) {
        const std::string key = physics_key(jobs[i]);
        stands_for[i] = key.empty() ? i : first.emplace(key, i).first->second;
    }
    return stands_for;
}

std::vector<EngineResult> run_jobs_once_per_physics(const std::vector<RunJob>& jobs, int threads,
                                                    const RecordOptions& record, Progress* shown) {
    const std::vector<std::size_t> stands_for = standing_jobs(jobs);
    std::vector<RunJob> own;
    std::vector<std::size_t> slot(jobs.size());  // a standing job's index in `own`
    for (std::size_t i = 0; i < jobs.size(); ++i)
        if (stands_for[i] == i) slot[i] = own.size(), own.push_back(jobs[i]);
    std::vector<EngineResult> ran = run_jobs(own, threads, {}, record, shown);
    std::vector<EngineResult> results;
    for (std::size_t i = 0; i < jobs.size(); ++i) {
        EngineResult r = ran[slot[stands_for[i]]];
        if (stands_for[i] != i) {
            r.case_name = jobs[i].spec->name;
            r.notes.push_back("the run of " + jobs[stands_for[i]].spec->name +
                              ", whose physics it shares (its dt and integrator play no part); cpu_seconds 0");
            for (Metric& m : r.metrics)  // no CPU was spent on it: the run's cost is counted once
                if (m.name == metric_name(MetricFamilyId::cpu_seconds)) m.value = 0;
        }
        results.push_back(std::move(r));
    }
    return results;
}

}  // namespace tramp
