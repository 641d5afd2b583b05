// fuzz_cases: the input is split at NUL bytes into up to six sections, written into a temp folder
// and read by tramp::load_cases (and load_checks), as `tramp run` / `tramp validate` would:
//
//   scenes.csv \0 cases.csv \0 checks.csv \0 overrides (one KEY=VALUE a line) \0 case names (one a line)
//   \0 --shard text
//
// A section that is not there is a file that is not there (an input without NUL has no cases.csv).
// Expected rejections: tramp::InputError, tramp::csv::Error, std::invalid_argument, each with a
// one-line message (docs/cli.md). Anything else (a crash, another exception, a sanitizer report, a
// hang, a loaded case that breaks what load_cases promises) is a bug. Among those promises:
// every case, scene and engine name is an identifier, and every path a run of a loaded
// case writes lies inside the output folder; a path outside OUT is a crash. The paths are checked
// twice, joined naively (OUT / case / engine / ...) and through
// tramp::output_path, which must accept every loaded name and agree with the naive join.
#include "core/identifier.hpp"
#include "core/input_error.hpp"
#include "fuzz_support.hpp"
#include "model/integrators/integrator.hpp"
#include "model/integrators/stability.hpp"
#include "tables/case_table.hpp"
#include "tables/csv.hpp"
#include "tables/output_paths.hpp"
#include "validation/checks.hpp"
#include "validation/selection.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using tramp_fuzz::bug;

const fs::path& folder() { return tramp_fuzz::scratch_folder("tramp-fuzz-cases"); }

void put(const fs::path& path, const std::string* text) {
    std::error_code ignored;
    fs::remove(path, ignored);
    if (!text) return;
    std::ofstream out(path, std::ios::binary);
    out << *text;
    if (!out.good()) bug("cannot write the fuzz input", path.string());
}

// Overrides and case names come from argv in `tramp`, one shell word each: split at CR as well as
// LF, so no value carries a line break (a message quoting a user's own argument is not the issue).
std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::size_t start = 0;
    while (start < text.size()) {
        const std::size_t end = std::min(text.find_first_of("\r\n", start), text.size());
        if (end > start) lines.push_back(text.substr(start, end - start));
        start = end + 1;
    }
    return lines;
}

// Whether `path` lies strictly inside `out`, judged on the text alone (no file is written).
bool inside(const fs::path& path, const fs::path& out) {
    const fs::path relative = path.lexically_normal().lexically_relative(out.lexically_normal());
    return !relative.empty() && relative.is_relative() && *relative.begin() != ".." && relative != ".";
}

// Every path a run, validate or sweep of case `c` on `engine` writes under OUT (runs/runner.cpp,
// runs/vtk_frames.cpp, studies/sweep.cpp), must be inside OUT: joined naively, and by output_path.
void check_output_paths(const tramp::CaseSpec& c, const std::string& engine) {
    const fs::path out = folder() / "out";  // never created: the paths are only looked at
    const std::vector<std::vector<std::string>> written = {{c.name, engine, "ball.csv"},
                                                           {c.name, engine, "snapshots.csv"},
                                                           {c.name, engine, "replay.csv"},
                                                           {c.name, engine, "frames", "nets_000000.vtk"},
                                                           {c.name, engine, "frames", "ball.vtk.series"},
                                                           {"converged", c.name, engine + ".csv"},
                                                           {"converged", c.name, engine + "_z.csv"}};
    for (const auto& parts : written) {
        fs::path naive = out;
        for (const auto& part : parts) naive /= part;
        if (!inside(naive, out)) bug("a loaded case writes outside the output folder", naive.string());
        fs::path checked;
        try {
            checked = parts.size() == 3 ? tramp::output_path(out, {parts[0], parts[1], parts[2]})
                                        : tramp::output_path(out, {parts[0], parts[1], parts[2], parts[3]});
        } catch (const std::invalid_argument& e) {
            bug("output_path refuses a path of a loaded case", e.what());
        }
        if (!inside(checked, out)) bug("output_path returned a path outside the output folder", checked.string());
        if (checked != naive.lexically_normal()) bug("output_path and the plain join disagree", checked.string());
    }
}

void require_identifier(const std::string& name, const char* what) {
    if (const auto problem = tramp::identifier_problem(name))
        bug(std::string(what) + " that is not an identifier accepted: " + *problem, name);
}

