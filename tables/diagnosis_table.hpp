// OUT/diagnosis.csv (docs/cli.md): per case with a failing check, the engine or engines that
// disagree with a consensus of the others and the one physical parameter that best explains the
// discrepancy (docs/metrics.md#diagnosis), with its one writer, its one reader and the summary
// `tramp validate` prints and the report opens with.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace tramp {

// At or above this share of the discrepancy a parameter explains it; below, the closest candidate
// is named and the discrepancy is put down to a defect in a law or in the code.
inline constexpr double kExplainedEnough = 0.9;

struct DiagnosisRow {
    std::string case_name;
    std::vector<std::string> suspect;  // empty: no consensus
    std::vector<std::string> agrees;  // the consensus
    std::vector<std::string>
        disagrees;  // who the suspect disagrees with (no consensus: every engine in a disagreement)
    std::string parameter;  // the best candidate, even below kExplainedEnough; empty when none was tried
    std::optional<double> factor;  // the value that explains the discrepancy over the value in the table
    std::optional<double> explained;  // 1 − residual²/discrepancy², tolerance-scaled
    // What no factor backs (docs/metrics.md#diagnosis): a failed row that jumped or is not smooth
    // ("jumped: contact_duration_2 0.128 → 0.052 (…)"), a fit whose sign opposes a smooth case's.
    std::vector<std::string> unbacked;
    bool explains() const { return explained && *explained >= kExplainedEnough; }
};

// case,suspect,agrees,disagrees,parameter,factor,explained: names joined by ';', header only for
// no rows; written atomically.
void write_diagnosis(const std::filesystem::path& path, const std::vector<DiagnosisRow>& rows);
// Reads it back (through tables/table_reader.hpp); InputError naming file, line and column for a
// name that is no engine, converged truth or baseline.
std::vector<DiagnosisRow> load_diagnosis(const std::filesystem::path& path);

// What broke, one paragraph per suspect (the rows of one suspect together, in the order first
// named; the cases without a consensus last): who disagrees with whom, the code they share, and
// the explanation. Empty for no rows.
std::vector<std::string> diagnosis_paragraphs(const std::vector<DiagnosisRow>& rows);

// The rows of one suspect, as diagnosis_paragraphs groups them, and the paragraph of one group.
std::vector<std::vector<const DiagnosisRow*>> rows_by_suspect(const std::vector<DiagnosisRow>& rows);
std::string diagnosis_paragraph(const std::vector<const DiagnosisRow*>& group);

// "model, converged and bullet": how a list of names reads in a sentence.
std::string spoken_list(const std::vector<std::string>& names);

}  // namespace tramp
