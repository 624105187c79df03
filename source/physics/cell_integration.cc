#include <deal.II/base/exceptions.h>
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/grid_tools_cache.h>

#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>

#include <deal.II/numerics/rtree.h>

#include <meshblend/physics/cell_integration.h>
#include <meshblend/physics/nodal_volumes.h>

#include <array>
#include <cmath>
#include <map>

namespace meshblend
{
  namespace Physics
  {
    std::string
    to_string(const IntegrationScheme scheme)
    {
      switch (scheme)
        {
          case IntegrationScheme::gauss:
            return "gauss";
          case IntegrationScheme::nodal:
            return "nodal";
          case IntegrationScheme::stress_points:
            return "stress points";
          case IntegrationScheme::scni:
            return "scni";
          case IntegrationScheme::nodal_least_squares:
            return "nodal + least squares";
        }
      return "gauss";
    }



    IntegrationScheme
    parse_integration_scheme(const std::string &name)
    {
      for (const auto s : {IntegrationScheme::gauss,
                           IntegrationScheme::nodal,
                           IntegrationScheme::stress_points,
                           IntegrationScheme::scni,
                           IntegrationScheme::nodal_least_squares})
        if (to_string(s) == name)
          return s;
      AssertThrow(false,
                  dealii::ExcMessage("Unknown integration scheme '" + name +
                                     "': choose one of " +
                                     integration_scheme_names() + "."));
      return IntegrationScheme::gauss;
    }



    std::string
    integration_scheme_names()
    {
      return "gauss|nodal|stress points|scni|nodal + least squares";
    }



    namespace
    {
      /// Index of the point g/2 of the grid {0, 1/2, 1}^dim.
      template <int dim>
      unsigned int
      grid_index(const std::array<unsigned int, dim> &g)
      {
        unsigned int index = 0, stride = 1;
        for (unsigned int d = 0; d < dim; ++d, stride *= 3)
          index += g[d] * stride;
        return index;
      }



      /// The area vector of a sub-cell face with the real corners @p c
      /// (ordered as SubcellFace says), pointing to +e_direction.
      template <int dim>
      dealii::Tensor<1, dim>
      area_vector(const std::vector<const dealii::Point<dim> *> &c,
                  const unsigned int                             direction)
      {
        dealii::Tensor<1, dim> n;
        if constexpr (dim == 1)
          n[0] = 1;
        else if constexpr (dim == 2)
          {
            const auto t = *c[1] - *c[0];
            n[0]         = direction == 0 ? t[1] : -t[1];
            n[1]         = direction == 0 ? -t[0] : t[0];
          }
        else
          n = 0.5 * dealii::cross_product_3d(*c[3] - *c[0], *c[2] - *c[1]);
        return n;
      }
    } // namespace



    template <int dim>
    void
    CellIntegration<dim>::initialize(
      const dealii::Triangulation<dim>      &triangulation,
      const Spaces::ApproximationSpace<dim> &approximation_space,
      const IntegrationSettings             &settings,
      const unsigned int                     n_gauss)
    {
      const IntegrationScheme scheme = settings.scheme;
      n_cells                        = triangulation.n_active_cells();
      kept.clear();
      AssertThrow(settings.least_squares_factor >= 0,
                  dealii::ExcMessage(
                    "Method/Least squares factor must not be negative."));
      AssertThrow(scheme == IntegrationScheme::gauss ||
                    approximation_space.degree() == 1,
                  dealii::ExcMessage(
                    "Method/Integration = " + to_string(scheme) +
                    " reproduces linear fields only: use it with degree 1 "
                    "(the space '" +
                    approximation_space.name() + "' has degree " +
                    std::to_string(approximation_space.degree()) + ")."));
      space              = &approximation_space;
      integration_scheme = scheme;
      factor             = settings.least_squares_factor;
      beta               = settings.scni_stabilisation;
      AssertThrow(beta >= 0 && beta <= 1,
                  dealii::ExcMessage(
                    "Method/SCNI stabilisation must lie in [0, 1]."));
      gauss       = dealii::QGauss<dim>(n_gauss);
      gauss_faces = dealii::QGauss<dim - 1>(n_gauss);
      volumes.clear();
      nodal_points.clear();
      if (scheme == IntegrationScheme::nodal ||
          scheme == IntegrationScheme::nodal_least_squares ||
          scheme == IntegrationScheme::stress_points)
        {
          AssertThrow(space->particle_cloud() != nullptr,
                      dealii::ExcMessage(
                        "Method/Integration = " + to_string(scheme) +
                        " needs particles: choose a meshfree method or "
                        "gauss."));
          compute_nodal_points(triangulation);
        }
      if (scheme == IntegrationScheme::stress_points)
        {
          // The centres of the faces (in 1D the cell centre), carrying
          // half of each cell's volume.
          std::vector<dealii::Point<dim>> points;
          if (dim == 1)
            points.emplace_back(dealii::Point<dim>::unit_vector(0) * 0.5);
          else
            for (unsigned int d = 0; d < dim; ++d)
              for (const double side : {0., 1.})
                {
                  dealii::Point<dim> p;
                  for (unsigned int e = 0; e < dim; ++e)
                    p[e] = e == d ? side : 0.5;
                  points.push_back(p);
                }
          stress_points = dealii::Quadrature<dim>(
            points, std::vector<double>(points.size(), 0.5 / points.size()));
        }
      if (scheme == IntegrationScheme::scni)
        setup_subcells();
    }



