#include <deal.II/base/exceptions.h>

#include <deal.II/dofs/dof_tools.h>

#include <deal.II/numerics/rtree.h>
#include <deal.II/numerics/vector_tools.h>

#include <meshblend/base/distributed_mesh.h>
#include <meshblend/io/mesh_reader.h>
#include <meshblend/spaces/efg_space.h>
#include <meshblend/spaces/hybrid_space.h>
#include <meshblend/spaces/vertex_particles.h>

#include <algorithm>
#include <chrono>
#include <sstream>

namespace meshblend
{
  namespace Spaces
  {
    namespace
    {
      constexpr auto invalid = dealii::numbers::invalid_dof_index;

      /// The band's FE degree: fe_degree, or the particles' degree.
      unsigned int
      band_degree(const HybridSettings &s)
      {
        return std::max(1u, s.fe_degree > 0 ? s.fe_degree : s.degree);
      }
    } // namespace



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
        , fe(band_degree(s))
        , mapping_q(band_degree(s))
        , dof_handler(triangulation)
        , distributed(Base::is_distributed(triangulation))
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
      AssertThrow(settings.coupling == Coupling::blended ||
                    zone_counts()[static_cast<unsigned int>(Zone::fe)] <
                      triangulation.n_global_active_cells(),
                  dealii::ExcMessage(
                    "The bridging-scale hybrid needs at least one cell "
                    "outside its FE band: where the band covers every cell, "
                    "the enrichment functions' combination sum_J p(x_J) "
                    "(Phi_J - I_h Phi_J) = p - I_h p vanishes for every "
                    "polynomial p of the degree, and the basis is linearly "
                    "dependent. Narrow the band (Method/FE band width, "
                    "Method/FE layers) or refine the mesh."));
      number_fe_nodes();
      if (distributed)
        place_distributed_particles(triangulation, in_band);
      else
        place_particles(triangulation, in_band);
      if (settings.interior_dilation > 0)
        grade_dilation(triangulation);
      make_particle_functions(cloud, kernel, settings, search, evaluator);
    }



