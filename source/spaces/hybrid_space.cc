#include <deal.II/base/exceptions.h>

#include <deal.II/dofs/dof_tools.h>

#include <deal.II/numerics/rtree.h>
#include <deal.II/numerics/vector_tools.h>

#include <meshblend/io/mesh_reader.h>
#include <meshblend/spaces/efg_space.h>
#include <meshblend/spaces/hybrid_space.h>
#include <meshblend/spaces/vertex_particles.h>

#include <chrono>
#include <sstream>

namespace meshblend
{
  namespace Spaces
  {
    namespace
    {
      constexpr auto invalid = dealii::numbers::invalid_dof_index;
    }



    std::string
    to_string(const Zone zone)
    {
      switch (zone)
        {
          case Zone::fe:
            return "fe";
          case Zone::transition:
            return "transition";
          case Zone::meshfree:
            return "meshfree";
        }
      return "";
    }



    template <int dim>
    HybridSpace<dim>::HybridSpace(
      const dealii::Triangulation<dim>           &triangulation,
      const std::set<dealii::types::boundary_id> &essential,
      const HybridSettings                       &s)
        : settings(s)
        , essential_ids(essential)
        , fe(std::max(1u, s.degree))
        , mapping_q(std::max(1u, s.degree))
        , dof_handler(triangulation)
        , kernel(s.kernel, s.shape)
        , scratch([this]() {
          return std::make_unique<MeshfreeScratch<dim>>(
            mapping_q,
            fe,
            dealii::update_values | dealii::update_gradients |
              dealii::update_quadrature_points | dealii::update_JxW_values,
            *evaluator);
        })
    {
      check_settings(triangulation);
      const auto in_band = mark_zones(triangulation);
      number_fe_nodes();
      place_particles(triangulation, in_band);
      search =
        std::make_unique<Meshfree::NeighbourSearch<dim>>(cloud, settings.shape);
      evaluator = std::make_unique<Meshfree::ShapeFunctionEvaluator<dim>>(
        cloud,
        kernel,
        typename Meshfree::ShapeFunctionEvaluator<dim>::AdditionalData(
          settings.correction, settings.degree));
    }



    template <int dim>
    void
    HybridSpace<dim>::check_settings(
      const dealii::Triangulation<dim> &triangulation)
    {
      AssertThrow(settings.degree == 1 || settings.degree == 2,
                  dealii::ExcMessage("The hybrid space is built for degree 1 "
                                     "(Q1 + linear particles) or 2 (Q2 + "
                                     "quadratic particles); got " +
                                     std::to_string(settings.degree) + "."));
      AssertThrow(settings.n_fe_layers >= 1,
                  dealii::ExcMessage("The hybrid needs at least one layer of "
                                     "FE cells along the essential boundary."));
      AssertThrow(settings.fe_band_width >= 0,
                  dealii::ExcMessage("The FE band width must be >= 0 (0: "
                                     "the band is the FE layers only)."));
      AssertThrow(settings.perturbation >= 0 && settings.perturbation < 0.5,
                  dealii::ExcMessage(
                    "The particle perturbation must lie in [0, 0.5) of the "
                    "spacing (got " +
                    std::to_string(settings.perturbation) + ")."));
      AssertThrow(!essential_ids.empty(),
                  dealii::ExcMessage(
                    "The hybrid space places its FE band along the essential "
                    "(Dirichlet) boundary, but none is given; without one, "
                    "use the pure EFG space."));
      IO::check_boundary_ids(triangulation,
                             essential_ids,
                             "The hybrid's essential boundary ids");
      if (settings.dilation <= 0)
        settings.dilation = EFGSpace<dim>::default_dilation(settings.degree);
      AssertThrow(settings.dilation >= 1.0,
                  dealii::ExcMessage(
                    "The hybrid's support dilation must be at least 1 (got " +
                    std::to_string(settings.dilation) +
                    "): a smaller support does not reach the neighbouring "
                    "particles, and the moment matrices are singular. Use "
                    "Method/Dilation >= 1, or 0 for the default of the "
                    "degree (" +
                    std::to_string(
                      EFGSpace<dim>::default_dilation(settings.degree)) +
                    ")."));
    }



