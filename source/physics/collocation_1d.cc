#include <deal.II/base/exceptions.h>

#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <meshblend/physics/collocation_1d.h>

namespace meshblend
{
  namespace Physics
  {
    Collocation1D::Collocation1D(const Meshfree::ParticleCloud<1> &cloud,
                                 const Meshfree::Kernel<1>        &kernel,
                                 const unsigned int                degree)
        : cloud(cloud)
        , search(cloud, kernel.shape())
        , evaluator(cloud,
                    kernel,
                    Meshfree::ShapeFunctionEvaluator<1>::AdditionalData(
                      Meshfree::Correction::mls, degree))
    {
      AssertThrow(cloud.size() >= 2,
                  dealii::ExcMessage(
                    "Collocation needs at least two particles."));
      for (unsigned int j = 1; j < cloud.size(); ++j)
        AssertThrow(cloud.position(j)[0] > cloud.position(j - 1)[0],
                    dealii::ExcMessage("Collocation particles must be sorted "
                                       "by position without duplicates."));
    }



    LinearAlgebra::SolverReport
    Collocation1D::solve(const Coefficients                  &k,
                         const dealii::Function<1>           &f,
                         const EndCondition                  &left,
                         const EndCondition                  &right,
                         const LinearAlgebra::SolverSettings &solver)
    {
      const unsigned int n = cloud.size();
      // One row per particle: which functional of u_h it carries.
      struct Row
      {
        std::vector<unsigned int> columns;
        std::vector<double>       entries;
        double                    rhs;
      };
      std::vector<Row>               rows(n);
      dealii::DynamicSparsityPattern dsp(n, n);
      for (unsigned int i = 0; i < n; ++i)
        {
          const dealii::Point<1> x   = cloud.position(i);
          const auto             ids = search.particles_covering(x);
          evaluator.reinit({x},
                           ids,
                           x,
                           -1,
                           Meshfree::values | Meshfree::gradients |
                             Meshfree::hessians);
          const EndCondition *end =
            i == 0 ? &left : (i + 1 == n ? &right : nullptr);
          Row &row    = rows[i];
          row.columns = ids;
          row.entries.resize(ids.size());
          for (unsigned int m = 0; m < ids.size(); ++m)
            {
              const double psi = evaluator.value(0, m);
              const double d1  = evaluator.gradient(0, m)[0];
              const double d2  = evaluator.hessian(0, m)[0][0];
              if (end && end->type == EndCondition::dirichlet)
                row.entries[m] = psi;
              else if (end && end->type == EndCondition::neumann)
                row.entries[m] = d1;
              else
                row.entries[m] = k.a * d2 + k.b * d1 + k.c * psi;
              dsp.add(i, ids[m]);
            }
          row.rhs =
            (end && end->type != EndCondition::none) ? end->value : f.value(x);
        }
      dealii::TrilinosWrappers::SparseMatrix matrix;
      matrix.reinit(dsp);
      const auto                            all = dealii::complete_index_set(n);
      dealii::TrilinosWrappers::MPI::Vector rhs(all, MPI_COMM_WORLD),
        u(all, MPI_COMM_WORLD);
      for (unsigned int i = 0; i < n; ++i)
        {
          for (unsigned int m = 0; m < rows[i].columns.size(); ++m)
            matrix.set(i, rows[i].columns[m], rows[i].entries[m]);
          rhs[i] = rows[i].rhs;
        }
      matrix.compress(dealii::VectorOperation::insert);
      rhs.compress(dealii::VectorOperation::insert);
      // The collocation matrix is not symmetric: never CG.
      auto settings = solver;
      if (settings.type == "auto" || settings.type == "cg-amg")
        settings.type = "direct";
      settings.dimension = 1;
      const auto report  = LinearAlgebra::solve(matrix, u, rhs, settings);
      coefficients.resize(n);
      for (unsigned int j = 0; j < n; ++j)
        coefficients[j] = u[j];
      return report;
    }



    double
    Collocation1D::value(const double x) const
    {
      const dealii::Point<1> p(x);
      const auto             ids = search.particles_covering(p);
      evaluator.reinit({p}, ids, p, -1, Meshfree::values);
      double u = 0;
      for (unsigned int m = 0; m < ids.size(); ++m)
        u += evaluator.value(0, m) * coefficients[ids[m]];
      return u;
    }



    double
    Collocation1D::derivative(const double x) const
    {
      const dealii::Point<1> p(x);
      const auto             ids = search.particles_covering(p);
      evaluator.reinit({p}, ids, p, -1, Meshfree::values | Meshfree::gradients);
      double du = 0;
      for (unsigned int m = 0; m < ids.size(); ++m)
        du += evaluator.gradient(0, m)[0] * coefficients[ids[m]];
      return du;
    }
  } // namespace Physics
} // namespace meshblend
