#ifndef meshblend_spaces_approximation_space_h
#define meshblend_spaces_approximation_space_h

#include <deal.II/base/config.h>

#include <deal.II/base/function.h>
#include <deal.II/base/index_set.h>
#include <deal.II/base/point.h>
#include <deal.II/base/quadrature.h>

#include <deal.II/lac/affine_constraints.h>

#include <deal.II/grid/tria.h>

#include <deal.II/fe/mapping.h>

#include <meshblend/meshfree/particle_cloud.h>
#include <meshblend/spaces/cell_shape_data.h>

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace meshblend
{
  namespace Spaces
  {
    /**
     * A method is a space (DESIGN §0): FEM, EFG and the hybrid differ only
     * in which shape functions live on a background cell. Everything
     * downstream (weak forms, boundary terms, assembly, solvers, errors)
     * works through this interface.
     */
    /// The zone of a background cell in the blended space (DESIGN §1).
    enum class Zone : unsigned char
    {
      fe,
      transition,
      meshfree
    };

    std::string
    to_string(Zone zone);

    template <int dim>
    class ApproximationSpace
    {
    public:
      using cell_iterator =
        typename dealii::Triangulation<dim>::active_cell_iterator;

      virtual ~ApproximationSpace() = default;

      /// A short name for tables ("fem-q2", "efg-mls-1", ...).
      virtual std::string
      name() const = 0;
      virtual dealii::types::global_dof_index
      n_dofs() const = 0;
      /// The polynomial degree the space reproduces.
      virtual unsigned int
      degree() const = 0;
      virtual const dealii::Mapping<dim> &
      mapping() const = 0;
      /// Gauss points per direction that integrate this space's weak forms
      /// on its background cells well enough to keep its convergence rates.
      virtual unsigned int
      default_quadrature_points() const = 0;

      /// The global indices of the shape functions that live on @p cell,
      /// in the order reinit() uses (for the sparsity pattern).
      virtual void
      get_dof_indices(
        const cell_iterator                          &cell,
        std::vector<dealii::types::global_dof_index> &dofs) const = 0;

      /**
       * Which of the functions of get_dof_indices(@p cell), in that order,
       * can be nonzero at each of @p points (real coordinates): bit q % 64
       * of word i * words + q / 64 of @p bits for function i and point q,
       * words = (points.size() + 63) / 64. The sparsity pattern takes a
       * pair of a cell's functions only where they share a point: the
       * supports of two particles can both meet a cell and still share
       * none of its quadrature points, and the entry would be a stored
       * zero (36 % of all entries of the 2D degree-1 hybrid's matrix).
       * The answer may mark more than is nonzero, never less. The default
       * marks every function at every point (FE functions, and any space
       * that cannot tell), which couples every pair of the cell.
       */
      virtual void
      point_supports(const cell_iterator                          &cell,
                     const std::vector<dealii::Point<dim>>        &points,
                     std::vector<dealii::types::global_dof_index> &dofs,
                     std::vector<std::uint64_t>                   &bits) const;

      /// Shape data of @p cell at the mapped points of @p quadrature.
      virtual void
      reinit(const cell_iterator           &cell,
             const dealii::Quadrature<dim> &quadrature,
             CellShapeData<dim>            &data) const = 0;
      /**
       * As reinit(), where only the values are used (SCNI takes the values
       * on the boundaries of its smoothing domains and makes the gradients
       * by the divergence theorem): a meshfree space skips its gradients,
       * which cost more than the values, and may leave them zero. The
       * default is reinit().
       */
      virtual void
      reinit_values(const cell_iterator           &cell,
                    const dealii::Quadrature<dim> &quadrature,
                    CellShapeData<dim>            &data) const;
      /**
       * As reinit(), with the second derivatives of the shape functions too:
       * for terms built from the strong residual of an equation (the
       * least-squares stabilisation of nodal integration). The default
       * refuses: a space gives them only where its functions have them.
       */
      virtual void
      reinit_with_hessians(const cell_iterator           &cell,
                           const dealii::Quadrature<dim> &quadrature,
                           CellShapeData<dim>            &data) const;
      /// Shape data on face @p face of @p cell (with normals).
      virtual void
      reinit_face(const cell_iterator               &cell,
                  unsigned int                       face,
                  const dealii::Quadrature<dim - 1> &quadrature,
                  CellShapeData<dim>                &data) const = 0;

      /**
       * Whether Dirichlet data can be imposed exactly on DoFs (FE nodes on
       * the boundary). Spaces without it need penalty or Nitsche terms.
       */
      virtual bool
      has_boundary_dofs() const = 0;
      /// Adds u = g on the boundary parts @p ids to @p constraints.
      virtual void
      make_dirichlet_constraints(
        const std::set<dealii::types::boundary_id> &ids,
        const dealii::Function<dim>                &g,
        dealii::AffineConstraints<double>          &constraints) const;

      /**
       * Where each DoF sits, by global index: an FE node's support point or
       * a particle's position. On several ranks a DoF belongs to the rank
       * of the cell it sits in (LinearAlgebra::DofDistribution).
       */
      virtual std::vector<dealii::Point<dim>>
      dof_positions() const = 0;

      /**
       * Where the DoFs of @p dofs sit, in the set's order. Each must be one
       * this rank knows: on a distributed mesh one of its own DoFs or of
       * its cells' (there dof_positions() has no answer), any DoF
       * elsewhere. The default picks them from dof_positions().
       */
      virtual std::vector<dealii::Point<dim>>
      positions_of(const dealii::IndexSet &dofs) const;

      /**
       * On a parallel::distributed mesh, where no rank sees every cell: the
       * DoFs this rank owns, as the space numbers them across the ranks
       * (deal.II's DoFHandler does for FE). An empty set (of size 0)
       * everywhere else: there every rank knows where every DoF sits, and
       * LinearAlgebra::DofDistribution gives each to the rank of its cell.
       */
      virtual dealii::IndexSet
      locally_owned_dofs() const
      {
        return {};
      }

      /// How many DoFs are FE DoFs; they are numbered first, the particles'
      /// DoFs follow (n_dofs() for FE, 0 for a pure meshfree space), unless
      /// the space numbers its DoFs in rank blocks on a distributed mesh
      /// (see is_fe_dof()).
      virtual dealii::types::global_dof_index
      n_fe_dofs() const = 0;

      /// Whether DoF @p i is an FE DoF rather than a particle's; on a
      /// distributed mesh for the DoFs this rank knows.
      virtual bool
      is_fe_dof(const dealii::types::global_dof_index i) const
      {
        return i < n_fe_dofs();
      }

      /// The particles whose functions the space holds, in DoF order after
      /// the FE DoFs; null for a space without particles.
      virtual const Meshfree::ParticleCloud<dim> *
      particle_cloud() const
      {
        return nullptr;
      }

      /// The DoF of particle @p particle of particle_cloud(): n_fe_dofs()
      /// + @p particle, unless the space numbers its particles across the
      /// ranks of a distributed mesh.
      virtual dealii::types::global_dof_index
      global_dof_index(const unsigned int particle) const
      {
        return n_fe_dofs() + particle;
      }

      /// The number of particle @p particle of particle_cloud() among all
      /// particles of all ranks (0 to n_dofs() - n_fe_dofs()): the same
      /// on every rank that holds it.
      virtual dealii::types::global_dof_index
      global_particle_index(const unsigned int particle) const
      {
        return global_dof_index(particle) - n_fe_dofs();
      }

      /// How many particles of particle_cloud(), from its first, are this
      /// rank's own: all of them but on a distributed mesh, where the
      /// ghost particles follow.
      virtual unsigned int
      n_locally_owned_particles() const
      {
        return particle_cloud() ? particle_cloud()->size() : 0;
      }

      /// Wall time of the space's own phases so far (for meshfree spaces:
      /// "search" and "shape functions"); empty for FE.
      virtual std::map<std::string, double>
      phase_seconds() const
      {
        return {};
      }

      /// The fewest particles that covered a point where a moment matrix
      /// was needed (0 for FE, or when none was).
      virtual unsigned int
      min_covering_particles() const
      {
        return 0;
      }

      /// The zone of @p cell: FE cells hold FE functions only, meshfree
      /// cells particle functions only, transition cells both. A space
      /// without an FE band is meshfree on every cell.
      virtual Zone
      zone(const cell_iterator &) const
      {
        return Zone::meshfree;
      }

      /// The largest moment-matrix condition number met (0 for FE).
      virtual double
      max_condition_number() const
      {
        return 0;
      }
    };



    /**
     * The positions of a set of DoFs, in the set's order, gathered from
     * the (DoF, point) pairs a space knows: how positions_of() answers on a
     * distributed mesh, where a rank knows only its own cells' DoFs and no
     * array by global index exists.
     */
    template <int dim>
    class DofPositions
    {
    public:
      explicit DofPositions(const dealii::IndexSet &dofs);

      /// Records @p x for @p dof if the set holds it; skips any other DoF.
      void
      put(dealii::types::global_dof_index dof, const dealii::Point<dim> &x);

      /// The positions; every DoF of the set must have been put.
      std::vector<dealii::Point<dim>>
      take();

    private:
      const dealii::IndexSet         &dofs;
      std::vector<dealii::Point<dim>> points;
      std::vector<bool>               found;
    };
  } // namespace Spaces
} // namespace meshblend

#endif