    template <int dim>
    void
    CellIntegration<dim>::setup_subcells()
    {
      subcell_grid.clear();
      for (unsigned int i = 0; i < dealii::Utilities::fixed_power<dim>(3u); ++i)
        {
          dealii::Point<dim> p;
          for (unsigned int d = 0, r = i; d < dim; ++d, r /= 3)
            p[d] = 0.5 * (r % 3);
          subcell_grid.push_back(p);
        }
      std::map<std::array<unsigned int, dim>, unsigned int> midpoint_index;
      std::vector<dealii::Point<dim>>                       midpoints;
      subcell_faces.assign(1u << dim, {});
      for (unsigned int s = 0; s < (1u << dim); ++s)
        for (unsigned int d = 0; d < dim; ++d)
          for (const unsigned int side : {0u, 1u})
            {
              std::array<unsigned int, dim> b, quarter;
              for (unsigned int e = 0; e < dim; ++e)
                {
                  b[e]       = (s >> e) & 1u;
                  quarter[e] = e == d ? 2 * (b[e] + side) : 2 * b[e] + 1;
                }
              const auto [it, fresh] =
                midpoint_index.emplace(quarter, midpoints.size());
              if (fresh)
                {
                  dealii::Point<dim> p;
                  for (unsigned int e = 0; e < dim; ++e)
                    p[e] = 0.25 * quarter[e];
                  midpoints.push_back(p);
                }
              SubcellFace face;
              face.point     = it->second;
              face.direction = d;
              face.sign      = side == 1 ? 1. : -1.;
              // Corners along the other directions, (e1, e2) cyclic after d.
              const unsigned int n_corners = 1u << (dim - 1);
              for (unsigned int k = 0; k < n_corners; ++k)
                {
                  std::array<unsigned int, dim> g = b;
                  g[d] += side;
                  for (unsigned int j = 0; j + 1 < dim; ++j)
                    g[(d + 1 + j) % dim] += (k >> j) & 1u;
                  face.corners.push_back(grid_index<dim>(g));
                }
              subcell_faces[s].push_back(face);
            }
      smoothing_points =
        dealii::Quadrature<dim>(midpoints,
                                std::vector<double>(midpoints.size(), 1.));
      if constexpr (dim == 1)
        smoothing_faces = dealii::QGauss<0>(1);
      else
        smoothing_faces = dealii::QIterated<dim - 1>(dealii::QGauss<1>(1), 2);
    }



    template <int dim>
    void
    CellIntegration<dim>::compute_nodal_points(
      const dealii::Triangulation<dim> &triangulation)
    {
      volumes = Physics::nodal_volumes(triangulation, *space, gauss);
      nodal_points =
        Physics::place_nodal_points(triangulation, *space, volumes);
    }



