// OUT/diagnosis.csv (tables/diagnosis_table.hpp): written and read back unchanged, header only for
// no rows, a name that is no source refused with its position, and the summary's sentences.
#include "tables/diagnosis_table.hpp"

#include "core/input_error.hpp"
#include "tables/case_table.hpp"
#include "tests/support/test_folder.hpp"

#include <gtest/gtest.h>

namespace tramp {
namespace {

using test::read_text;
using test::TempFolder;
using test::write_text;

const DiagnosisRow kPlanted = {"seed_drop", {"model"}, {"converged", "bullet"}, {"bullet"}, "stiffness", 1.0099, 0.999};
const DiagnosisRow kShared = {"seed_four", {"model", "converged"}, {"bullet", "mujoco"}, {"bullet"}, "damping", 0.97,
                              0.4};
const DiagnosisRow kNone = {"seed_rest", {}, {}, {"model", "bullet"}, "", std::nullopt, std::nullopt, {}};
// A case no factor backs: its failed rows crossed a change of phase structure.
const DiagnosisRow kJumped = {
    "seed_drop",
    {"model"},
    {"converged", "bullet"},
    {"bullet"},
    "",
    std::nullopt,
    std::nullopt,
    {"jumped: contact_duration_2 0.128 → 0.052 (phase structure changed: 2 → 3 contact phases)",
     "not smooth: max_energy_gain 3.9807e-08 → 4.3737e-08 (off the line)"}};

bool same(const DiagnosisRow& a, const DiagnosisRow& b) {
    return a.case_name == b.case_name && a.suspect == b.suspect && a.agrees == b.agrees && a.disagrees == b.disagrees &&
        a.parameter == b.parameter && a.factor == b.factor && a.explained == b.explained && a.unbacked == b.unbacked;
}

TEST(DiagnosisTable, RoundTrip) {
    TempFolder dir;
    const auto path = dir.path() / "diagnosis.csv";
    write_diagnosis(path, {kPlanted, kShared, kNone, kJumped});
    const auto back = load_diagnosis(path);
    ASSERT_EQ(back.size(), 4u);
    EXPECT_TRUE(same(back[0], kPlanted));
    EXPECT_TRUE(same(back[1], kShared));
    EXPECT_TRUE(same(back[2], kNone));
    EXPECT_TRUE(same(back[3], kJumped));
    write_diagnosis(path, {});
    EXPECT_EQ(read_text(path), "case,suspect,agrees,disagrees,parameter,factor,explained,unbacked\n");
}

TEST(DiagnosisTable, ANameThatIsNoSourceIsRefusedWhereItIs) {
    TempFolder dir;
    const auto path = dir.path() / "diagnosis.csv";
    write_text(path,
               "case,suspect,agrees,disagrees,parameter,factor,explained,unbacked\nseed_drop,model;ode,bullet,,,,,\n");
    try {
        load_diagnosis(path);
        FAIL() << "read a suspect that is no engine";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(path.string() + ":2:11"), std::string::npos) << e.what();
    }
}

TEST(DiagnosisTable, OneParagraphPerSuspect) {
    const auto paragraphs = diagnosis_paragraphs({kPlanted, kShared, kNone, kPlanted});
    ASSERT_EQ(paragraphs.size(), 3u);
    EXPECT_EQ(paragraphs[0].rfind("model (the model's force code (model/)) disagrees with bullet in 2 cases", 0), 0u);
    EXPECT_NE(paragraphs[0].find("seed_drop: stiffness ×1.0099 (explains 99.9%)"), std::string::npos);
    EXPECT_NE(paragraphs[1].find("model and converged, which share the model's force code (model/), disagree"),
              std::string::npos);
    EXPECT_NE(paragraphs[1].find("no parameter explains it — a defect in a law or in the code (closest: damping ×0.97"),
              std::string::npos);
    EXPECT_EQ(paragraphs[2], "No consensus in 1 case: model and bullet disagree among themselves; seed_rest.");
    EXPECT_TRUE(diagnosis_paragraphs({}).empty());
}

// A suspect only a stated figure convicts (its consensus has no member: seam_bounce's touch_1 = 0
// against bullet) fails that figure; it disagrees with no source.
TEST(DiagnosisTable, ASuspectOnlyAStatedFigureConvictsFailsThatFigure) {
    const DiagnosisRow stated = {"seam_bounce", {"bullet"}, {}, {}, "", std::nullopt, std::nullopt, {}};
    const auto paragraphs = diagnosis_paragraphs({stated});
    ASSERT_EQ(paragraphs.size(), 1u);
    EXPECT_EQ(paragraphs[0].find("disagrees with"), std::string::npos) << paragraphs[0];
    EXPECT_EQ(paragraphs[0].rfind("bullet (", 0), 0u) << paragraphs[0];
    EXPECT_NE(paragraphs[0].find(") fails a value stated by hand in 1 case; seam_bounce"), std::string::npos)
        << paragraphs[0];
}

// independent, the one source with an observation of its own, against every other: the summary
// names the shared observation as the other explanation (a defect there moves all the others alike).
TEST(DiagnosisTable, AnOwnObserverAgainstTheRestNamesTheSharedObservationToo) {
    const DiagnosisRow own = {
        "seed_loaded", {"independent"}, {"model", "exact"}, {"model", "exact"}, "", std::nullopt, std::nullopt, {}};
    const auto paragraphs = diagnosis_paragraphs({own, kPlanted});
    ASSERT_EQ(paragraphs.size(), 2u);
    EXPECT_NE(paragraphs[0].find("disagrees with model and exact in 1 case — or the observation all of these share"),
              std::string::npos)
        << paragraphs[0];
    EXPECT_EQ(paragraphs[1].find("observation all of these share"), std::string::npos) << paragraphs[1];
}

// A case no factor backs names none: the summary says what jumped instead of a parameter.
TEST(DiagnosisTable, WhatNoFactorBacksIsSaidNotFitted) {
    const std::string text = diagnosis_paragraph({&kJumped});
    EXPECT_NE(text.find("no factor backed — jumped: contact_duration_2 0.128 → 0.052"), std::string::npos) << text;
    EXPECT_NE(text.find("not smooth: max_energy_gain"), std::string::npos) << text;
    EXPECT_EQ(text.find("×"), std::string::npos) << text;
}

}  // namespace
}  // namespace tramp
