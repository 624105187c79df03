#ifndef meshblend_spaces_hybrid_space_h
#define meshblend_spaces_hybrid_space_h

#include <deal.II/base/config.h>

#include <deal.II/dofs/dof_handler.h>

#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/mapping_q.h>

#include <meshblend/meshfree/neighbour_search.h>
#include <meshblend/meshfree/shape_function_evaluator.h>
#include <meshblend/spaces/approximation_space.h>
#include <meshblend/spaces/cached_fe_values.h>
#include <meshblend/spaces/coupling.h>
#include <meshblend/spaces/efg_space.h>
#include <meshblend/spaces/meshfree_scratch.h>
#include <meshblend/spaces/particle_settings.h>

#include <limits>
#include <memory>
#include <set>
#include <utility>

namespace meshblend
{
  namespace Spaces
  {
    /// How the hybrid space is built: the particles (their degree is also
    /// the FE_Q degree of the band unless fe_degree says otherwise), and
    /// the band.
    struct HybridSettings : ParticleSettings
    {
      /// Layers of FE cells along the essential boundary (at least 1).
      unsigned int n_fe_layers = 1;
      /// Width of a band of fixed physical size: the cells whose centre is
      /// closer than this to the essential boundary are FE cells too, on
      /// every level. 0: the layers alone decide.
      double fe_band_width = 0;
      /// Material interfaces (faces between cells of different material id)
      /// seed the band as essential boundary faces do, with the same layer
      /// and width rules, so that FE functions carry the kink of u there.
      bool fe_band_at_interfaces = false;
      /// Blended (particles outside the band) or bridging-scale enrichment
      /// (particles everywhere, FE interpolant subtracted; coupling.h).
      Coupling coupling = Coupling::blended;
      /// FE_Q degree of the band and degree of the mapping (curved
      /// boundaries); at least the particles' degree, whose polynomials the
      /// space reproduces. 0: the particles' degree.
      unsigned int fe_degree = 0;
    };

    template <int dim>
    struct DistributedParticles;

    /**
     * The blended FE-meshfree space (Huerta & Fernandez-Mendez 2000, DESIGN
     * §2): FE_Q(p) on the cells within n_fe_layers of the essential boundary,
     * particles at every other vertex, and particle shape functions
     * corrected by the FE part so that together they reproduce polynomials
     * of degree p. Global numbering [FE nodes | particles].
     *
     * The FE nodes are the DoFs of FE_Q(p) on the whole mesh whose support
     * point lies on the closure of an FE cell; they are numbered compactly.
     * On a transition cell only those nodes' N_i are kept. Dirichlet data
     * on the essential boundary are imposed exactly through constraints.
     *
     * With particle_refinement r the particles are the vertices of the mesh
     * refined r more times that are not FE nodes. For degree 2 and r = 1
     * these are the Q2 nodes outside the band, as dense as the band's FE
     * nodes: the transition cells then need no particle functions steeper
     * than the FE functions they complement, and their error falls from
     * most of the total to a fraction of the band's (README, "Rates").
     *
     * With Coupling::bridging (Wagner & Liu 2001) the zones stay as they
     * are, but particles sit at every vertex, also inside the band, and
     * every particle function on a cell with FE nodes is
     * Phi_J - sum_I N_I Phi_J(x_I) over the cell's kept nodes I. The sum
     * runs over the same nodes on both sides of a face (a node of a face
     * between a transition and a meshfree cell would make that cell a
     * transition cell), so u_h stays continuous; the enrichment vanishes
     * at every FE node; and with d_J = p(x_J), u_I = p(x_I) the space
     * reproduces every polynomial p of the degree on every cell. On an FE
     * cell the combination sum_J p(x_J) (Phi_J - I_h Phi_J) = p - I_h p
     * vanishes, so without any meshfree cell the basis would be linearly
     * dependent; the constructor refuses that case.
     */
    template <int dim>
    class HybridSpace : public ApproximationSpace<dim>
    {
    public:
      using typename ApproximationSpace<dim>::cell_iterator;

      HybridSpace(const dealii::Triangulation<dim>           &triangulation,
                  const std::set<dealii::types::boundary_id> &essential_ids,
                  const HybridSettings                       &settings);

