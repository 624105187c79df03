#include <deal.II/base/exceptions.h>

#include <meshblend/time/semi_discrete_wave.h>

#include <vector>

namespace meshblend
{
  namespace Time
  {
    std::vector<std::uint64_t>
    SemiDiscreteWave::dof_names() const
    {
      StateVector x;
      initialize_vector(x);
      std::vector<std::uint64_t> names;
      names.reserve(x.locally_owned_size());
      for (const auto i : x.locally_owned_elements())
        names.push_back(i);
      return names;
    }



    const SemiDiscreteWave::Neighbours &
    SemiDiscreteWave::neighbours() const
    {
      static const Neighbours none;
      return none;
    }



    void
    SemiDiscreteWave::smooth(const double alpha, StateVector &velocity) const
    {
      conservative_smoothing(*this, alpha, velocity);
    }



    void
    conservative_smoothing(const SemiDiscreteWave &system,
                           const double            alpha,
                           StateVector            &velocity)
    {
      if (alpha == 0)
        return;
      const auto &graph = system.neighbours();
      AssertThrow(velocity.locally_owned_size() == velocity.size(),
                  dealii::ExcMessage(
                    "Conservative smoothing runs on one process: it reads "
                    "every DoF's neighbours (" +
                    system.name() + "). Run it without mpirun."));
      double                   *v = velocity.begin();
      const std::vector<double> old(velocity.begin(), velocity.end());
      for (unsigned int i = 0; i < graph.indices.size(); ++i)
        {
          if (system.is_fixed(i))
            continue;
          double sum = 0, weights = 0;
          for (unsigned int k = 0; k < graph.indices[i].size(); ++k)
            {
              const unsigned int j = graph.indices[i][k];
              if (j == i)
                continue;
              sum += graph.weights[i][k] * (old[j] - old[i]);
              weights += graph.weights[i][k];
            }
          if (weights > 0)
            v[i] += alpha * sum / weights;
        }
    }
  } // namespace Time
} // namespace meshblend
