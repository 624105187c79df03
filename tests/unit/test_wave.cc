#include <deal.II/base/function_lib.h>

#include <deal.II/grid/grid_generator.h>

#include <meshblend/meshfree/particle_cloud.h>
#include <meshblend/physics/collocation_wave_1d.h>
#include <meshblend/physics/wave_problem.h>
#include <meshblend/spaces/fe_space.h>
#include <meshblend/time/critical_time_step.h>
#include <meshblend/time/leap_frog.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace meshblend;

namespace
{
  /// sin(pi x) on [0, 1].
  class FirstMode : public dealii::Function<1>
  {
  public:
    double
    value(const dealii::Point<1> &p, unsigned int = 0) const override
    {
      return std::sin(M_PI * p[0]);
    }
  };

  struct String
  {
    explicit String(
      const unsigned int        n_cells,
      const Physics::MassMatrix mass = Physics::MassMatrix::lumped)
    {
      dealii::GridGenerator::subdivided_hyper_cube(tria, n_cells, 0, 1, true);
      space = std::make_unique<Spaces::FESpace<1>>(tria, 1);
      Physics::WaveData<1> data;
      data.fixed_ids = {0, 1};
      Physics::WaveSettings settings;
      settings.mass = mass;
      wave =
        std::make_unique<Physics::WaveProblem<1>>(tria, *space, data, settings);
    }
    dealii::Triangulation<1>                 tria;
    std::unique_ptr<Spaces::FESpace<1>>      space;
    std::unique_ptr<Physics::WaveProblem<1>> wave;
  };
} // namespace

// Linear elements on a fixed string of N cells have the eigenvalues
// (4/h^2) sin^2(k pi / 2N) (lumped) and (6/h^2)(1 - cos t)/(2 + cos t),
// t = k pi / N (consistent), k < N; Lanczos must find the largest one
// (k = N - 1) to 1e-9, and from below.
TEST(CriticalTimeStep, MatchesLinearElementSpectrum)
{
  const unsigned int N = 32;
  const double       h = 1. / N;
  {
    String       s(N, Physics::MassMatrix::lumped);
    const auto   r = Time::critical_time_step(*s.wave);
    const double exact =
      4 / (h * h) * std::pow(std::sin((N - 1) * M_PI / (2 * N)), 2);
    EXPECT_NEAR(r.lambda_max / exact, 1, 1e-9) << r.iterations << " iterations";
    EXPECT_LE(r.lambda_max, exact * (1 + 1e-12)); // a Ritz value
  }
  {
    String       s(N, Physics::MassMatrix::consistent);
    const auto   r     = Time::critical_time_step(*s.wave);
    const double t     = (N - 1) * M_PI / N;
    const double exact = 6 / (h * h) * (1 - std::cos(t)) / (2 + std::cos(t));
    EXPECT_NEAR(r.lambda_max / exact, 1, 1e-9) << r.iterations << " iterations";
  }
}

// Below the critical step leap-frog keeps its discrete energy to round-off
// over 10^4 steps; above it the growth is caught and the run stops.
TEST(LeapFrog, ConservesEnergyBelowAndStopsAboveCriticalStep)
{
  String     s(32, Physics::MassMatrix::consistent);
  const auto critical = Time::critical_time_step(*s.wave);
  FirstMode  mode;

  Time::LeapFrogSettings settings;
  settings.time_step = 0.9 * critical.dt;
  settings.end_time  = 1e4 * settings.time_step;
  Time::StateVector u, v;
  s.wave->initialize_vector(v);
  s.wave->project(mode, u);
  double       first = 0, worst = 0;
  unsigned int steps = 0;
  Time::LeapFrog(*s.wave, settings)
    .run(u, v, [&](const Time::EnergyRecord &r, const auto &, const auto &) {
      if (r.step == 0)
        first = r.invariant;
      worst = std::max(worst, std::abs(r.invariant / first - 1));
      steps = r.step;
      return true;
    });
  EXPECT_EQ(steps, 10000u);
  EXPECT_LT(worst, 1e-10);

  settings.time_step = 1.1 * critical.dt;
  s.wave->project(mode, u);
  v                 = 0;
  unsigned int last = 0;
  EXPECT_THROW(
    Time::LeapFrog(*s.wave, settings)
      .run(u,
           v,
           [&](const Time::EnergyRecord &r, const auto &, const auto &) {
             last = r.step;
             return true;
           }),
    Time::ExcUnstableTimeStep);
  EXPECT_GT(last, 0u);
  EXPECT_LT(last, 10000u);
}

