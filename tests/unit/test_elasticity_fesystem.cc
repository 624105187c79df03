#include <deal.II/base/function.h>
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparse_direct.h>
#include <deal.II/lac/sparse_matrix.h>

#include <deal.II/grid/grid_generator.h>

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>

#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q.h>

#include <deal.II/numerics/vector_tools.h>

#include <meshblend/physics/elasticity_problem.h>
#include <meshblend/postprocess/solution_output.h>
#include <meshblend/spaces/fe_space.h>

#include "test_helpers.h"

using namespace meshblend;

namespace
{
  /// A smooth body force that is not in the FE space.
  class BodyForce : public dealii::Function<2>
  {
  public:
    BodyForce()
        : dealii::Function<2>(2)
    {}
    double
    value(const dealii::Point<2> &p, const unsigned int c) const override
    {
      return c == 0 ? std::sin(3 * p[0]) * p[1] : std::cos(2 * p[1]) + p[0];
    }
  };

  /**
   * Plane-strain elasticity as deal.II's step-8 writes it: an FESystem of
   * dim FE_Q(degree) with the symmetric-gradient form
   * lambda div u div v + 2 mu eps(u) : eps(v), clamped on the whole
   * boundary, solved by UMFPACK.
   */
  void
  solve_with_fesystem(const unsigned int      degree,
                      const unsigned int      n_q,
                      const double            lambda,
                      const double            mu,
                      dealii::DoFHandler<2>  &dof_handler,
                      dealii::Vector<double> &u)
  {
    const dealii::FESystem<2> fe(dealii::FE_Q<2>(degree), 2);
    dof_handler.distribute_dofs(fe);
    dealii::AffineConstraints<double> constraints;
    dealii::VectorTools::interpolate_boundary_values(
      dof_handler, 0, dealii::Functions::ZeroFunction<2>(2), constraints);
    constraints.close();
    dealii::DynamicSparsityPattern dsp(dof_handler.n_dofs());
    dealii::DoFTools::make_sparsity_pattern(dof_handler, dsp, constraints);
    dealii::SparsityPattern pattern;
    pattern.copy_from(dsp);
    dealii::SparseMatrix<double>                 A(pattern);
    dealii::Vector<double>                       b(dof_handler.n_dofs());
    const dealii::QGauss<2>                      quadrature(n_q);
    dealii::FEValues<2>                          fe_values(fe,
                                  quadrature,
                                  dealii::update_values |
                                    dealii::update_gradients |
                                    dealii::update_quadrature_points |
                                    dealii::update_JxW_values);
    const dealii::FEValuesExtractors::Vector     displacement(0);
    const BodyForce                              force;
    const unsigned int                           n = fe.n_dofs_per_cell();
    dealii::FullMatrix<double>                   Ac(n, n);
    dealii::Vector<double>                       bc(n);
    std::vector<dealii::types::global_dof_index> dofs(n);
    for (const auto &cell : dof_handler.active_cell_iterators())
      {
        fe_values.reinit(cell);
        Ac = 0;
        bc = 0;
        for (const unsigned int q : fe_values.quadrature_point_indices())
          {
            const double JxW = fe_values.JxW(q);
            const auto  &x   = fe_values.quadrature_point(q);
            for (unsigned int i = 0; i < n; ++i)
              {
                const auto eps_i =
                  fe_values[displacement].symmetric_gradient(i, q);
                const auto div_i = fe_values[displacement].divergence(i, q);
                for (unsigned int j = 0; j < n; ++j)
                  Ac(i, j) +=
                    (lambda * div_i * fe_values[displacement].divergence(j, q) +
                     2 * mu *
                       (eps_i *
                        fe_values[displacement].symmetric_gradient(j, q))) *
                    JxW;
                const unsigned int c = fe.system_to_component_index(i).first;
                bc(i) += fe_values.shape_value(i, q) * force.value(x, c) * JxW;
              }
          }
        cell->get_dof_indices(dofs);
        constraints.distribute_local_to_global(Ac, bc, dofs, A, b);
      }
    dealii::SparseDirectUMFPACK direct;
    direct.initialize(A);
    u.reinit(dof_handler.n_dofs());
    direct.vmult(u, b);
    constraints.distribute(u);
  }
} // namespace



// FEM elasticity in meshblend is the scalar FE_Q space with dim DoFs per
// node, interleaved [dim * i + c], so that FEM, EFG and the hybrid share one
// elasticity code. This checks that it is the same discretisation as the
// FESystem of FE_Q that deal.II programs use: the displacements agree to
// round-off at points across the domain, for degrees 1 and 2.
TEST(ElasticityFESystem, InterleavedFeQEqualsFESystem)
{
  for (const unsigned int degree : {1u, 2u})
    {
      dealii::Triangulation<2> tria;
      dealii::GridGenerator::hyper_cube(tria);
      tria.refine_global(3);
      const double E = 2.5, nu = 0.3;
      const double lambda = E * nu / ((1 + nu) * (1 - 2 * nu));
      const double mu     = E / (2 * (1 + nu));

      Spaces::FESpace<2>                       space(tria, degree);
      Physics::ElasticityData<2>               data;
      const BodyForce                          force;
      const dealii::Functions::ZeroFunction<2> zero(2);
      data.material.youngs_modulus = E;
      data.material.poisson_ratio  = nu;
      data.body_force              = &force;
      data.dirichlet               = &zero;
      data.dirichlet_parts[0]      = {true, true};
      Physics::ElasticitySettings settings;
      settings.quadrature_points = degree + 2;
      settings.solver.type       = "direct";
      Physics::ElasticityProblem<2> problem(tria, space, data, settings);
      problem.run();
      const auto &interleaved = problem.solution();

      dealii::DoFHandler<2>  dof_handler(tria);
      dealii::Vector<double> reference;
      solve_with_fesystem(
        degree, degree + 2, lambda, mu, dof_handler, reference);

      std::vector<dealii::Point<2>> points;
      for (unsigned int i = 1; i < 10; ++i)
        for (unsigned int j = 1; j < 10; ++j)
          points.emplace_back(0.1 * i + 0.013, 0.1 * j - 0.007);
      double largest = 0, difference = 0;
      for (unsigned int c = 0; c < 2; ++c)
        {
          const auto ours = Postprocess::evaluate_at_points(
            tria, space, interleaved, points, 2, c);
          for (unsigned int k = 0; k < points.size(); ++k)
            {
              dealii::Vector<double> value(2);
              dealii::VectorTools::point_value(dof_handler,
                                               reference,
                                               points[k],
                                               value);
              const double theirs = value[c];
              largest             = std::max(largest, std::abs(theirs));
              difference =
                std::max(difference, std::abs(ours[k].value - theirs));
            }
        }
      EXPECT_GT(largest, 1e-3) << "degree " << degree;
      EXPECT_LT(difference, 1e-12 * largest) << "degree " << degree;
    }
}
