#include <meshblend/time/semi_discrete_wave.h>

namespace meshblend
{
  namespace Time
  {
    void
    conservative_smoothing(const SemiDiscreteWave &system,
                           const double            alpha,
                           dealii::Vector<double> &velocity)
    {
      if (alpha == 0)
        return;
      const auto                  &graph = system.neighbours();
      const auto                  &fixed = system.fixed();
      const dealii::Vector<double> old   = velocity;
      for (unsigned int i = 0; i < graph.indices.size(); ++i)
        {
          if (fixed[i])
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
            velocity[i] += alpha * sum / weights;
        }
    }
  } // namespace Time
} // namespace meshblend
