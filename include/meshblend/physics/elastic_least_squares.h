#ifndef meshblend_physics_elastic_least_squares_h
#define meshblend_physics_elastic_least_squares_h

#include <deal.II/base/config.h>

#include <deal.II/base/function.h>

#include <deal.II/lac/vector.h>

#include <meshblend/physics/local_systems.h>
#include <meshblend/spaces/cell_shape_data.h>

namespace meshblend
{
  namespace Physics
  {
    /**
     * The least-squares stabilisation of nodal integration (Beissel &
     * Belytschko 1996) at the particle points of @p cd, which hold second
     * derivatives: alpha h^2 / (lambda + 2 mu) (div sigma(u) + f,
     * div sigma(v)) with h^2 = V^(2/dim), the strong residual of a
     * material that is constant near the particle. The exact solution
     * has no residual, so the scheme stays consistent.
     */
    template <int dim>
    void
    add_elastic_least_squares(const Spaces::CellShapeData<dim> &cd,
                              double                            alpha,
                              double                            lambda,
                              double                            mu,
                              const dealii::Function<dim>      *body_force,
                              dealii::Vector<double>           &force,
                              LocalSystems::Part               &part);
  } // namespace Physics
} // namespace meshblend

#endif
