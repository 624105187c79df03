#ifndef meshblend_app_space_factory_h
#define meshblend_app_space_factory_h

#include <deal.II/grid/tria.h>

#include <meshblend/app/scene.h>
#include <meshblend/spaces/approximation_space.h>

#include <memory>
#include <set>

namespace meshblend
{
  namespace App
  {
    /**
     * The space of the method @p choice on @p tria, as its row of the
     * method table says, with the scene's particle, band and kernel
     * entries; a hybrid without @p essential boundary ids is the pure
     * meshfree space of its correction.
     */
    template <int dim>
    std::unique_ptr<Spaces::ApproximationSpace<dim>>
    make_space(const Scene                                &scene,
               const MethodChoice                         &choice,
               const dealii::Triangulation<dim>           &tria,
               const std::set<dealii::types::boundary_id> &essential);
  } // namespace App
} // namespace meshblend

#endif