// What load_cases promises about every case it returns (tables/case_table.hpp, docs/tables.md).
void check_library(const tramp::CaseLibrary& library, const std::vector<std::string>& selected) {
    std::set<std::string> names;
    std::set<std::string> folded;
    const auto engines = tramp::known_engines();
    for (const auto& e : engines) require_identifier(e, "a known engine");
    for (const auto& c : library.cases) {
        if (c.name.empty()) bug("a case without a name");
        if (!names.insert(c.name).second) bug("duplicate case accepted", c.name);
        require_identifier(c.name, "a case name");
        require_identifier(c.scene_name, "a scene name");
        if (tramp::is_reserved_output_name(c.name)) bug("a case named like a file at the top of OUT accepted", c.name);
        if (!folded.insert(tramp::identifier_fold(c.name)).second)
            bug("case names differing only in letter case accepted", c.name);
        for (auto e = c.engines.begin(); e != c.engines.end(); ++e) {
            if (std::find(c.engines.begin(), e, *e) != e) bug("an engine listed twice accepted", *e);
            check_output_paths(c, *e);
        }
        if (!selected.empty() && std::find(selected.begin(), selected.end(), c.name) == selected.end())
            bug("a case that was not selected", c.name);
        if (c.scene.trampolines.empty()) bug("a case without trampolines", c.name);
        try {
            tramp::validate_scene(c.scene);
        } catch (const std::invalid_argument& e) {
            bug("load_cases returned a scene that validate_scene rejects", e.what());
        }
        if (!(c.run.dt > 0) || !(c.run.duration > 0)) bug("dt or duration not > 0 accepted", c.name);
        for (const auto& e : c.engines)
            if (std::find(engines.begin(), engines.end(), e) == engines.end()) bug("unknown engine accepted", e);
        std::unique_ptr<tramp::Integrator> integrator;
        try {
            integrator = tramp::make_integrator(c.run.integrator);
        } catch (const std::invalid_argument& e) {
            bug("load_cases accepted an integrator make_integrator rejects", e.what());
        }
        // The preflight of `tramp run` (runs/runner.cpp): a dt above the estimate is bad input.
        try {
            tramp::require_stable_dt(c.scene, c.run.dt, c.run.duration, *integrator);
        } catch (const std::invalid_argument& e) {
            tramp_fuzz::require_one_line(e.what(), "require_stable_dt std::invalid_argument");
        }
        // The estimate is a dt: positive (or 0 when a stiffness overflows), never NaN.
        const double limit = integrator->dt_limit(c.scene, c.run.duration);
        if (!(limit >= 0)) bug("a stability estimate that is not a dt >= 0", c.name);
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::vector<std::string> sections = tramp_fuzz::split_sections(data, size, 5);
    auto section = [&](std::size_t i) -> const std::string* { return i < sections.size() ? &sections[i] : nullptr; };

    const fs::path& dir = folder();
    put(dir / "scenes.csv", section(0));
    put(dir / "cases.csv", section(1));
    put(dir / "checks.csv", section(2));
    const std::vector<std::string> override_lines = section(3) ? lines_of(*section(3)) : std::vector<std::string>{};
    const std::vector<std::string> selected = section(4) ? lines_of(*section(4)) : std::vector<std::string>{};

    // `tramp validate --shard` reads its text before any table.
    if (section(5)) {
        try {
            const tramp::Shard shard = tramp::parse_shard(*section(5));
            if (shard.index < 1 || shard.index > shard.count) bug("a shard outside 1 <= K <= N accepted", *section(5));
        } catch (const tramp::InputError& e) {
            tramp_fuzz::require_one_line(e.what(), "parse_shard tramp::InputError");
        } catch (const std::exception& e) {
            bug("parse_shard threw something other than InputError", e.what());
        }
    }
    try {
        std::vector<tramp::Override> overrides;
        for (const auto& line : override_lines) overrides.push_back(tramp::parse_override(line));
        const tramp::CaseLibrary library = tramp::load_cases(dir, overrides, selected);
        check_library(library, selected);
        if (section(2)) {
            const auto checks = tramp::load_checks(dir / "checks.csv", library);
            const auto engines = tramp::known_engines();
            for (const auto& c : checks) {
                if (!(c.tolerance >= 0)) bug("negative or NaN tolerance accepted", c.id());
                if (c.stated && !std::isfinite(*c.stated)) bug("a stated figure that is not finite", c.id());
                if (c.stated && c.kind == tramp::CheckKind::rel && *c.stated == 0)
                    bug("a relative check against a stated 0", c.id());
                for (const auto& e : tramp::engines_of(c))
                    if (std::find(engines.begin(), engines.end(), e) == engines.end())
                        bug("a check reads an unknown engine", e);
                // Judged without any result: every check is missing a value, with a one-line reason.
                const tramp::CheckResult r = tramp::evaluate_check(c, {}, {});
                if (r.status != tramp::CheckStatus::missing || r.passed())
                    bug("a check passed without a value", c.id());
                tramp_fuzz::require_one_line(r.reason, "CheckResult::reason");
            }
            std::vector<const tramp::CaseSpec*> cases;
            for (const auto& c : library.cases) cases.push_back(&c);
            for (const auto& job : tramp::validation_jobs(cases, checks))
                if (std::find(engines.begin(), engines.end(), job.engine) == engines.end())
                    bug("a job on an unknown engine", job.engine);
        }
    } catch (const tramp::InputError& e) {
        tramp_fuzz::require_one_line(e.what(), "tramp::InputError");
    } catch (const tramp::csv::Error& e) {
        tramp_fuzz::require_one_line(e.what(), "tramp::csv::Error");
    } catch (const std::invalid_argument& e) {
        tramp_fuzz::require_one_line(e.what(), "std::invalid_argument");
    } catch (const std::exception& e) {
        bug("unexpected exception type", e.what());
    } catch (...) {
        bug("a non-exception was thrown");
    }
    return 0;
}
