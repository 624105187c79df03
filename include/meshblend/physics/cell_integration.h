#ifndef meshblend_physics_cell_integration_h
#define meshblend_physics_cell_integration_h

#include <deal.II/base/config.h>

#include <deal.II/base/point.h>
#include <deal.II/base/quadrature.h>
#include <deal.II/base/thread_local_storage.h>

#include <deal.II/grid/tria.h>

#include <meshblend/spaces/approximation_space.h>
#include <meshblend/spaces/cell_shape_data.h>
#include <meshblend/spaces/kept_shape_data.h>

#include <string>
#include <utility>
#include <vector>

namespace meshblend
{
  namespace Physics
  {
    /**
     * How the meshfree part of a Galerkin form is integrated (seed §4.3 and
     * §6). FE cells always keep Gauss points.
     */
    enum class IntegrationScheme
    {
      /// Gauss points on the background cells.
      gauss,
      /// Direct nodal integration: the particles are the points, weighted by
      /// their nodal volumes. The fastest, and unstable: the gradients at
      /// the particles do not see the node-to-node (checkerboard) modes.
      nodal,
      /// The particles with half their nodal volumes, plus stress points
      /// between them (the centres of the background cells' faces; in 1D
      /// the cell centres) carrying the other half (Randles et al.).
      stress_points,
      /// Stabilized conforming nodal integration (Chen, Wu & You 2001):
      /// strains smoothed over representative domains by the divergence
      /// theorem, so that the linear patch test holds exactly without VCI.
      scni,
      /// Direct nodal integration plus the least-squares stabilisation of
      /// Beissel & Belytschko (1996): at each particle, the square of the
      /// equation's strong residual, weighted by the factor times the
      /// particle's spacing squared. The residual needs second derivatives,
      /// which the checkerboard modes that nodal gradients miss do have.
      nodal_least_squares
    };

    /// The scheme with its parameter: what a scene's Method/Integration and
    /// Method/Least squares factor choose.
    struct IntegrationSettings
    {
      /// Implicit: a scheme alone takes the default parameters.
      IntegrationSettings(IntegrationScheme scheme = IntegrationScheme::gauss,
                          double            least_squares_factor = 0.1,
                          double            scni_stabilisation   = 1)
          : scheme(scheme)
          , least_squares_factor(least_squares_factor)
          , scni_stabilisation(scni_stabilisation)
      {}

      IntegrationScheme scheme;
      /**
       * The dimensionless factor alpha of the least-squares term
       * alpha h_I^2 / c V_I R(u)(x_I) R'(v)(x_I) (nodal + least squares
       * only), h_I = V_I^(1/dim) the particle's spacing and c the
       * equation's leading coefficient (conductivity; lambda + 2 mu).
       */
      double least_squares_factor;
      /**
       * The weight beta in [0, 1] of the sub-cell gradients' deviation from
       * their cell's mean (scni only): the smoothed gradient of sub-cell s
       * is g_s = g_c + sqrt(beta) (g_s^0 - g_c), with g_s^0 smoothed over
       * the sub-cell and g_c over the whole cell, so that
       * sum_s V_s g_s(u) g_s(v) = V_c g_c(u) g_c(v)
       *   + beta sum_s V_s (g_s^0 - g_c)(u) (g_s^0 - g_c)(v),
       * the stabilised SCNI of Puso, Chen, Zywicz & Elmer (2008) with the
       * cell as the representative domain. beta = 0 smooths over whole
       * cells (one gradient per cell: the hourglass modes of one-point
       * integration); beta = 1 is the sub-cell smoothing. Each g_s keeps
       * the divergence theorem on the cell, so the patch test holds for
       * every beta.
       */
      double scni_stabilisation;
    };

    std::string
    to_string(IntegrationScheme scheme);
    IntegrationScheme
    parse_integration_scheme(const std::string &name);
    /// "gauss|nodal|stress points|scni|nodal + least squares", for a
    /// ParameterHandler pattern.
    std::string
    integration_scheme_names();