// The standing wave sin(pi x) cos(pi t) after one period by FEM and
// collocation: both close to the exact solution on 64 cells/particles.
TEST(LeapFrog, StandingWaveAfterOnePeriod)
{
  FirstMode mode;
  {
    String                 s(64, Physics::MassMatrix::consistent);
    const auto             critical = Time::critical_time_step(*s.wave);
    Time::LeapFrogSettings settings;
    settings.time_step = 0.5 * critical.dt;
    settings.end_time  = 2;
    Time::StateVector u, v;
    s.wave->initialize_vector(v);
    s.wave->project(mode, u);
    Time::LeapFrog(*s.wave, settings)
      .run(u, v, [](const auto &, const auto &, const auto &) { return true; });
    // t = 2: the exact solution is sin(pi x) again.
    EXPECT_LT(s.wave->l2_error(u, mode), 2e-3);
  }
  {
    Meshfree::ParticleCloud<1> cloud;
    const unsigned int         n = 65;
    for (unsigned int i = 0; i < n; ++i)
      cloud.add(dealii::Point<1>(i / (n - 1.)), 3.5 / (n - 1), 1. / (n - 1));
    const Meshfree::Kernel<1>  kernel(Meshfree::KernelType::cubic_spline,
                                     Meshfree::SupportShape::ball);
    Physics::CollocationWave1D wave(cloud, kernel, 2, 1., true, true);
    const auto                 critical = Time::critical_time_step(wave);
    EXPECT_GT(critical.dt, 0.);
    Time::LeapFrogSettings settings;
    settings.time_step = 0.5 * critical.dt;
    settings.end_time  = 2;
    Time::StateVector u, v;
    wave.initialize_vector(v);
    wave.interpolate(mode, u);
    Time::LeapFrog(wave, settings)
      .run(u, v, [](const auto &, const auto &, const auto &) { return true; });
    double worst = 0;
    for (const double x : {0.1, 0.3, 0.5, 0.7, 0.9})
      worst = std::max(worst, std::abs(wave.value(u, x) - std::sin(M_PI * x)));
    EXPECT_LT(worst, 2e-3);
  }
}

// Conservative smoothing on a fixed string of linear elements (consistent
// mass, equal weights h/6 between neighbours): alpha = 1/2 removes the
// node-to-node mode (-1)^i in one step, and sum_i s_i v_i (s_i the weights
// to the free neighbours) is kept for any velocity.
TEST(ConservativeSmoothing, RemovesTheNodeToNodeModeAndKeepsTheWeightedSum)
{
  const unsigned int N = 8;
  String             s(N, Physics::MassMatrix::consistent);
  const auto         x = s.space->dof_positions();
  Time::StateVector  v;
  s.wave->initialize_vector(v);
  const auto at = [&](const unsigned int i) {
    return static_cast<unsigned int>(std::lround(x[i][0] * N));
  };
  for (unsigned int i = 0; i < v.size(); ++i)
    v[i] = at(i) == 0 || at(i) == N ? 0. : (at(i) % 2 == 0 ? 1. : -1.);
  s.wave->smooth(0.5, v);
  EXPECT_LT(v.linfty_norm(), 1e-14);

  // Each interior node has two neighbours, but the nodes next to the fixed
  // ends have one free neighbour: s_i = h/6 (2 or 1).
  const auto weight = [&](const unsigned int i) {
    return at(i) == 0 || at(i) == N ? 0.
                                    : (at(i) == 1 || at(i) == N - 1 ? 1. : 2.);
  };
  double before = 0;
  for (unsigned int i = 0; i < v.size(); ++i)
    {
      v[i] = at(i) == 0 || at(i) == N ? 0. : std::sin(3. * at(i)) + 0.1 * at(i);
      before += weight(i) * v[i];
    }
  const Time::StateVector old = v;
  s.wave->smooth(0.3, v);
  double after = 0, change = 0;
  for (unsigned int i = 0; i < v.size(); ++i)
    {
      after += weight(i) * v[i];
      change += std::abs(v[i] - old[i]);
    }
  EXPECT_NEAR(after, before, 1e-13);
  EXPECT_GT(change, 0.1);
  // Node 1 sees node 2 only: v_1 + 0.3 (v_2 - v_1).
  for (unsigned int i = 0; i < v.size(); ++i)
    {
      if (at(i) != 1)
        continue;
      for (unsigned int j = 0; j < v.size(); ++j)
        {
          if (at(j) == 2)
            {
              EXPECT_NEAR(v[i], old[i] + 0.3 * (old[j] - old[i]), 1e-14);
            }
        }
    }
}