      std::string
      name() const override;
      dealii::types::global_dof_index
      n_dofs() const override
      {
        return n_fe_nodes + (distributed ? n_particles : cloud.size());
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
      /// One rule serves all zones: that of the meshfree cells.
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
      /// Every particle function at the points its support covers (the
      /// hybrid: FE functions at every point; the bridging coupling's
      /// enrichment, nonzero wherever its FE interpolant is, everywhere).
      void
      point_supports(const cell_iterator                          &cell,
                     const std::vector<dealii::Point<dim>>        &points,
                     std::vector<dealii::types::global_dof_index> &dofs,
                     std::vector<std::uint64_t> &bits) const override;
      void
      reinit(const cell_iterator           &cell,
             const dealii::Quadrature<dim> &quadrature,
             CellShapeData<dim>            &data) const override;
      /// Particle values alone on meshfree cells of the blended coupling,
      /// reinit() elsewhere.
      void
      reinit_values(const cell_iterator           &cell,
                    const dealii::Quadrature<dim> &quadrature,
                    CellShapeData<dim>            &data) const override;
      /// Only on meshfree cells of the blended coupling, where the
      /// functions are plain particle functions; refused elsewhere (the
      /// ramp's and the enrichment's second derivatives are not built).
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
        return true;
      }
      void
      make_dirichlet_constraints(
        const std::set<dealii::types::boundary_id> &ids,
        const dealii::Function<dim>                &g,
        dealii::AffineConstraints<double>          &constraints) const override;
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

      Zone
      zone(const cell_iterator &cell) const override
      {
        return zones[cell->active_cell_index()];
      }
      /// Number of cells per zone, indexed by Zone (on a distributed mesh:
      /// over all ranks, so every rank must call it).
      std::array<unsigned int, 3>
      zone_counts() const;
      dealii::types::global_dof_index
      n_fe_dofs() const override
      {
        return n_fe_nodes;
      }
      /**
       * The particles this rank holds: on a distributed mesh its own ones
       * and then its ghost particles (as for EFG), whose DoFs
       * global_dof_index() gives.
       */
      const Meshfree::ParticleCloud<dim> *
      particle_cloud() const override
      {
        return &cloud;
      }
      dealii::types::global_dof_index
      global_dof_index(const unsigned int particle) const override
      {
        return distributed ? particle_dofs[particle] : n_fe_nodes + particle;
      }
      dealii::types::global_dof_index
      global_particle_index(const unsigned int particle) const override
      {
        return distributed ? particle_index[particle] : particle;
      }
      bool
      is_fe_dof(dealii::types::global_dof_index i) const override;
      unsigned int
      n_locally_owned_particles() const override
      {
        return distributed ? n_own_particles : cloud.size();
      }
      /// On a distributed mesh: this rank's block of the numbering, its
      /// FE nodes and then its own particles (see number_in_rank_blocks()).
      dealii::IndexSet
      locally_owned_dofs() const override
      {
        return owned;
      }
      const Meshfree::ParticleCloud<dim> &
      particles() const
      {
        return cloud;
      }
      /// Where global DoF @p i sits: the support point of an FE node or the
      /// position of a particle (for reproduction checks and output; not
      /// on a distributed mesh, where no rank knows every DoF).
      dealii::Point<dim>
      dof_position(dealii::types::global_dof_index i) const
      {
        return i < n_fe_nodes ? fe_node_positions[i]
                              : cloud.position(i - n_fe_nodes);
      }

    private:
      /// Refuses settings the hybrid cannot be built with; the default
      /// dilation of the degree where none is given.
      void
      check_settings(const dealii::Triangulation<dim> &triangulation);
      /// The zone of every cell (FE layers and band, transition, meshfree);
      /// returns which vertices belong to FE cells.
      std::vector<bool>
      mark_zones(const dealii::Triangulation<dim> &triangulation);
      /// On a distributed mesh: every ghost cell gets the zone its owner
      /// gave it (a rank's own cells see all their neighbours; its ghost
      /// cells do not).
      void
      exchange_zones(const dealii::Triangulation<dim> &triangulation);
      /// Whether the particle functions live on @p cell (all cells for
      /// the bridging coupling, non-FE cells for the blended one).
      bool
      has_particles(const cell_iterator &cell) const
      {
        return settings.coupling == Coupling::bridging ||
               zone(cell) != Zone::fe;
      }
      /// The FE nodes: the DoFs of FE cells, numbered compactly in cell order.
      void
      number_fe_nodes();
      /// On a distributed mesh: each rank numbers the FE nodes among its
      /// own FE DoFs after those of the ranks before it, and learns the
      /// numbers of its ghost FE nodes from their owners.
      void
      number_fe_nodes_across_ranks();
      /// Particles at every vertex (of the mesh or of a refined copy) that
      /// is not an FE node.
      /// Settings::interior_dilation: shrinks the supports that reach no
      /// transition cell.
      void
      grade_dilation(const dealii::Triangulation<dim> &triangulation);
      void
      place_particles(const dealii::Triangulation<dim> &triangulation,
                      const std::vector<bool>          &in_band);
      /// On a distributed mesh: own and ghost vertex particles
      /// (distributed_vertex_particles()), and the DoFs this rank owns.
      void
      place_distributed_particles(
        const dealii::Triangulation<dim> &triangulation,
        const std::vector<bool>          &in_band);
      /// The index of FE DoF @p dof (deal.II's numbering) among the FE DoFs
      /// this rank knows: @p dof itself but on a distributed mesh.
      std::size_t
      known_fe_index(const dealii::types::global_dof_index dof) const
      {
        return distributed ? relevant_fe.index_within_set(dof) : dof;
      }

