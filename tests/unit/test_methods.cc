// The method table and the scene's checks against it: every name the
// pattern of Method/Compare accepts is a row, and the checks refuse what
// an equation or a dimension does not run, with the messages users see.

#include <deal.II/base/exceptions.h>

#include <meshblend/app/methods.h>
#include <meshblend/app/scene.h>
#include <meshblend/io/error_message.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

using namespace meshblend;

namespace
{
  /// The message of the exception that @p f throws, as the program prints
  /// it ("" if none).
  template <typename F>
  std::string
  message_of(const F &f)
  {
    try
      {
        f();
      }
    catch (const std::exception &e)
      {
        return IO::error_message(e);
      }
    return "";
  }
} // namespace

TEST(MethodTable, EveryPatternNameIsARow)
{
  const std::string names = App::method_names();
  std::size_t       start = 0;
  unsigned int      count = 0;
  while (start <= names.size())
    {
      const auto end  = std::min(names.find('|', start), names.size());
      const auto item = names.substr(start, end - start);
      EXPECT_NO_THROW(App::find_method(item.substr(0, item.find(':')))) << item;
      ++count;
      start = end + 1;
    }
  // Each row by its bare name and with each degree up to max(2, its own).
  unsigned int expected = 0;
  for (const auto &m : App::method_table())
    expected += 1 + std::max(2u, m.max_degree);
  EXPECT_EQ(count, expected);
  EXPECT_NE(message_of([] { App::find_method("magic"); }).find("efg-nitsche"),
            std::string::npos);
}

TEST(MethodTable, RowsSayWhatTheyAre)
{
  EXPECT_EQ(App::find_method("fem").space, App::SpaceKind::fe);
  EXPECT_EQ(App::find_method("efg-rkpm-nitsche").correction,
            Meshfree::Correction::rkpm);
  EXPECT_EQ(App::find_method("efg-rkpm-nitsche").dirichlet,
            Boundary::DirichletMethod::nitsche);
  EXPECT_EQ(App::find_method("hybrid-smoothed").twin, "hybrid");
  EXPECT_TRUE(App::find_method("hybrid").accepts("wave"));
  EXPECT_FALSE(App::find_method("efg-lagrange").accepts("elasticity"));
}

TEST(MethodTable, ChecksRefuseWhatDoesNotRun)
{
  const auto refusal = [](const std::string &name,
                          unsigned int       degree,
                          const std::string &equation,
                          unsigned int       dimension,
                          bool               vci) {
    return message_of([&] {
      App::check_methods({{name, degree}}, equation, dimension, vci);
    });
  };
  EXPECT_EQ(refusal("hybrid", 2, "diffusion", 2, true), "");
  EXPECT_EQ(refusal("fem", 3, "elasticity", 3, false), "");
  EXPECT_EQ(refusal("collocation", 2, "wave", 1, false), "");
  EXPECT_NE(refusal("efg-nitsche", 1, "wave", 1, false)
              .find("cannot hold a fixed boundary exactly"),
            std::string::npos);
  EXPECT_NE(refusal("hybrid-smoothed", 1, "diffusion", 2, false)
              .find("is a method for Problem/Equation = wave"),
            std::string::npos);
  EXPECT_NE(refusal("efg-lagrange", 1, "elasticity", 2, false)
              .find("not with Lagrange multipliers"),
            std::string::npos);
  EXPECT_NE(refusal("collocation", 2, "wave", 2, false)
              .find("collocation is the 1D string"),
            std::string::npos);
  EXPECT_NE(refusal("hybrid", 3, "diffusion", 2, false)
              .find("particle bases go up to degree 2"),
            std::string::npos);
  EXPECT_NE(refusal("efg-lagrange", 1, "diffusion", 2, true)
              .find("Method/VCI = true works with"),
            std::string::npos);
}

TEST(Scene, RefusesEntriesItDoesNotUse)
{
  EXPECT_NO_THROW(App::read_scene("", {}));
  const std::string unused = message_of([] {
    App::read_scene("",
                    {"Elasticity/Poisson ratio=0.25",
                     "Method/Dirichlet penalty=50"});
  });
  EXPECT_NE(unused.find("Elasticity/Poisson ratio = 0.25"), std::string::npos)
    << unused;
  // The default scene compares fem, efg-nitsche and hybrid: no penalty.
  EXPECT_NE(unused.find("Method/Dirichlet penalty = 50"), std::string::npos)
    << unused;
  // Set to its default, an entry passes whatever the scene runs.
  EXPECT_NO_THROW(App::read_scene("", {"Elasticity/Poisson ratio=0.3"}));
}

TEST(Scene, OverridesReachTheirStructs)
{
  const auto scene = App::read_scene("",
                                     {"Solver/AMG smoother sweeps=4",
                                      "Method/Nitsche parameter=50",
                                      "Mesh/Refinements=2"});
  EXPECT_EQ(scene.solver.amg_sweeps, 4u);
  EXPECT_EQ(scene.weak_dirichlet.nitsche, 50.);
  EXPECT_EQ(scene.mesh.refinements, 2u);
  EXPECT_EQ(scene.method.methods.size(), 3u);
}