    template <int dim>
    std::vector<bool>
    HybridSpace<dim>::mark_zones(
      const dealii::Triangulation<dim> &triangulation)
    {
      // Zones. Layer 1: cells with a vertex on an essential boundary face;
      // each further layer adds the cells sharing a vertex with the band.
      // The vertices and face centres of the essential faces also serve as
      // the boundary points of a band of fixed width (below).
      const unsigned int              n_vertices = triangulation.n_vertices();
      std::vector<bool>               in_band(n_vertices, false);
      std::vector<dealii::Point<dim>> boundary_points;
      for (const auto &cell : triangulation.active_cell_iterators())
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary() &&
              essential_ids.count(cell->face(f)->boundary_id()))
            {
              boundary_points.push_back(cell->face(f)->center());
              for (const unsigned int v : cell->face(f)->vertex_indices())
                {
                  in_band[cell->face(f)->vertex_index(v)] = true;
                  boundary_points.push_back(cell->face(f)->vertex(v));
                }
            }
      zones.assign(triangulation.n_active_cells(), Zone::meshfree);
      for (unsigned int layer = 0; layer < settings.n_fe_layers; ++layer)
        {
          for (const auto &cell : triangulation.active_cell_iterators())
            for (const unsigned int v : cell->vertex_indices())
              if (in_band[cell->vertex_index(v)])
                {
                  zones[cell->active_cell_index()] = Zone::fe;
                  break;
                }
          for (const auto &cell : triangulation.active_cell_iterators())
            if (zones[cell->active_cell_index()] == Zone::fe)
              for (const unsigned int v : cell->vertex_indices())
                in_band[cell->vertex_index(v)] = true;
        }
      // A band of fixed physical width: every cell whose centre lies within
      // fe_band_width of the essential boundary joins the FE zone, so that
      // the FE share of the domain stays the same under refinement and the
      // hybrid converges at the rates of its two parts (with a band of a
      // fixed number of layers the band vanishes like h, and its share of
      // the error falls faster than either part's).
      if (settings.fe_band_width > 0)
        {
          // The distance to the boundary is taken to the nearest vertex or
          // face centre of an essential face: exact for the plane faces of
          // a structured mesh, within h/2 otherwise.
          const auto tree = dealii::pack_rtree(boundary_points);
          std::vector<dealii::Point<dim>> nearest;
          for (const auto &cell : triangulation.active_cell_iterators())
            {
              const dealii::Point<dim> centre = cell->center();
              nearest.clear();
              tree.query(boost::geometry::index::nearest(centre, 1),
                         std::back_inserter(nearest));
              if (!nearest.empty() &&
                  centre.distance(nearest.front()) < settings.fe_band_width)
                {
                  zones[cell->active_cell_index()] = Zone::fe;
                  for (const unsigned int v : cell->vertex_indices())
                    in_band[cell->vertex_index(v)] = true;
                }
            }
        }
      // Now in_band marks exactly the vertices of FE cells.
      for (const auto &cell : triangulation.active_cell_iterators())
        if (zones[cell->active_cell_index()] != Zone::fe)
          for (const unsigned int v : cell->vertex_indices())
            if (in_band[cell->vertex_index(v)])
              {
                zones[cell->active_cell_index()] = Zone::transition;
                break;
              }

      return in_band;
    }



    template <int dim>
    void
    HybridSpace<dim>::number_fe_nodes()
    {
      // FE nodes: the DoFs of FE cells, numbered compactly in cell order.
      dof_handler.distribute_dofs(fe);
      compact_index.assign(dof_handler.n_dofs(), invalid);
      std::vector<dealii::types::global_dof_index> local(fe.n_dofs_per_cell());
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (zones[cell->active_cell_index()] == Zone::fe)
          {
            cell->get_dof_indices(local);
            for (const auto dof : local)
              if (compact_index[dof] == invalid)
                compact_index[dof] = n_fe_nodes++;
          }
      support_points.resize(dof_handler.n_dofs());
      dealii::DoFTools::map_dofs_to_support_points(mapping_q,
                                                   dof_handler,
                                                   support_points);
      fe_node_positions.resize(n_fe_nodes);
      for (dealii::types::global_dof_index i = 0; i < compact_index.size(); ++i)
        if (compact_index[i] != invalid)
          fe_node_positions[compact_index[i]] = support_points[i];
    }



