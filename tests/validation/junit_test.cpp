// validation/junit: the rows of checks.csv and failures.csv as JUnit XML, parsed back by libxml2
// and validated against the common schema (tests/support/junit.xsd): every check a testcase, each
// status its element, job failures shown, and every text escaped.
#include "validation/junit.hpp"

#include "tests/support/junit_reader.hpp"
#include "tests/support/test_folder.hpp"

#include <gtest/gtest.h>

namespace tramp {
namespace {

using test::JunitDocument;

const std::string kHeader =
    "case,metric,reference,candidate,reference_value,candidate_value,difference,tolerance,kind,status,reason\n";

// The rows as validate holds them, written here as the tables' text and read by their readers.
std::string xml_of(const std::string& checks, const std::string& failures = "") {
    const test::TempFolder folder;
    test::write_text(folder.path() / "checks.csv", kHeader + checks);
    test::write_text(folder.path() / "failures.csv", "case,engine,stage,time,message\n" + failures);
    return junit_xml(read_check_rows(folder.path() / "checks.csv"), read_failures(folder.path() / "failures.csv"));
}

TEST(Junit, EveryStatusHasItsElement) {
    const std::string xml = xml_of(
        "drop,apex_1,converged,model,1.5,1.51,0.0066,0.01,rel,PASS,\n"
        "drop,rest_sag,exact,model,-0.2,-0.3,0.1,1e-6,abs,FAIL,\n"
        "drop,apex_2,baseline,model,2,1.9,0.05,1e-9,rel,UNPREDICTABLE,no apex_2 in any converged run\n"
        "wide,apex_1,converged,bullet,1.5,,,0.01,rel,MISSING,bullet dynamic failed: it blew up\n"
        "wide,ball_rest_z,exact,model,,,,1e-6,abs,MISSING,ball_rest_z: not defined: the ball falls through\n"
        "wide,apex_1,converged,mujoco,1.5,,,0.01,rel,SKIPPED,mujoco cannot run this case: too large\n",
        "wide,bullet,dynamic,0.25,it blew up\n");
    const JunitDocument doc(xml);
    ASSERT_TRUE(doc.ok()) << doc.error() << "\n" << xml;
    EXPECT_EQ(doc.number("count(/testsuites/testsuite)"), 2);
    EXPECT_EQ(doc.number("count(//testcase)"), 6);
    EXPECT_EQ(doc.number("count(//testcase[not(*)])"), 1) << "one PASS";
    EXPECT_EQ(doc.number("count(//failure)"), 2) << "the FAIL and the MISSING without a job failure";
    EXPECT_EQ(doc.number("count(//error)"), 1) << "the MISSING whose engine failed";
    EXPECT_EQ(doc.number("count(//skipped)"), 2) << "UNPREDICTABLE and SKIPPED";
    // The counts on the elements agree with what they hold.
    EXPECT_EQ(doc.number("sum(//testsuite/@tests)"), 6);
    EXPECT_EQ(doc.number("sum(//testsuite/@failures)"), 2);
    EXPECT_EQ(doc.number("sum(//testsuite/@errors)"), 1);
    EXPECT_EQ(doc.number("sum(//testsuite/@skipped)"), 2);
    EXPECT_EQ(doc.number("/testsuites/@tests"), 6);
    EXPECT_EQ(doc.number("/testsuites/@failures"), 2);

    EXPECT_EQ(doc.text("//testsuite[1]/@name"), "drop");
    EXPECT_EQ(doc.text("//testsuite[1]/testcase[2]/@name"), "rest_sag exact\u2192model");
    EXPECT_EQ(doc.text("//testsuite[1]/testcase[2]/@classname"), "drop");
    EXPECT_EQ(doc.text("//testsuite[1]/testcase[2]/failure/@message"),
              "reference -0.2, candidate -0.3, difference 0.1, tolerance 1e-06 (abs)")
        << "every number as checks.csv writes it (csv::format_number)";
    EXPECT_EQ(doc.text("//skipped/@message"), "UNPREDICTABLE: no apex_2 in any converged run");
    EXPECT_EQ(doc.text("//testsuite[2]/testcase[3]/skipped/@message"),
              "SKIPPED: mujoco cannot run this case: too large");
    EXPECT_NE(doc.text("//error").find("job failed: wide bullet dynamic at t = 0.25 s: it blew up"), std::string::npos)
        << doc.text("//error");
    EXPECT_NE(doc.text("//testsuite[2]/testcase[2]/failure/@message").find("missing: ball_rest_z: not defined"),
              std::string::npos);
}

TEST(Junit, AFailureNoCheckCarriesIsInItsSuite) {
    // A failed rest stage of the model, while the model's checks all read other metrics and passed.
    const std::string xml =
        xml_of("drop,apex_1,converged,model,1.5,1.5,0,0.01,rel,PASS,\n",
               "drop,model,rest,3,relaxation did not settle\nlone,mujoco,start,0,scene too large\n");
    const JunitDocument doc(xml);
    ASSERT_TRUE(doc.ok()) << doc.error() << "\n" << xml;
    EXPECT_EQ(doc.number("count(//testcase)"), 1);
    EXPECT_EQ(doc.text("//testsuite[@name='drop']/system-err"),
              "FAILED  drop model rest at t = 3 s: relaxation did not settle\n");
    EXPECT_EQ(doc.number("count(//testsuite[@name='lone']/testcase)"), 0);
    EXPECT_EQ(doc.text("//testsuite[@name='lone']/system-err"), "FAILED  lone mujoco start: scene too large\n");
}

TEST(Junit, EveryTextIsEscaped) {
    // Quotes, markup, an entity, a CDATA end and a control character in a reason; the parser
    // must give back the text, the control character replaced (XML 1.0 cannot hold it).
    const std::string xml = xml_of("drop,apex_1,converged,model,1,2,1,0.1,abs,FAIL,\"" +
                                   std::string("a <b> & \"\"c\"\" 'd' ]]> &amp; \x01 end") + "\"\n" +
                                   "drop,apex_2,converged,model,1,2,1,0.1,abs,UNPREDICTABLE,\"" +
                                   std::string("line one\nline <two>") + "\"\n");
    const JunitDocument doc(xml);
    ASSERT_TRUE(doc.ok()) << doc.error() << "\n" << xml;
    EXPECT_EQ(doc.text("//failure"),
              "reference 1, candidate 2, difference 1, tolerance 0.1 (abs)\n"
              "a <b> & \"c\" 'd' ]]> &amp; \xEF\xBF\xBD end");
    EXPECT_EQ(doc.text("//skipped/@message"), "UNPREDICTABLE: line one\nline <two>")
        << "line break kept in an attribute";
}

// The reader itself: a testcase without a name, or a testsuite without its counts, is what a CI
// reporter would reject, and so does the schema; a bare '&' is not XML at all.
TEST(Junit, TheReaderRefusesWhatCiCannotRead) {
    EXPECT_FALSE(JunitDocument("<testsuites><testsuite name=\"a\" tests=\"1\" failures=\"0\" errors=\"0\">"
                               "<testcase classname=\"a\"/></testsuite></testsuites>")
                     .ok());
    EXPECT_FALSE(JunitDocument("<testsuites><testsuite name=\"a\"/></testsuites>").ok());
    EXPECT_FALSE(JunitDocument("<testsuites name=\"a & b\"/>").ok());
    EXPECT_TRUE(JunitDocument("<testsuites name=\"a &amp; b\"/>").ok());
}

// A failure's time in the line is failures.csv's text to the last digit, where the console
// prints 6 significant digits; a failure at t = 0 (nothing ran) has no time.
TEST(Junit, AFailureLineKeepsTheTimeAsTheTableHoldsIt) {
    const std::string xml = xml_of("drop,apex_1,converged,model,1.5,,,0.01,rel,MISSING,model dynamic failed\n",
                                   "drop,model,dynamic,0.123456789,blew up\ndrop,model,start,0,refused\n");
    const JunitDocument doc(xml);
    ASSERT_TRUE(doc.ok()) << doc.error() << "\n" << xml;
    EXPECT_EQ(doc.text("//error"),
              "job failed: drop model dynamic at t = 0.123456789 s: blew up\n"
              "job failed: drop model start: refused\n"
              "reference 1.5, candidate -, difference missing, tolerance 0.01 (rel)");
    const FailureRow f{"drop", "model", "dynamic", 0.123456789, "blew up"};
    EXPECT_EQ(format_failure(f), "drop model dynamic at t = 0.123457 s: blew up");
    EXPECT_EQ(format_failure(f, FailureTime::exact), "drop model dynamic at t = 0.123456789 s: blew up");
}

TEST(Junit, NoChecksIsAnEmptyValidDocument) {
    const JunitDocument doc(xml_of(""));
    ASSERT_TRUE(doc.ok()) << doc.error();
    EXPECT_EQ(doc.number("count(//testsuite)"), 0);
    EXPECT_EQ(doc.number("/testsuites/@tests"), 0);
}

}  // namespace
}  // namespace tramp
