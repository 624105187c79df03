#ifndef meshblend_postprocess_solution_output_h
#define meshblend_postprocess_solution_output_h

#include <deal.II/base/config.h>

#include <deal.II/base/function.h>

#include <deal.II/lac/vector.h>

#include <deal.II/grid/tria.h>

#include <meshblend/spaces/approximation_space.h>

#include <string>

namespace meshblend
{
  namespace Postprocess
  {
    /**
     * Writes u_h of any space to a VTU file for ParaView: u_h is sampled at
     * the support points of FE_DGQ(max(1, degree)) on every background cell
     * (through the space's own shape data, so FE, EFG and the hybrid are
     * written alike), with the error u_h - u where @p exact is given and the
     * material id per cell, and patches subdivided @p subdivisions times
     * along the space's mapping. The file is written atomically.
     */
    template <int dim>
    void
    write_vtu(const dealii::Triangulation<dim>      &triangulation,
              const Spaces::ApproximationSpace<dim> &space,
              const dealii::Vector<double>          &coefficients,
              const dealii::Function<dim>           *exact,
              const std::string                     &filename,
              unsigned int                           subdivisions = 2);
  } // namespace Postprocess
} // namespace meshblend

#endif