    template <int dim>
    void
    HybridSpace<dim>::place_particles(
      const dealii::Triangulation<dim> &triangulation,
      const std::vector<bool>          &in_band)
    {
      // Particles: every vertex that is not an FE node, of the mesh itself
      // or of a copy refined particle_refinement more times (a refined
      // vertex is an FE node position when it lies on the closure of a cell
      // whose ancestor on this mesh is an FE cell).
      if (settings.particle_refinement == 0)
        cloud = vertex_particles(triangulation,
                                 settings.dilation,
                                 settings.perturbation,
                                 settings.seed,
                                 in_band,
                                 settings.shape == Meshfree::SupportShape::box);
      else
        {
          dealii::Triangulation<dim> refined;
          refined.copy_triangulation(triangulation);
          refined.refine_global(settings.particle_refinement);
          std::vector<bool> skip(refined.n_vertices(), false);
          for (const auto &cell : refined.active_cell_iterators())
            {
              typename dealii::Triangulation<dim>::cell_iterator ancestor =
                cell;
              for (unsigned int r = 0; r < settings.particle_refinement; ++r)
                ancestor = ancestor->parent();
              const typename dealii::Triangulation<dim>::cell_iterator here(
                &triangulation, ancestor->level(), ancestor->index());
              if (zones[here->active_cell_index()] == Zone::fe)
                for (const unsigned int v : cell->vertex_indices())
                  skip[cell->vertex_index(v)] = true;
            }
          cloud =
            vertex_particles(refined,
                             settings.dilation,
                             settings.perturbation,
                             settings.seed,
                             skip,
                             settings.shape == Meshfree::SupportShape::box);
        }
    }



    template <int dim>
    std::string
    HybridSpace<dim>::name() const
    {
      return "hybrid-q" + std::to_string(settings.degree) + "-" +
             Meshfree::to_string(settings.correction) + "-" +
             std::to_string(settings.degree);
    }



    template <int dim>
    typename dealii::DoFHandler<dim>::active_cell_iterator
    HybridSpace<dim>::to_dof_cell(const cell_iterator &cell) const
    {
      return {&dof_handler.get_triangulation(),
              cell->level(),
              cell->index(),
              &dof_handler};
    }



    template <int dim>
    std::array<unsigned int, 3>
    HybridSpace<dim>::zone_counts() const
    {
      std::array<unsigned int, 3> counts{{0, 0, 0}};
      for (const Zone z : zones)
        ++counts[static_cast<unsigned int>(z)];
      return counts;
    }



    template <int dim>
    void
    HybridSpace<dim>::kept_fe_dofs(
      const cell_iterator                          &cell,
      std::vector<dealii::types::global_dof_index> &compact,
      std::vector<unsigned int>                    &local,
      std::vector<dealii::types::global_dof_index> &kept_full) const
    {
      compact.clear();
      local.clear();
      kept_full.clear();
      if (zone(cell) == Zone::meshfree)
        return;
      const auto                                   dof_cell = to_dof_cell(cell);
      std::vector<dealii::types::global_dof_index> full(fe.n_dofs_per_cell());
      dof_cell->get_dof_indices(full);
      for (unsigned int i = 0; i < full.size(); ++i)
        if (compact_index[full[i]] != invalid)
          {
            compact.push_back(compact_index[full[i]]);
            local.push_back(i);
            kept_full.push_back(full[i]);
          }
    }



    template <int dim>
    void
    HybridSpace<dim>::get_dof_indices(
      const cell_iterator                          &cell,
      std::vector<dealii::types::global_dof_index> &dofs) const
    {
      std::vector<unsigned int>                    local;
      std::vector<dealii::types::global_dof_index> full;
      kept_fe_dofs(cell, dofs, local, full);
      if (zone(cell) == Zone::fe)
        return;
      for (const unsigned int j :
           search->particles_meeting(particle_query_box<dim>(cell)))
        dofs.push_back(n_fe_nodes + j);
    }



