#ifndef meshblend_spaces_efg_space_h
#define meshblend_spaces_efg_space_h

#include <deal.II/base/config.h>

#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q.h>

#include <meshblend/meshfree/neighbour_search.h>
#include <meshblend/meshfree/shape_function_evaluator.h>
#include <meshblend/spaces/approximation_space.h>
#include <meshblend/spaces/cached_fe_values.h>
#include <meshblend/spaces/meshfree_scratch.h>
#include <meshblend/spaces/particle_settings.h>

#include <limits>
#include <memory>

namespace meshblend
{
  namespace Spaces
  {
    /// Gauss points per direction that meshfree cells of a degree-@p k
    /// basis need (see EFGSpace::default_quadrature_points()).
    inline unsigned int
    meshfree_quadrature_points(const unsigned int k)
    {
      return k <= 1 ? 4 : 12;
    }

    /// How the EFG space is built: the particles, and besides them
    /// the background mapping and an optional particle file.
    struct EFGSettings : ParticleSettings
    {
      /// Degree of the background-cell mapping (curved boundaries).
      unsigned int mapping_degree = 1;
      /// A text file of particle positions (dim numbers a line, '#'
      /// comments) used instead of the mesh vertices.
      std::string particle_file;
    };

    /**
     * Pure element-free Galerkin: one particle at every vertex of the
     * triangulation (or of a refined copy, perturbed, or read from a file),
     * with support radius dilation * h_j (h_j: the largest edge-length scale of
     * the cells around the vertex), MLS or RK shape functions, integrated with
     * Gauss rules on the triangulation's cells. Dirichlet data need penalty or
     * Nitsche terms (no boundary DoFs).
     */
    template <int dim>
    class EFGSpace : public ApproximationSpace<dim>
    {
    public:
      using typename ApproximationSpace<dim>::cell_iterator;

      EFGSpace(const dealii::Triangulation<dim> &triangulation,
               const EFGSettings                &settings);

      std::string
      name() const override;
      dealii::types::global_dof_index
      n_dofs() const override
      {
        return distributed ? n_global : cloud.size();
      }
      unsigned int
      degree() const override
      {
        return settings.degree;
      }
      const dealii::Mapping<dim> &
      mapping() const override
      {
        return mapping_q;
      }
      /**
       * Per particle spacing (times 2^particle_refinement per cell): 4 for
       * degree 1, 12 for degree 2. The shape functions are rational and
       * their supports cut the cells (Dolbow & Belytschko 1999), and
       * degree 2 with fewer points loses its rates on the plate with a hole
       * (the scenes efg_nitsche_2_plate and plate_hybrid_q2_band pin them).
       */
      unsigned int
      default_quadrature_points() const override
      {
        return meshfree_quadrature_points(settings.degree) *
               (1u << settings.particle_refinement);
      }
      void
      get_dof_indices(
        const cell_iterator                          &cell,
        std::vector<dealii::types::global_dof_index> &dofs) const override;
      /// Every particle function at the points its support covers.
      void
      point_supports(const cell_iterator                          &cell,
                     const std::vector<dealii::Point<dim>>        &points,
                     std::vector<dealii::types::global_dof_index> &dofs,
                     std::vector<std::uint64_t> &bits) const override;
      void
      reinit(const cell_iterator           &cell,
             const dealii::Quadrature<dim> &quadrature,
             CellShapeData<dim>            &data) const override;
      void
      reinit_values(const cell_iterator           &cell,
                    const dealii::Quadrature<dim> &quadrature,
                    CellShapeData<dim>            &data) const override;
      void
      reinit_with_hessians(const cell_iterator           &cell,
                           const dealii::Quadrature<dim> &quadrature,
                           CellShapeData<dim>            &data) const override;
      void
      reinit_face(const cell_iterator               &cell,
                  unsigned int                       face,
                  const dealii::Quadrature<dim - 1> &quadrature,
                  CellShapeData<dim>                &data) const override;
      bool
      has_boundary_dofs() const override
      {
        return false;
      }
      double
      max_condition_number() const override
      {
        return Spaces::max_condition_number(scratch);
      }
      unsigned int
      min_covering_particles() const override
      {
        return Spaces::min_covering_particles(scratch);
      }
      std::vector<dealii::Point<dim>>
      dof_positions() const override;
      std::vector<dealii::Point<dim>>
      positions_of(const dealii::IndexSet &dofs) const override;
      std::map<std::string, double>
      phase_seconds() const override
      {
        return Spaces::phase_seconds(scratch);
      }
      const Meshfree::ParticleCloud<dim> &
      particles() const
      {
        return cloud;
      }
      dealii::types::global_dof_index
      n_fe_dofs() const override
      {
        return 0;
      }
      /// On a distributed mesh: the range of this rank's own particles.
      dealii::IndexSet
      locally_owned_dofs() const override
      {
        return owned;
      }
      /**
       * The particles this rank holds: on a distributed mesh its own ones
       * (locally_owned_dofs(), in that order) and then its ghost particles,
       * whose DoFs global_dof_index() gives.
       */
      const Meshfree::ParticleCloud<dim> *
      particle_cloud() const override
      {
        return &cloud;
      }
      dealii::types::global_dof_index
      global_dof_index(unsigned int particle) const override
      {
        return distributed ? global_index[particle] : particle;
      }
      unsigned int
      n_locally_owned_particles() const override
      {
        return distributed ? owned.n_elements() : cloud.size();
      }

      /// The dilation used when the settings leave it at 0.
      static double
      default_dilation(unsigned int degree);

    private:
      /// The DoFs of the particles @p ids (their global numbers on a
      /// distributed mesh).
      void
      particle_dofs(const std::vector<unsigned int>              &ids,
                    std::vector<dealii::types::global_dof_index> &dofs) const;
      /// This rank's own and ghost particles on a distributed @p mesh.
      void
      add_distributed_particles(const dealii::Triangulation<dim> &mesh);
      /// The particle indices of @p data's DoFs as global DoF indices.
      void
      to_global(CellShapeData<dim> &data) const;
      /// The particle functions of @p cell at the points of @p quadrature,
      /// as @p flags asks (values, gradients, second derivatives).
      void
      reinit_cell(const cell_iterator           &cell,
                  const dealii::Quadrature<dim> &quadrature,
                  unsigned int                   flags,
                  CellShapeData<dim>            &data) const;



      EFGSettings                  settings;
      dealii::MappingQ<dim>        mapping_q;
      dealii::FE_Q<dim>            geometry_fe;
      Meshfree::ParticleCloud<dim> cloud;
      /// On a distributed mesh (cloud: own particles, then ghosts).
      bool                                            distributed = false;
      std::vector<dealii::types::global_dof_index>    global_index;
      dealii::IndexSet                                owned;
      dealii::types::global_dof_index                 n_global = 0;
      Meshfree::Kernel<dim>                           kernel;
      std::unique_ptr<Meshfree::NeighbourSearch<dim>> search;
      /// Copied into every thread's scratch.
      std::unique_ptr<Meshfree::ShapeFunctionEvaluator<dim>> evaluator;
      Base::PerThread<MeshfreeScratch<dim>>                  scratch;
    };
  } // namespace Spaces
} // namespace meshblend

#endif
