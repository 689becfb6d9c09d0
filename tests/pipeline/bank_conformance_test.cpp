#include "isc/pipeline/bank_conformance.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace isc {
namespace {

TemplateBank bank_of(int samples, std::size_t vertices) {
  TemplateBank bank;
  bank.options.samples = samples;
  bank.vertices = vertices;
  return bank;
}

TEST(BankConformance, ParametersNotGivenTakeTheBanksAndTheVerticesAreSet) {
  const TemplateBank bank = bank_of(60, 1500);
  DescriptorOptions wanted;
  wanted.samples = 10;  // not given: not compared
  IntakeOptions intake;
  conform_to_bank(bank, {}, wanted, intake);
  EXPECT_EQ(intake.vertices, 1500u);
  wanted.samples = 60;
  intake.vertices = 1500;
  EXPECT_NO_THROW(conform_to_bank(bank, {"samples", "vertices"}, wanted, intake)) << "the same values conform";
}

TEST(BankConformance, RefusesADifferingParameterByItsName) {
  const TemplateBank bank = bank_of(60, 1500);
  DescriptorOptions wanted;
  wanted.samples = 10;
  wanted.radii = {0.1, 0.2};
  IntakeOptions intake;
  try {
    conform_to_bank(bank, {"samples", "radii", "threads"}, wanted, intake);
    FAIL() << "samples 10 against the bank's 60";
  } catch (const BankConformanceError& e) {
    ASSERT_EQ(e.differences.size(), 2u);
    EXPECT_EQ(e.differences[0].name, "samples");
    EXPECT_EQ(e.differences[0].wanted, "10");
    EXPECT_EQ(e.differences[0].bank, "60");
    EXPECT_EQ(e.differences[1].name, "radii");
    EXPECT_EQ(e.differences[1].wanted, "0.1,0.2");
    EXPECT_EQ(std::string(e.what()),
              "the bank's templates were described with other parameters: samples 10 (bank: 60), radii 0.1,0.2 "
              "(bank: " +
                  e.differences[1].bank + ")");
  }
  EXPECT_EQ(intake.vertices, IntakeOptions{}.vertices) << "nothing set when refused";
}

TEST(BankConformance, RefusesAnotherVertexCountOnlyWhenGiven) {
  const TemplateBank bank = bank_of(60, 1500);
  IntakeOptions intake;
  intake.vertices = 1000;
  try {
    conform_to_bank(bank, {"vertices"}, bank.options, intake);
    FAIL();
  } catch (const BankConformanceError& e) {
    EXPECT_TRUE(e.differences.empty());
    EXPECT_EQ(e.vertices, 1000u);
    EXPECT_EQ(e.bank_vertices, 1500u);
    EXPECT_EQ(std::string(e.what()), "the bank's meshes were resampled to 1500 vertices, not 1000");
  }
  conform_to_bank(bank, {}, bank.options, intake);
  EXPECT_EQ(intake.vertices, 1500u);
}

TEST(BankConformance, TheBanksVerticesUnlessGiven) {
  const TemplateBank bank = bank_of(60, 1500);
  IntakeOptions intake;
  intake.vertices = 1000;
  take_bank_vertices(bank, {"vertices"}, intake);
  EXPECT_EQ(intake.vertices, 1000u) << "given: kept (evaluate-retrieval's choice)";
  take_bank_vertices(bank, {"samples"}, intake);
  EXPECT_EQ(intake.vertices, 1500u);
}

TEST(BankConformance, AParameterLeftOutOfTheBanksItemsHasItsDefaultThere) {
  // The default signature (hks) is not among option_items: asking for it
  // explicitly conforms, asking for another does not.
  const TemplateBank bank = bank_of(60, 2000);
  DescriptorOptions wanted = bank.options;
  IntakeOptions intake;
  EXPECT_NO_THROW(conform_to_bank(bank, {"signature"}, wanted, intake));
  wanted.signature = {SignatureKind::Wks};
  EXPECT_THROW(conform_to_bank(bank, {"signature"}, wanted, intake), BankConformanceError);
}

}  // namespace
}  // namespace isc