    template <int dim>
    void
    HybridSpace<dim>::fill(const cell_iterator             &cell,
                           const dealii::FEValuesBase<dim> &values,
                           const bool                       with_normals,
                           MeshfreeScratch<dim>            &thread,
                           CellShapeData<dim>              &data) const
    {
      auto &evaluator = thread.evaluator;
      copy_geometry(values, with_normals, data);
      const unsigned int                           nq = data.n_points();
      std::vector<dealii::types::global_dof_index> fe_dofs;
      std::vector<unsigned int>                    local;
      std::vector<dealii::types::global_dof_index> full;
      kept_fe_dofs(cell, fe_dofs, local, full);
      const unsigned int nk = fe_dofs.size();

      std::vector<unsigned int> ids;
      if (zone(cell) != Zone::fe)
        {
          using Clock   = std::chrono::steady_clock;
          const auto t0 = Clock::now();
          ids = search->particles_meeting(particle_query_box<dim>(cell));
          const auto t1 = Clock::now();
          // The FE part that the particles must complement (DESIGN §2).
          Meshfree::ReproducedPart<dim> part;
          if (nk > 0)
            {
              for (const auto dof : full)
                part.node_positions.push_back(support_points[dof]);
              part.values.resize(nq * nk);
              part.gradients.resize(nq * nk);
              for (unsigned int q = 0; q < nq; ++q)
                for (unsigned int a = 0; a < nk; ++a)
                  {
                    part.values[q * nk + a] = values.shape_value(local[a], q);
                    part.gradients[q * nk + a] = values.shape_grad(local[a], q);
                  }
            }
          evaluator.set_context("cell " + cell->id().to_string() + ", " +
                                to_string(zone(cell)) + " zone");
          evaluator.reinit(data.points,
                           ids,
                           cell->center(),
                           -1,
                           Meshfree::values | Meshfree::gradients,
                           nk > 0 ? &part : nullptr);
          thread.search_seconds +=
            std::chrono::duration<double>(t1 - t0).count();
          thread.shape_function_seconds +=
            std::chrono::duration<double>(Clock::now() - t1).count();
        }

      const unsigned int n = nk + ids.size();
      data.dofs            = fe_dofs;
      for (const unsigned int j : ids)
        data.dofs.push_back(n_fe_nodes + j);
      data.values.assign(n * nq, 0.);
      data.gradients.assign(n * nq, dealii::Tensor<1, dim>());
      for (unsigned int q = 0; q < nq; ++q)
        {
          for (unsigned int a = 0; a < nk; ++a)
            {
              data.values[q * n + a]    = values.shape_value(local[a], q);
              data.gradients[q * n + a] = values.shape_grad(local[a], q);
            }
          for (unsigned int k = 0; k < ids.size(); ++k)
            {
              data.values[q * n + nk + k]    = evaluator.value(q, k);
              data.gradients[q * n + nk + k] = evaluator.gradient(q, k);
            }
        }
    }



    template <int dim>
    void
    HybridSpace<dim>::reinit(const cell_iterator           &cell,
                             const dealii::Quadrature<dim> &quadrature,
                             CellShapeData<dim>            &data) const
    {
      const auto dof_cell = to_dof_cell(cell);
      auto      &thread   = scratch.get();
      fill(cell,
           thread.fe_values.reinit(dof_cell, quadrature),
           false,
           thread,
           data);
    }



    template <int dim>
    void
    HybridSpace<dim>::reinit_face(const cell_iterator               &cell,
                                  const unsigned int                 face,
                                  const dealii::Quadrature<dim - 1> &quadrature,
                                  CellShapeData<dim>                &data) const
    {
      const auto dof_cell = to_dof_cell(cell);
      auto      &thread   = scratch.get();
      fill(cell,
           thread.fe_values.reinit(dof_cell, face, quadrature),
           true,
           thread,
           data);
    }



    template <int dim>
    void
    HybridSpace<dim>::make_dirichlet_constraints(
      const std::set<dealii::types::boundary_id> &ids,
      const dealii::Function<dim>                &g,
      dealii::AffineConstraints<double>          &constraints) const
    {
      std::map<dealii::types::boundary_id, const dealii::Function<dim> *> map;
      for (const auto id : ids)
        {
          AssertThrow(essential_ids.count(id),
                      dealii::ExcMessage(
                        "Dirichlet data on boundary id " +
                        std::to_string(static_cast<unsigned int>(id)) +
                        " lie outside the hybrid's FE band; list the id "
                        "among the essential boundary ids."));
          map[id] = &g;
        }
      std::map<dealii::types::global_dof_index, double> boundary_values;
      dealii::VectorTools::interpolate_boundary_values(mapping_q,
                                                       dof_handler,
                                                       map,
                                                       boundary_values);
      for (const auto &[dof, value] : boundary_values)
        {
          const auto c = compact_index[dof];
          Assert(c != invalid, dealii::ExcInternalError());
          constraints.add_line(c);
          constraints.set_inhomogeneity(c, value);
        }
    }



    template <int dim>
    std::vector<dealii::Point<dim>>
    HybridSpace<dim>::dof_positions() const
    {
      std::vector<dealii::Point<dim>> points(n_dofs());
      for (dealii::types::global_dof_index i = 0; i < points.size(); ++i)
        points[i] = dof_position(i);
      return points;
    }



    template class HybridSpace<1>;
    template class HybridSpace<2>;
    template class HybridSpace<3>;
  } // namespace Spaces
} // namespace meshblend
