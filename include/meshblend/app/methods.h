#ifndef meshblend_app_methods_h
#define meshblend_app_methods_h

#include <meshblend/boundary/dirichlet_method.h>
#include <meshblend/linear_algebra/partition_by_cost.h>
#include <meshblend/meshfree/shape_function_evaluator.h>
#include <meshblend/physics/cell_integration.h>
#include <meshblend/spaces/coupling.h>

#include <string>
#include <vector>

namespace meshblend
{
  namespace App
  {
    /// Which approximation space a method builds.
    enum class SpaceKind
    {
      /// FE_Q(p) on every cell (Spaces::FESpace).
      fe,
      /// Particles everywhere (Spaces::EFGSpace).
      efg,
      /// An FE band at the essential boundary, particles inside
      /// (Spaces::HybridSpace); the pure meshfree space without one.
      hybrid,
      /// The 1D strong-form string (Physics::CollocationWave1D), no space.
      collocation
    };

    /**
     * One row of the method table: everything that a name in
     * Method/Compare means. The table (methods.cc) is the only place that
     * interprets method names; adding a variant of an existing space is
     * adding a row.
     */
    struct MethodDescription
    {
      /// The name a scene writes in Method/Compare.
      std::string name;
      SpaceKind   space;
      /// The particles' correction (meshfree spaces only).
      Meshfree::Correction correction;
      /// How the essential boundary is imposed.
      Boundary::DirichletMethod dirichlet;
      /// Conservative smoothing of the wave equation's states.
      bool smoothed;
      /// The method without smoothing (for the smoothing expectations);
      /// empty for unsmoothed methods.
      std::string twin;
      /// The Problem/Equation values that accept the method ("steady":
      /// every steady equation of the equation table, equations.h).
      std::vector<std::string> equations;
      /// The degrees it runs with.
      unsigned int min_degree, max_degree;
      /// Appended to the space's name in tables and file names.
      std::string label_suffix;
      /// One sentence for the Method/Compare documentation.
      std::string description;
      /// How a hybrid joins band and particles (hybrid spaces only).
      Spaces::Coupling coupling = Spaces::Coupling::blended;

      /// Whether Problem/Equation = @p equation accepts the method.
      bool
      accepts(const std::string &equation) const;
      /// Whether the method builds particles.
      bool
      is_meshfree() const
      {
        return space == SpaceKind::efg || space == SpaceKind::hybrid ||
               space == SpaceKind::collocation;
      }
      /**
       * Whether the method runs on a parallel::distributed mesh: FE spaces
       * (deal.II's DoFHandler numbers their DoFs across the ranks), EFG
       * with every boundary method (its multipliers numbered by the ranks
       * of their faces' cells) and both hybrids (vertex particles owned by
       * the rank of their cells, ghost particles from the others; the
       * hybrid's FE nodes numbered by the DoFHandler's owners); collocation
       * still needs every cell on every rank. The equation does not
       * matter: the wave equation runs on it too.
       */
      bool
      runs_on_distributed_mesh() const
      {
        return space == SpaceKind::fe || space == SpaceKind::hybrid ||
               space == SpaceKind::efg;
      }
    };

    /// Every method, in the order the documentation lists them.
    const std::vector<MethodDescription> &
    method_table();

    /// The row named @p name; throws naming the known methods otherwise.
    const MethodDescription &
    find_method(const std::string &name);

    /// The names accepted in Method/Compare, each with its degrees
    /// ("fem|fem:1|...|hybrid:2"), for the entry's pattern.
    std::string
    method_names();

    /// The documentation of Method/Compare, a sentence per method.
    std::string
    methods_documentation();

    /// Throws, naming the entry and what to change, unless every method of
    /// @p names (with its degree) runs for @p equation in @p dimension with
    /// VCI as given.
    void
    check_methods(
      const std::vector<std::pair<std::string, unsigned int>> &names,
      const std::string                                       &equation,
      const unsigned int                                       dimension,
      const bool                                               vci);

    /// What of a scene decides whether its methods can run on a
    /// parallel::distributed mesh.
    struct DistributedConditions
    {
      std::string  equation;
      unsigned int dimension = 2;
      /// Particles/File is set (EFG's particles come from it, in place of
      /// the vertices; the hybrid's do not, unless it has no essential
      /// boundary and is built as EFG, for which the rule below is stricter
      /// than it needs to be).
      bool particle_file = false;
      /// A perturbation drawn in sequence: its draws follow the serial order
      /// of all particles, which no rank of a distributed mesh knows.
      bool vertex_particles_need_shared_mesh = false;
    };

    /// Why @p method needs the shared mesh in @p scene (a sentence naming
    /// the entry), or an empty text where it runs on a distributed one.
    std::string
    why_shared_mesh(const MethodDescription     &method,
                    const DistributedConditions &scene);

    /**
     * The mesh @p method runs on under Mesh/Parallel mesh = @p setting
     * (auto, shared or distributed): distributed for auto and distributed
     * wherever why_shared_mesh() has no reason against it, shared
     * elsewhere. On one rank either is the serial mesh.
     */
    LinearAlgebra::ParallelMesh
    parallel_mesh(const std::string           &setting,
                  const MethodDescription     &method,
                  const DistributedConditions &scene);

    /// Throws, naming the entry and what to change, if Mesh/Parallel mesh
    /// = @p setting asks for a distributed mesh that a method of @p names
    /// cannot run on in @p scene.
    void
    check_parallel_mesh(
      const std::string                                       &setting,
      const std::vector<std::pair<std::string, unsigned int>> &names,
      const DistributedConditions                             &scene);

    /// Whether FEM @p fem (name, degree) holds the same boundary DoFs as
    /// the hybrid @p hybrid: the band's FE degree (@p fe_band_degree, 0 for
    /// the hybrid's own degree) decides (Expectations/Hybrid boundary
    /// equals FEM).
    bool
    holds_the_same_boundary_dofs(
      const std::pair<std::string, unsigned int> &fem,
      const std::pair<std::string, unsigned int> &hybrid,
      unsigned int                                fe_band_degree);

    /// Throws unless Method/FE band degree @p fe_band_degree (0: each
    /// method's own) suits every hybrid of @p names: at least its degree,
    /// at most 2. Checked before any work, as the space checks it again.
    void
    check_band_degree(
      const std::vector<std::pair<std::string, unsigned int>> &names,
      unsigned int                                             fe_band_degree);

    /// Throws unless every method of @p names can be integrated by
    /// @p scheme: the schemes other than Gauss points reproduce linear
    /// fields only, and build nodal volumes for the blended spaces only.
    void
    check_integration_degrees(
      Physics::IntegrationScheme                               scheme,
      const std::vector<std::pair<std::string, unsigned int>> &names);
  } // namespace App
} // namespace meshblend

#endif