      /// The DoFHandler's view of a triangulation cell.
      typename dealii::DoFHandler<dim>::active_cell_iterator
      to_dof_cell(const cell_iterator &cell) const;
      /// The particle functions alone (a meshfree cell of the blended
      /// coupling) at the points of @p quadrature, as @p flags asks.
      void
      reinit_particle_cell(const cell_iterator           &cell,
                           const dealii::Quadrature<dim> &quadrature,
                           unsigned int                   flags,
                           CellShapeData<dim>            &data) const;
      /// FE part and particle part of @p cell at the points of @p fe_values.
      void
      fill(const cell_iterator             &cell,
           const dealii::FEValuesBase<dim> &fe_values,
           bool                             with_normals,
           MeshfreeScratch<dim>            &thread,
           CellShapeData<dim>              &data) const;
      /// The particles' functions of @p cell at the points of @p values
      /// (blended: corrected by the FE part; bridging: their FE interpolant
      /// subtracted), into the evaluator of @p thread; their indices into
      /// @p ids.
      void
      evaluate_particles(
        const cell_iterator                                &cell,
        const dealii::FEValuesBase<dim>                    &values,
        const std::vector<unsigned int>                    &local,
        const std::vector<dealii::types::global_dof_index> &full,
        const std::vector<dealii::Point<dim>>              &points,
        MeshfreeScratch<dim>                               &thread,
        std::vector<unsigned int>                          &ids) const;
      /**
       * Renumbers the DoFs of a distributed mesh in rank blocks: each
       * rank's FE nodes and then its own particles, after the blocks of
       * the ranks before it. Every rank's rows are then one range, which
       * Trilinos stores as a linear map: with two ranges per rank each of
       * its maps kept a hash table of the particles' rows (the vector of
       * the right-hand side cost 40 MiB at 5e5 rows a rank).
       */
      void
      number_in_rank_blocks();
      /// Keeps the distributed particles and numbers the DoFs.
      void
      take_particles(DistributedParticles<dim> &&particles);
      /// The compact FE indices of @p cell's kept local DoFs (the FE
      /// nodes), their local numbers, and their known_fe_index().
      void
      kept_fe_dofs(const cell_iterator                          &cell,
                   std::vector<dealii::types::global_dof_index> &compact,
                   std::vector<unsigned int>                    &local,
                   std::vector<dealii::types::global_dof_index> &full) const;

      HybridSettings                       settings;
      std::set<dealii::types::boundary_id> essential_ids;
      dealii::FE_Q<dim>                    fe;
      dealii::MappingQ<dim>                mapping_q;
      dealii::DoFHandler<dim>              dof_handler;
      std::vector<Zone>                    zones;
      /// On a distributed mesh: FE DoFs of the rank's own and ghost cells.
      bool             distributed = false;
      dealii::IndexSet relevant_fe;
      /// Known FE DoF (known_fe_index()) -> compact FE-node index (invalid
      /// for non-FE-nodes).
      std::vector<dealii::types::global_dof_index> compact_index;
      /// All FE nodes, over all ranks.
      dealii::types::global_dof_index n_fe_nodes = 0;
      /// Real-space support points of the known FE DoFs, and (serial only)
      /// of the FE nodes by compact index.
      std::vector<dealii::Point<dim>> support_points;
      std::vector<dealii::Point<dim>> fe_node_positions;
      /// Whether a known FE DoF lies on the essential boundary.
      std::vector<bool> on_essential_boundary;
      /// Distributed mesh: the global index of each particle of the cloud,
      /// how many of them are this rank's, all particles, this rank's DoFs.
      std::vector<dealii::types::global_dof_index> particle_index;
      unsigned int                                 n_own_particles = 0;
      dealii::types::global_dof_index              n_particles     = 0;
      /// Distributed mesh: the DoF of each particle of the cloud.
      std::vector<dealii::types::global_dof_index> particle_dofs;
      /// Distributed mesh: this rank's FE nodes, [first, last), in the
      /// numbering of the FE nodes alone.
      std::pair<dealii::types::global_dof_index,
                dealii::types::global_dof_index>
        own_fe_nodes;
      /// Distributed mesh: the first DoF of every rank's block, and how
      /// many FE nodes open it.
      std::vector<dealii::types::global_dof_index>    block_first, block_fe;
      dealii::IndexSet                                owned;
      Meshfree::ParticleCloud<dim>                    cloud;
      Meshfree::Kernel<dim>                           kernel;
      std::unique_ptr<Meshfree::NeighbourSearch<dim>> search;
      /// Copied into every thread's scratch.
      std::unique_ptr<Meshfree::ShapeFunctionEvaluator<dim>> evaluator;
      Base::PerThread<MeshfreeScratch<dim>>                  scratch;
    };
  } // namespace Spaces
} // namespace meshblend

#endif