    template <int dim>
    void
    HybridSpace<dim>::number_fe_nodes()
    {
      // FE nodes: the DoFs of FE cells, numbered compactly in cell order.
      dof_handler.distribute_dofs(fe);
      relevant_fe =
        distributed
          ? dealii::DoFTools::extract_locally_relevant_dofs(dof_handler)
          : dealii::complete_index_set(dof_handler.n_dofs());
      compact_index.assign(relevant_fe.n_elements(), invalid);
      on_essential_boundary.assign(relevant_fe.n_elements(), false);
      for (const auto dof : dealii::DoFTools::extract_boundary_dofs(
             dof_handler, dealii::ComponentMask(), essential_ids))
        if (relevant_fe.is_element(dof))
          on_essential_boundary[known_fe_index(dof)] = true;
      if (distributed)
        {
          number_fe_nodes_across_ranks();
          return;
        }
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
    std::string
    HybridSpace<dim>::name() const
    {
      return std::string(settings.coupling == Coupling::bridging
                           ? "hybrid-bridging-q"
                           : "hybrid-q") +
             std::to_string(fe.degree) + "-" +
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
      // On a distributed mesh: the own cells of every rank.
      std::array<unsigned int, 3> counts{{0, 0, 0}};
      for (const auto &cell :
           dof_handler.get_triangulation().active_cell_iterators())
        if (!distributed || cell->is_locally_owned())
          ++counts[static_cast<unsigned int>(zone(cell))];
      if (distributed)
        for (auto &count : counts)
          count =
            dealii::Utilities::MPI::sum(count, dof_handler.get_communicator());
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
        {
          const auto known = known_fe_index(full[i]);
          if (compact_index[known] != invalid)
            {
              compact.push_back(compact_index[known]);
              local.push_back(i);
              kept_full.push_back(known);
            }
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
      if (!has_particles(cell))
        return;
      for (const unsigned int j :
           search->particles_meeting(particle_query_box<dim>(cell)))
        dofs.push_back(global_dof_index(j));
    }



    template <int dim>
    void
    HybridSpace<dim>::point_supports(
      const cell_iterator                          &cell,
      const std::vector<dealii::Point<dim>>        &points,
      std::vector<dealii::types::global_dof_index> &dofs,
      std::vector<std::uint64_t>                   &bits) const
    {
      if (settings.coupling == Coupling::bridging)
        {
          ApproximationSpace<dim>::point_supports(cell, points, dofs, bits);
          return;
        }
      std::vector<unsigned int>                    local;
      std::vector<dealii::types::global_dof_index> full;
      kept_fe_dofs(cell, dofs, local, full);
      const std::size_t         words = (points.size() + 63) / 64;
      const std::size_t         n_fe  = dofs.size();
      std::vector<unsigned int> ids;
      if (has_particles(cell))
        ids = search->particles_meeting(particle_query_box<dim>(cell));
      for (const unsigned int j : ids)
        dofs.push_back(global_dof_index(j));
      bits.assign(dofs.size() * words, 0);
      std::fill(bits.begin(), bits.begin() + n_fe * words, ~std::uint64_t(0));
      if (!ids.empty())
        search->mark_covered_points(ids, points, n_fe, bits);
    }



    template <int dim>
    void
    HybridSpace<dim>::evaluate_particles(
      const cell_iterator                                &cell,
      const dealii::FEValuesBase<dim>                    &values,
      const std::vector<unsigned int>                    &local,
      const std::vector<dealii::types::global_dof_index> &full,
      const std::vector<dealii::Point<dim>>              &points,
      MeshfreeScratch<dim>                               &thread,
      std::vector<unsigned int>                          &ids) const
    {
      using Clock   = std::chrono::steady_clock;
      const auto t0 = Clock::now();
      ids           = search->particles_meeting(particle_query_box<dim>(cell));
      const auto         t1 = Clock::now();
      const unsigned int nq = points.size(), nk = local.size();
      const bool         blended = settings.coupling == Coupling::blended;
      // Blended: the FE part that the particles must complement (DESIGN
      // §2). Bridging: plain functions, also at the kept nodes, where
      // fill() takes their interpolant.
      Meshfree::ReproducedPart<dim>   part;
      std::vector<dealii::Point<dim>> with_nodes;
      if (blended && nk > 0)
        {
          for (const auto dof : full)
            part.node_positions.push_back(support_points[dof]);
          part.values.resize(nq * nk);
          part.gradients.resize(nq * nk);
          for (unsigned int q = 0; q < nq; ++q)
            for (unsigned int a = 0; a < nk; ++a)
              {
                part.values[q * nk + a]    = values.shape_value(local[a], q);
                part.gradients[q * nk + a] = values.shape_grad(local[a], q);
              }
        }
      else if (nk > 0)
        {
          with_nodes = points;
          for (const auto dof : full)
            with_nodes.push_back(support_points[dof]);
        }
      thread.evaluator.set_context("cell " + cell->id().to_string() + ", " +
                                   to_string(zone(cell)) + " zone");
      thread.evaluator.reinit(with_nodes.empty() ? points : with_nodes,
                              ids,
                              cell->center(),
                              -1,
                              Meshfree::values | Meshfree::gradients,
                              blended && nk > 0 ? &part : nullptr);
      thread.search_seconds += std::chrono::duration<double>(t1 - t0).count();
      thread.shape_function_seconds +=
        std::chrono::duration<double>(Clock::now() - t1).count();
    }



    template <int dim>
    void
    HybridSpace<dim>::fill(const cell_iterator             &cell,
                           const dealii::FEValuesBase<dim> &values,
                           const bool                       with_normals,
                           MeshfreeScratch<dim>            &thread,
                           CellShapeData<dim>              &data) const
    {
      const auto &evaluator = thread.evaluator;
      copy_geometry(values, with_normals, data);
      const unsigned int                           nq = data.n_points();
      std::vector<dealii::types::global_dof_index> fe_dofs;
      std::vector<unsigned int>                    local;
      std::vector<dealii::types::global_dof_index> full;
      kept_fe_dofs(cell, fe_dofs, local, full);
      const unsigned int nk = fe_dofs.size();

      std::vector<unsigned int> ids;
      if (has_particles(cell))
        evaluate_particles(cell, values, local, full, data.points, thread, ids);
      // Bridging: Phi_J - sum_a N_a Phi_J(x_a), with Phi_J(x_a) evaluated
      // after the nq points.
      const bool bridging = settings.coupling == Coupling::bridging;

      const unsigned int n = nk + ids.size();
      data.dofs            = fe_dofs;
      for (const unsigned int j : ids)
        data.dofs.push_back(global_dof_index(j));
      data.values.assign(n * nq, 0.);
      data.gradients.assign(n * nq, dealii::Tensor<1, dim>());
      for (unsigned int q = 0; q < nq; ++q)
        {
          for (unsigned int a = 0; a < nk; ++a)
            {
              data.values[q * n + a]    = values.shape_value(local[a], q);
              data.gradients[q * n + a] = values.shape_grad(local[a], q);
            }
          // Bridging: the enrichment times w = 1 - sum of the essential
          // boundary nodes' N_a, which vanishes on the essential faces
          // (and is 1 off the first FE layer, so transition cells keep
          // their reproduction).
          double                 w = 1;
          dealii::Tensor<1, dim> grad_w;
          if (bridging)
            for (unsigned int a = 0; a < nk; ++a)
              if (on_essential_boundary[full[a]])
                {
                  w -= values.shape_value(local[a], q);
                  grad_w -= values.shape_grad(local[a], q);
                }
          const unsigned int n_ids = ids.size();
          if (n_ids == 0)
            continue;
          double                 *v = &data.values[q * n + nk];
          dealii::Tensor<1, dim> *g = &data.gradients[q * n + nk];
          std::copy_n(evaluator.values_at(q), n_ids, v);
          std::copy_n(evaluator.gradients_at(q), n_ids, g);
          if (!bridging)
            continue;
          // Node by node, the inner loop over contiguous particles.
          for (unsigned int a = 0; a < nk; ++a)
            {
              const double N_a = values.shape_value(local[a], q);
              const dealii::Tensor<1, dim> dN_a =
                values.shape_grad(local[a], q);
              const double *at_node = evaluator.values_at(nq + a);
              for (unsigned int k = 0; k < n_ids; ++k)
                {
                  v[k] -= N_a * at_node[k];
                  g[k] -= dN_a * at_node[k];
                }
            }
          for (unsigned int k = 0; k < n_ids; ++k)
            {
              g[k] = w * g[k] + v[k] * grad_w;
              v[k] = w * v[k];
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
    HybridSpace<dim>::reinit_particle_cell(
      const cell_iterator           &cell,
      const dealii::Quadrature<dim> &quadrature,
      const unsigned int             flags,
      CellShapeData<dim>            &data) const
    {
      auto &thread = scratch.get();
      copy_geometry(thread.fe_values.reinit(to_dof_cell(cell), quadrature),
                    false,
                    data);
      evaluate_particle_functions(*search,
                                  cell,
                                  "cell " + cell->id().to_string() +
                                    ", meshfree zone",
                                  flags,
                                  0,
                                  thread,
                                  data);
      for (auto &dof : data.dofs)
        dof = global_dof_index(dof);
    }



    template <int dim>
    void
    HybridSpace<dim>::reinit_values(const cell_iterator           &cell,
                                    const dealii::Quadrature<dim> &quadrature,
                                    CellShapeData<dim>            &data) const
    {
      // The meshfree cells of the blended coupling hold particle functions
      // alone; the others blend or enrich them with FE functions (fill()).
      if (zone(cell) == Zone::meshfree &&
          settings.coupling == Coupling::blended)
        reinit_particle_cell(cell, quadrature, Meshfree::values, data);
      else
        reinit(cell, quadrature, data);
    }



    template <int dim>
    void
    HybridSpace<dim>::reinit_with_hessians(
      const cell_iterator           &cell,
      const dealii::Quadrature<dim> &quadrature,
      CellShapeData<dim>            &data) const
    {
      AssertThrow(zone(cell) == Zone::meshfree &&
                    settings.coupling == Coupling::blended,
                  dealii::ExcMessage(
                    "The hybrid gives second derivatives of its functions on "
                    "meshfree cells of the blended coupling only (cell " +
                    cell->id().to_string() + " is a " + to_string(zone(cell)) +
                    " cell)."));
      reinit_particle_cell(cell,
                           quadrature,
                           Meshfree::values | Meshfree::gradients |
                             Meshfree::hessians,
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
          const auto c = compact_index[known_fe_index(dof)];
          Assert(c != invalid, dealii::ExcInternalError());
          // On a distributed mesh: the DoFs of the rank's own cells only
          // (LinearAlgebra::prepare_constraints).
          if (!constraints.can_store_line(c))
            continue;
          constraints.add_line(c);
          constraints.set_inhomogeneity(c, value);
        }
    }



    template <int dim>
    std::vector<dealii::Point<dim>>
    HybridSpace<dim>::dof_positions() const
    {
      Assert(!distributed, dealii::ExcNotImplemented());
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