    /**
     * The integration points of each background cell for one scheme, and
     * the shape data there: what the assembly loops of every equation ask
     * for instead of a Gauss rule.
     *
     * Nodal volumes come from the background mesh: each Gauss point of a
     * meshfree cell belongs to its nearest particle, so a particle's volume
     * is the measure of its Voronoi cell inside the meshfree zone (for
     * particles at the vertices of a uniform mesh: the dual cell). A
     * particle's point is used in one cell that contains it, the same on
     * any number of ranks (nodal_volumes.h).
     *
     * The representative domains of SCNI are the 2^dim sub-cells that split
     * each background cell at its midlines: for particles at mesh vertices
     * these are the pieces of the vertices' dual cells, and the sub-cells of
     * the cells around a vertex make up its dual cell. Smoothing on the
     * pieces keeps the integration constraint (the divergence theorem holds
     * on each piece, and so on their union) and keeps the couplings of a
     * cell among the cell's functions (two of them couple where both reach
     * a face midpoint of a common sub-cell: coupling_points()); for
     * general particle sets the same sub-cells are used. Each
     * sub-cell face is integrated with its midpoint, which is exact for the
     * linear fields the patch test reproduces. The value at a domain's
     * point (for sources and masses) is the boundary average. Transition
     * cells of the hybrid are smoothed like meshfree cells: their FE
     * functions are smoothed too, and the integration constraint holds for
     * every function. Direct nodal and stress-point integration use Gauss
     * points in transition cells (the FE ramp is not reproduced by the
     * particle points there).
     */
    template <int dim>
    class CellIntegration
    {
    public:
      using cell_iterator =
        typename dealii::Triangulation<dim>::active_cell_iterator;

      /// Sets the scheme up for @p space on @p triangulation; @p n_gauss
      /// Gauss points per direction on the cells that use Gauss points (and
      /// for the nodal volumes).
      void
      initialize(const dealii::Triangulation<dim>      &triangulation,
                 const Spaces::ApproximationSpace<dim> &space,
                 const IntegrationSettings             &settings,
                 unsigned int                           n_gauss);

      IntegrationScheme
      scheme() const
      {
        return integration_scheme;
      }

      /// alpha of the least-squares term; 0 unless nodal + least squares.
      double
      least_squares_factor() const
      {
        return integration_scheme == IntegrationScheme::nodal_least_squares
                 ? factor
                 : 0.;
      }

      /// The shape data of @p cell at this scheme's points (for SCNI with
      /// smoothed gradients); no points if the cell has none. With nodal +
      /// least squares the meshfree cells' data hold second derivatives
      /// too, and every point of such a cell is a particle (the points to
      /// stabilise); elsewhere data.hessians is empty.
      void
      reinit(const cell_iterator &cell, Spaces::CellShapeData<dim> &data) const;

      /**
       * From now on keep the shape data that reinit() computes, up to
       * @p bytes in all, and hand them back when the same cell is asked for
       * again: VCI's pass and the assembly after it ask for the same
       * points, so the assembly need not evaluate the shape functions a
       * second time. 0 keeps nothing.
       */
      void
      keep_shape_data(std::size_t bytes) const;

      /// Frees what keep_shape_data() kept and stops keeping.
      void
      release_shape_data() const;

      /// The bytes kept now.
      std::size_t
      kept_bytes() const
      {
        return kept.bytes();
      }

      /// The rule on the boundary faces of @p cell: for SCNI the midpoints
      /// of the sub-cell faces (the points of the smoothing, so that
      /// boundary terms and smoothed gradients meet the same integration
      /// constraint), else Gauss.
      const dealii::Quadrature<dim - 1> &
      face_quadrature(const cell_iterator &cell) const;

