#include "runs/run_info.hpp"

#include "core/input_error.hpp"
#include "runs/engine_factory.hpp"
#include "runs/machine_info.hpp"
#include "tables/csv.hpp"
#include "tables/output_paths.hpp"
#include "tables/text_hash.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <map>
#include <sstream>

namespace tramp {

namespace {

std::string git_describe() {
    const std::string command = "git -C \"" TRAMP_SOURCE_DIR "\" describe --always --dirty --abbrev=12 2>/dev/null";
    std::FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return "unknown";
    std::array<char, 128> buffer{};
    std::string text;
    while (std::fgets(buffer.data(), buffer.size(), pipe)) text += buffer.data();
    const int status = pclose(pipe);
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    return status == 0 && !text.empty() ? text : "unknown";
}

}  // namespace

namespace {

// The library engine `id` runs on, from its registration; "none" when it is not built.
std::string library_version(EngineId id) {
    const EngineRegistration* r = registration_of(id);
    return r ? r->version() : "none";
}

}  // namespace

RunInfo current_run_info(const std::string& command, const std::vector<Override>& overrides) {
    const std::string bullet = library_version(EngineId::bullet);
    const std::string mujoco = library_version(EngineId::mujoco);
    return {command, utc_now(), git_describe(), bullet, mujoco, overrides_text(overrides)};
}

std::string version_text() {
    const RunInfo info = current_run_info("");
    auto line = [](const std::string& component, const std::string& version) {
        return version == "none" ? component + " none\n" : version + "\n";
    };
    return std::string("tramp ") + TRAMP_VERSION + " (" + info.git_commit + ")\n" +
        line("Bullet", info.bullet_version) + line("MuJoCo", info.mujoco_version) +
        library_version(EngineId::independent) + "\n";
}

std::string overrides_text(const std::vector<Override>& overrides) {
    const bool plain_sets_only = std::all_of(overrides.begin(), overrides.end(), [](const Override& o) {
        return o.engine.empty() && o.op == OverrideOp::set;
    });
    std::vector<std::string> items;
    if (!plain_sets_only) {  // a scale or an engine's --set acts on what came before it
        for (const auto& o : overrides) items.push_back(o.text());
        return csv::joined(items, ";");
    }
    std::map<std::string, std::string> last;
    for (const auto& o : overrides) last[o.key] = o.value;
    for (const auto& [key, value] : last) items.push_back(key + "=" + value);
    return csv::joined(items, ";");
}

std::string case_tables_hash(const std::filesystem::path& cases_dir) {
    std::string all;
    for (const char* table : kCaseTableFiles) {
        const auto path = cases_dir / table;
        if (!std::filesystem::exists(path)) continue;
        std::ifstream in(path, std::ios::binary);
        std::ostringstream content;
        content << in.rdbuf();
        if (!in && !in.eof()) throw InputError(path.string() + ": cannot read");
        // Name and length first, so no two different sets of tables concatenate to the same text.
        all += std::string(table) + '\0' + std::to_string(content.str().size()) + '\0' + content.str();
    }
    return hash_text(all);
}

void write_run_info(const std::filesystem::path& out, const RunInfo& info, const std::filesystem::path& cases_dir) {
    csv::write_file_atomic(output_path(out, {"run_info.csv"}), {"key", "value"},
                           {{"command", info.command},
                            {"date_utc", info.date_utc},
                            {"git_commit", info.git_commit},
                            {"bullet_version", info.bullet_version},
                            {"mujoco_version", info.mujoco_version},
                            {"case_tables", case_tables_hash(cases_dir)},
                            {"overrides", info.overrides}});
    std::filesystem::create_directories(output_path(out, {"cases"}));
    for (const char* table : kCaseTableFiles) {
        const auto source = cases_dir / table;
        if (!std::filesystem::exists(source)) continue;
        std::filesystem::copy_file(source, output_path(out, {"cases", table}),
                                   std::filesystem::copy_options::overwrite_existing);
    }
}

}  // namespace tramp
