// fuzz_outputs: failures.csv, stability_map.csv and checks.csv as `tramp report` reads them, from
// an output folder that may come from anywhere (an archived or hand-edited run). The input is split at NUL
// bytes into up to three sections, written into a temp folder and read by their readers in tables/:
//
//   failures.csv \0 stability_map.csv \0 checks.csv
//
// Expected rejection: tramp::InputError with a one-line message naming the file. Anything else
// (a crash, another exception, a sanitizer report, a hang) is a bug.
#include "core/input_error.hpp"
#include "fuzz_support.hpp"
#include "tables/case_table.hpp"
#include "tables/check_table.hpp"
#include "tables/failure_table.hpp"
#include "tables/stability_map_table.hpp"

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using tramp_fuzz::bug;

const fs::path& folder() { return tramp_fuzz::scratch_folder("tramp-fuzz-outputs"); }

void put(const fs::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out.good()) bug("cannot write the fuzz input", path.string());
}

template <typename Load>
void read(const fs::path& path, Load load) {
    try {
        load(path);
    } catch (const tramp::InputError& e) {
        tramp_fuzz::require_one_line(e.what(), "tramp::InputError");
        if (std::string(e.what()).find(path.filename().string()) == std::string::npos)
            bug("an InputError that does not name the file", e.what());
    } catch (const std::exception& e) {
        bug("unexpected exception type", e.what());
    } catch (...) {
        bug("a non-exception was thrown");
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::vector<std::string> sections = tramp_fuzz::split_sections(data, size, 2);
    const fs::path& dir = folder();
    const char* names[] = {"failures.csv", "stability_map.csv", "checks.csv"};
    for (std::size_t i = 0; i < sections.size(); ++i) put(dir / names[i], sections[i]);

    read(dir / "failures.csv", [](const fs::path& p) { (void)tramp::read_failures(p); });
    if (sections.size() > 1)
        read(dir / "stability_map.csv", [](const fs::path& p) {
            for (const auto& point : tramp::read_stability_map(p)) (void)point.ratio();
        });
    if (sections.size() > 2)
        read(dir / "checks.csv", [](const fs::path& p) {
            for (const auto& c : tramp::read_check_rows(p)) (void)c.ratio(), (void)c.id();
        });
    return 0;
}
