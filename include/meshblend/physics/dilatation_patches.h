#ifndef meshblend_physics_dilatation_patches_h
#define meshblend_physics_dilatation_patches_h

#include <deal.II/base/config.h>

#include <deal.II/grid/tria.h>

#include <meshblend/physics/dilatation_projection.h>
#include <meshblend/spaces/approximation_space.h>
#include <meshblend/spaces/cell_shape_data.h>

#include <functional>
#include <vector>

namespace meshblend
{
  namespace Physics
  {
    /**
     * Where the B-bar projection of degree k = p - 1 runs over more than
     * one cell. On a cell where particles live, about one particle (dim
     * DoFs) falls to each background cell, fewer than the dim + 1
     * constraints of P1: a cell-wise P1 projection for the degree-2
     * meshfree methods constrains more than it frees, while P0 (what
     * degree 1 uses) cannot
     * hold a linear div u, which costs them the quadratic patch test and
     * their rates wherever div u is not constant (on the plane-strain
     * Kirsch plate at nu = 0.3 their L2 rate fell to 1.7). So for p >= 2
     * the projection runs over the family of sibling cells (the 2^dim
     * children of one parent, all active) when any of them holds
     * particles: 2^dim particles, that is 2^dim dim DoFs, against dim + 1
     * constraints, the ratio of Q2-P1disc. Pi still reproduces a div u in
     * P_k, so the patch tests hold across zones. Cells without a complete
     * family (the unrefined mesh, an adaptively refined border) keep the
     * projection on the cell alone.
     *
     * The family's first child (designated()) assembles the patch's
     * volumetric term; the sparsity pattern couples the patch's functions.
     */
    template <int dim>
    class DilatationPatches
    {
    public:
      using cell_iterator =
        typename dealii::Triangulation<dim>::active_cell_iterator;

      explicit DilatationPatches(const Spaces::ApproximationSpace<dim> &space)
          : space(space)
      {}

      /// The projection degree k = p - 1 on every cell.
      unsigned int
      degree() const
      {
        return space.degree() - 1;
      }

      /// Whether the projection of @p cell runs over its family.
      bool
      patched(const cell_iterator &cell) const;

      /// Whether @p cell is the first cell of its patch (or not patched).
      bool
      designated(const cell_iterator &cell) const;

      /// The cells of @p cell's patch, the designated one first (the cell
      /// alone where not patched).
      void
      cells(const cell_iterator &cell, std::vector<cell_iterator> &out) const;

    private:
      const Spaces::ApproximationSpace<dim> &space;
    };

    /**
     * Sets @p projection to the B-bar projection over the patch of @p cell:
     * @p fill(c, data, tests) gives the shape data of each patch cell c at
     * the assembly's points and the test gradients there (VCI-corrected in
     * assembly). The patch's centre and size are the parent's.
     */
    template <int dim>
    void
    project_over_patch(
      const DilatationPatches<dim>                         &patches,
      const typename DilatationPatches<dim>::cell_iterator &cell,
      const std::function<
        void(const typename DilatationPatches<dim>::cell_iterator &,
             Spaces::CellShapeData<dim> &,
             std::vector<dealii::Tensor<1, dim>> &)> &fill,
      PatchShapeData<dim>                            &patch,
      DilatationProjection<dim>                      &projection);
  } // namespace Physics
} // namespace meshblend

#endif
