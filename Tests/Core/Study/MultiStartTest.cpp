// A multi-start's guesses: seeded, the same everywhere, keeping the ends and the ranges.
#include "Core/Study/MultiStart.h"

#include <gtest/gtest.h>

#include "Core/Model/Model.h"
#include "Tests/Support/Expectations.h"

namespace spacetime {
namespace {

Trajectory straightPendulumGuess(const Model& model) {
  Trajectory t({model.coordinates()[0].path + "/value", "other"});
  for (int i = 0; i <= 20; ++i) t.appendRow(i / 20.0, Eigen::Vector2d(-1.5 + 3.0 * i / 20.0, 7.0));
  return t;
}

std::unique_ptr<Model> loadPendulum() { return Model::load(std::string(SPACETIME_SOURCE_DIR) + "/Models/pendulum.osim"); }

TEST(MultiStart, TheSameSeedAndStartGiveTheSameGuessAndOtherStartsAnother) {
  const auto model = loadPendulum();
  MultiStart m;
  m.starts = 3;
  const Trajectory guess = straightPendulumGuess(*model);
  const Eigen::VectorXd a = m.guessForStart(guess, *model, 1).column(0);
  EXPECT_EQ(a, m.guessForStart(guess, *model, 1).column(0));
  EXPECT_GT((a - m.guessForStart(guess, *model, 2).column(0)).norm(), 0.1);
  m.seed = 2;
  EXPECT_GT((a - m.guessForStart(guess, *model, 1).column(0)).norm(), 0.1);
}

TEST(MultiStart, APerturbedGuessKeepsItsEndsAndOtherColumns) {
  const auto model = loadPendulum();
  MultiStart m;
  const Trajectory guess = straightPendulumGuess(*model);
  const Trajectory start = m.guessForStart(guess, *model, 0);
  EXPECT_NEAR(start.value(0, 0), -1.5, 1e-12);
  EXPECT_NEAR(start.value(20, 0), 1.5, 1e-12);
  EXPECT_GT((start.column(0) - guess.column(0)).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_EQ(start.column(1), guess.column(1));
}

TEST(MultiStart, ARandomGuessStaysWithinAClampedRange) {
  const auto model = Model::load(std::string(SPACETIME_SOURCE_DIR) + "/Models/luxo.osim");
  const CoordinateInfo* clamped = nullptr;
  for (const CoordinateInfo& c : model->coordinates())
    if (c.clamped && !clamped) clamped = &c;
  ASSERT_NE(clamped, nullptr);
  Trajectory guess({clamped->path + "/value"});
  for (int i = 0; i <= 30; ++i) guess.appendRow(i / 30.0, Eigen::VectorXd::Constant(1, clamped->rangeMin));
  MultiStart m;
  m.guess = "random";
  double spread = 0;
  for (int start = 0; start < 8; ++start) {
    const Eigen::VectorXd q = m.guessForStart(guess, *model, start).column(0);
    EXPECT_GE(q.minCoeff(), clamped->rangeMin);
    EXPECT_LE(q.maxCoeff(), clamped->rangeMax);
    spread = std::max(spread, q.maxCoeff() - q.minCoeff());
  }
  EXPECT_GT(spread, 0.3 * (clamped->rangeMax - clamped->rangeMin));
}

TEST(MultiStart, BadSettingsAreRefused) {
  MultiStart m;
  m.starts = 0;
  EXPECT_CONTAINS(test::errorMessage([&] { m.validate(); }), "at least 1");
  m.starts = 2;
  m.guess = "perturb";
  EXPECT_CONTAINS(test::errorMessage([&] { m.validate(); }), "did you mean 'perturbed'");
}

}  // namespace
}  // namespace spacetime