      /**
       * What the sparsity of a meshfree cell's local system follows
       * (PointCouplings): the reference points at which this scheme
       * evaluates the cell's functions, and in @p groups the points that
       * each entry of the local system sums over together. Two functions
       * couple where both can be nonzero at a point of a common group. An
       * empty @p groups stands for every point alone (Gauss points); for
       * SCNI a group is the face midpoints of one sub-cell (its smoothed
       * gradient and value are sums over them), or with the stabilisation,
       * which mixes a cell's sub-cells, every midpoint of the cell. Returns
       * null for the schemes whose points differ from cell to cell (nodal
       * and stress points): cell_points() gives those, each point alone.
       */
      const dealii::Quadrature<dim> *
      coupling_points(std::vector<std::vector<unsigned int>> &groups) const;

      /// Whether coupling_points() gives one rule for every cell.
      bool
      coupling_points_fixed() const
      {
        return integration_scheme == IntegrationScheme::gauss ||
               integration_scheme == IntegrationScheme::scni;
      }

      /// The reference points of @p cell for nodal integration and stress
      /// points: the points compute() evaluates there (Gauss points on FE
      /// cells, none on a meshfree cell that holds no particle point).
      void
      cell_points(const cell_iterator             &cell,
                  std::vector<dealii::Point<dim>> &points) const;

      /// The Gauss rule of the cells that use Gauss points (every FE cell).
      const dealii::Quadrature<dim> &
      gauss_rule() const
      {
        return gauss;
      }

      /// The nodal volume of each particle (empty unless nodal or stress
      /// points).
      const std::vector<double> &
      nodal_volumes() const
      {
        return volumes;
      }

    private:
      /// The shape data of @p cell at this scheme's points, computed.
      void
      compute(const cell_iterator        &cell,
              Spaces::CellShapeData<dim> &data) const;
      /// The nodal or stress-point rule of a non-FE @p cell (reference
      /// points, unit weights on the particle points); returns how many
      /// Gauss or stress points come first.
      unsigned int
      nodal_rule(const cell_iterator             &cell,
                 std::vector<dealii::Point<dim>> &points,
                 std::vector<double>             &weights) const;
      /// Fills @p data with the smoothed shape data of @p cell.
      void
      reinit_smoothed(const cell_iterator        &cell,
                      Spaces::CellShapeData<dim> &data) const;
      /// Mixes the sub-cell gradients of @p data with their cell's mean
      /// (IntegrationSettings::scni_stabilisation below 1).
      void
      stabilise(Spaces::CellShapeData<dim> &data) const;
      void
      setup_subcells();
      void
      compute_nodal_points(const dealii::Triangulation<dim> &triangulation);

      const Spaces::ApproximationSpace<dim> *space   = nullptr;
      IntegrationScheme           integration_scheme = IntegrationScheme::gauss;
      double                      factor             = 0;
      double                      beta               = 1;
      dealii::Quadrature<dim>     gauss;
      dealii::Quadrature<dim - 1> gauss_faces, smoothing_faces;
      std::vector<double>         volumes;
      /// Per active cell: the particle points in it (reference coordinates)
      /// with the volumes they carry.
      std::vector<std::vector<std::pair<dealii::Point<dim>, double>>>
        nodal_points;
      /// Stress points of a cell (reference), each with half the reference
      /// volume share.
      dealii::Quadrature<dim> stress_points;

      /// A face of a sub-cell: its midpoint (an index into
      /// smoothing_points) and the corners of the face among the 3^dim
      /// points {0, 1/2, 1}^dim of the reference cell, in the order that
      /// makes the area vector point out of the sub-cell.
      struct SubcellFace
      {
        unsigned int              point;
        unsigned int              direction;
        std::vector<unsigned int> corners;
        double                    sign;
      };
      dealii::Quadrature<dim>               smoothing_points;
      std::vector<dealii::Point<dim>>       subcell_grid;
      std::vector<std::vector<SubcellFace>> subcell_faces;

      struct Scratch
      {
        Spaces::CellShapeData<dim>      at_points;
        std::vector<dealii::Point<dim>> grid;
      };
      mutable dealii::Threads::ThreadLocalStorage<Scratch> scratch;
      /// The active cells of the triangulation of initialize().
      unsigned int                       n_cells = 0;
      mutable Spaces::KeptShapeData<dim> kept;
    };
  } // namespace Physics
} // namespace meshblend

#endif
