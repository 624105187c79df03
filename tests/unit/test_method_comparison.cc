// The value a ratio expectation reads from a method's levels: measured
// where a level has the DoFs asked for, log-log interpolated between the
// levels around them, and labelled "extrapolated" beyond them, so that a
// check's line never passes an extrapolated value off as a measurement.

#include <meshblend/app/method_comparison.h>

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace meshblend;

namespace
{
  /// A method with levels at @p dofs DoFs whose L2 error is c N^(-1),
  /// a straight line in log-log coordinates.
  App::MethodRecord
  record_with_levels(const std::vector<double> &dofs)
  {
    App::MethodRecord record;
    for (const double n : dofs)
      {
        App::LevelRecord level;
        level.results.n_dofs = static_cast<unsigned int>(n);
        level.results.l2     = 3.0 / n;
        record.levels.push_back(level);
      }
    return record;
  }

  double
  l2_at(const App::MethodRecord &record, const double n, std::string &how)
  {
    return App::error_at_dofs(record, n, &Physics::SolveResults::l2, how);
  }
} // namespace

TEST(ErrorAtDofs, ALevelWithTheseDofsIsMeasured)
{
  const auto  record = record_with_levels({100, 400, 1600});
  std::string how;
  EXPECT_DOUBLE_EQ(l2_at(record, 400, how), 3.0 / 400);
  EXPECT_EQ(how, "measured");
}

TEST(ErrorAtDofs, BetweenLevelsIsInterpolatedOnTheLogLogLine)
{
  const auto  record = record_with_levels({100, 400, 1600});
  std::string how;
  // The line c/N through the two levels around 800 DoFs gives c/800 there;
  // interpolating linearly in N would give 0.005625, not 0.00375.
  EXPECT_NEAR(l2_at(record, 800, how), 3.0 / 800, 1e-15);
  EXPECT_EQ(how, "interpolated between its levels");
  EXPECT_NEAR(l2_at(record, 150, how), 3.0 / 150, 1e-15);
  EXPECT_EQ(how, "interpolated between its levels");
}

TEST(ErrorAtDofs, BeyondTheLevelsIsLabelledExtrapolated)
{
  const auto  record = record_with_levels({100, 400, 1600});
  std::string how;
  EXPECT_NEAR(l2_at(record, 6400, how), 3.0 / 6400, 1e-15);
  EXPECT_EQ(how, "extrapolated from its two finest levels");
  EXPECT_NEAR(l2_at(record, 50, how), 3.0 / 50, 1e-15);
  EXPECT_EQ(how, "extrapolated from its two coarsest levels");
}

TEST(ErrorAtDofs, ASingleLevelIsTakenAsItIs)
{
  const auto  record = record_with_levels({400});
  std::string how;
  EXPECT_DOUBLE_EQ(l2_at(record, 1600, how), 3.0 / 400);
  EXPECT_EQ(how, "on its only level");
}

TEST(ErrorAtDofs, AZeroErrorIsNotTakenToALogarithm)
{
  // An exact method (error 0 on a level) gives the finer level's value
  // instead of a NaN from log(0).
  auto record                 = record_with_levels({100, 400});
  record.levels[0].results.l2 = 0;
  std::string  how;
  const double e = l2_at(record, 200, how);
  EXPECT_FALSE(std::isnan(e));
  EXPECT_DOUBLE_EQ(e, 3.0 / 400);
}