    template <int dim>
    const dealii::Quadrature<dim - 1> &
    CellIntegration<dim>::face_quadrature(const cell_iterator &cell) const
    {
      return integration_scheme == IntegrationScheme::scni &&
                 space->zone(cell) != Spaces::Zone::fe
               ? smoothing_faces
               : gauss_faces;
    }



    template <int dim>
    unsigned int
    CellIntegration<dim>::nodal_rule(const cell_iterator             &cell,
                                     std::vector<dealii::Point<dim>> &points,
                                     std::vector<double> &weights) const
    {
      // Nodal or stress points: the particle points of this cell, after the
      // Gauss points (transition cells) or the stress points.
      const auto &nodes = nodal_points[cell->active_cell_index()];
      const auto  zone  = space->zone(cell);
      const bool  stress =
        integration_scheme == IntegrationScheme::stress_points;
      const dealii::Quadrature<dim> &base =
        zone == Spaces::Zone::transition ? gauss : stress_points;
      const bool         with_base = zone == Spaces::Zone::transition || stress;
      const unsigned int n_base    = with_base ? base.size() : 0;
      points.clear();
      weights.clear();
      for (unsigned int q = 0; q < n_base; ++q)
        {
          points.push_back(base.point(q));
          weights.push_back(base.weight(q));
        }
      for (const auto &node : nodes)
        {
          points.push_back(node.first);
          weights.push_back(1.);
        }
      return n_base;
    }



    template <int dim>
    void
    CellIntegration<dim>::cell_points(
      const cell_iterator &cell, std::vector<dealii::Point<dim>> &points) const
    {
      Assert(!coupling_points_fixed(), dealii::ExcInternalError());
      if (space->zone(cell) == Spaces::Zone::fe)
        {
          points = gauss.get_points();
          return;
        }
      std::vector<double> weights;
      nodal_rule(cell, points, weights);
    }



    template <int dim>
    const dealii::Quadrature<dim> *
    CellIntegration<dim>::coupling_points(
      std::vector<std::vector<unsigned int>> &groups) const
    {
      groups.clear();
      if (integration_scheme == IntegrationScheme::gauss)
        return &gauss;
      if (integration_scheme != IntegrationScheme::scni)
        return nullptr;
      if (beta < 1)
        {
          groups.resize(1);
          for (unsigned int q = 0; q < smoothing_points.size(); ++q)
            groups[0].push_back(q);
          return &smoothing_points;
        }
      groups.resize(subcell_faces.size());
      for (unsigned int s = 0; s < subcell_faces.size(); ++s)
        for (const auto &face : subcell_faces[s])
          groups[s].push_back(face.point);
      return &smoothing_points;
    }



    template <int dim>
    void
    CellIntegration<dim>::keep_shape_data(const std::size_t bytes) const
    {
      Assert(space, dealii::ExcInternalError());
      kept.start(n_cells, bytes);
    }



    template <int dim>
    void
    CellIntegration<dim>::release_shape_data() const
    {
      kept.clear();
    }



    template <int dim>
    void
    CellIntegration<dim>::reinit(const cell_iterator        &cell,
                                 Spaces::CellShapeData<dim> &data) const
    {
      if (!kept.active())
        {
          compute(cell, data);
          return;
        }
      if (kept.get(cell->active_cell_index(), data))
        return;
      compute(cell, data);
      kept.put(cell->active_cell_index(), data);
    }



    template <int dim>
    void
    CellIntegration<dim>::compute(const cell_iterator        &cell,
                                  Spaces::CellShapeData<dim> &data) const
    {
      const auto zone = space->zone(cell);
      if (integration_scheme == IntegrationScheme::gauss ||
          zone == Spaces::Zone::fe)
        {
          space->reinit(cell, gauss, data);
          return;
        }
      if (integration_scheme == IntegrationScheme::scni)
        {
          reinit_smoothed(cell, data);
          return;
        }
      const auto &nodes = nodal_points[cell->active_cell_index()];
      const bool  stress =
        integration_scheme == IntegrationScheme::stress_points;
      std::vector<dealii::Point<dim>> points;
      std::vector<double>             weights;
      const unsigned int n_base = nodal_rule(cell, points, weights);
      if (points.empty())
        {
          data.resize(0, 0);
          return;
        }
      const dealii::Quadrature<dim> rule(points, weights);
      if (integration_scheme == IntegrationScheme::nodal_least_squares &&
          zone == Spaces::Zone::meshfree)
        space->reinit_with_hessians(cell, rule, data);
      else
        space->reinit(cell, rule, data);
      // The particle points carry their volumes (half of them next to
      // stress points), not a reference weight.
      const double share = stress ? 0.5 : 1.;
      for (unsigned int k = 0; k < nodes.size(); ++k)
        data.JxW[n_base + k] = share * nodes[k].second;
    }



    template <int dim>
    void
    CellIntegration<dim>::reinit_smoothed(
      const cell_iterator &cell, Spaces::CellShapeData<dim> &data) const
    {
      auto &s  = scratch.get();
      auto &at = s.at_points;
      space->reinit_values(cell, smoothing_points, at);
      s.grid.resize(subcell_grid.size());
      for (unsigned int i = 0; i < subcell_grid.size(); ++i)
        s.grid[i] =
          space->mapping().transform_unit_to_real_cell(cell, subcell_grid[i]);
      const unsigned int n          = at.n_dofs();
      const unsigned int n_subcells = subcell_faces.size();
      data.resize(n, n_subcells);
      data.dofs                       = at.dofs;
      const dealii::Point<dim> centre = s.grid[subcell_grid.size() / 2];
      std::vector<const dealii::Point<dim> *> corners;
      for (unsigned int sc = 0; sc < n_subcells; ++sc)
        {
          double                  volume = 0, boundary = 0;
          dealii::Tensor<1, dim>  mean_point;
          double                 *value    = &data.values[sc * n];
          dealii::Tensor<1, dim> *gradient = &data.gradients[sc * n];
          for (const auto &face : subcell_faces[sc])
            {
              corners.clear();
              for (const auto c : face.corners)
                corners.push_back(&s.grid[c]);
              const auto nA =
                face.sign * area_vector<dim>(corners, face.direction);
              const auto  &x    = at.points[face.point];
              const double area = nA.norm();
              volume += (x - centre) * nA / dim;
              boundary += area;
              mean_point += area * (x - centre);
              const double *phi = &at.values[face.point * n];
              for (unsigned int i = 0; i < n; ++i)
                {
                  gradient[i] += phi[i] * nA;
                  value[i] += phi[i] * area;
                }
            }
          AssertThrow(volume > 0,
                      dealii::ExcMessage(
                        "A smoothing domain of cell " + cell->id().to_string() +
                        " has no positive volume: the cell is inverted."));
          for (unsigned int i = 0; i < n; ++i)
            {
              gradient[i] /= volume;
              value[i] /= boundary;
            }
          data.points[sc] = centre + mean_point / boundary;
          data.JxW[sc]    = volume;
        }
      if (beta < 1)
        stabilise(data);
    }



    template <int dim>
    void
    CellIntegration<dim>::stabilise(Spaces::CellShapeData<dim> &data) const
    {
      // g_s = g_c + sqrt(beta) (g_s - g_c), g_c the volume mean of the g_s:
      // the gradient smoothed over the whole cell.
      const unsigned int n = data.n_dofs(), n_subcells = data.n_points();
      double             cell_volume = 0;
      for (unsigned int sc = 0; sc < n_subcells; ++sc)
        cell_volume += data.JxW[sc];
      const double root_beta = std::sqrt(beta);
      for (unsigned int i = 0; i < n; ++i)
        {
          dealii::Tensor<1, dim> mean;
          for (unsigned int sc = 0; sc < n_subcells; ++sc)
            mean += data.JxW[sc] * data.gradients[sc * n + i];
          mean /= cell_volume;
          for (unsigned int sc = 0; sc < n_subcells; ++sc)
            {
              auto &g = data.gradients[sc * n + i];
              g       = mean + root_beta * (g - mean);
            }
        }
    }



    template class CellIntegration<1>;
    template class CellIntegration<2>;
    template class CellIntegration<3>;
  } // namespace Physics
} // namespace meshblend
