#include <deal.II/base/mpi.h>

#include <deal.II/numerics/rtree.h>

#include <meshblend/base/distributed_mesh.h>
#include <meshblend/spaces/hybrid_space.h>
#include <meshblend/spaces/vertex_particles.h>

// Where the hybrid's parts sit: the zones of the cells (FE band,
// transition, meshfree) and the particles.

namespace meshblend
{
  namespace Spaces
  {
    namespace
    {
      /// The points of the faces that seed the band (essential boundary
      /// faces and, with @p at_interfaces, faces between materials), their
      /// vertices marked in @p in_band. On a distributed mesh every rank
      /// gets the points of all ranks' own cells (a surface's worth): the
      /// distance of a band of fixed width is measured to all of them.
      template <int dim>
      std::vector<dealii::Point<dim>>
      seed_band(const dealii::Triangulation<dim>           &triangulation,
                const std::set<dealii::types::boundary_id> &essential_ids,
                const bool                                  at_interfaces,
                std::vector<bool>                          &in_band)
      {
        const bool distributed = Base::is_distributed(triangulation);
        const auto seeds       = [&](const auto &cell, const unsigned int f) {
          if (cell->face(f)->at_boundary())
            return essential_ids.count(cell->face(f)->boundary_id()) > 0;
          return at_interfaces &&
                 cell->neighbor(f)->material_id() != cell->material_id();
        };
        bool                            has_interface = false;
        std::vector<dealii::Point<dim>> points;
        for (const auto &cell : triangulation.active_cell_iterators())
          if (!cell->is_artificial())
            for (const unsigned int f : cell->face_indices())
              if (seeds(cell, f))
                {
                  has_interface =
                    has_interface || !cell->face(f)->at_boundary();
                  if (cell->is_locally_owned() || !distributed)
                    points.push_back(cell->face(f)->center());
                  for (const unsigned int v : cell->face(f)->vertex_indices())
                    {
                      in_band[cell->face(f)->vertex_index(v)] = true;
                      if (cell->is_locally_owned() || !distributed)
                        points.push_back(cell->face(f)->vertex(v));
                    }
                }
        if (distributed)
          has_interface = dealii::Utilities::MPI::logical_or(
            has_interface, triangulation.get_communicator());
        AssertThrow(!at_interfaces || has_interface,
                    dealii::ExcMessage(
                      "Method/FE band at interfaces = true, but no two "
                      "neighbouring cells of the mesh have different "
                      "material ids: give the regions gmsh physical groups "
                      "of their own, or set it to false."));
        if (!distributed)
          return points;
        std::vector<dealii::Point<dim>> all;
        for (const auto &part : dealii::Utilities::MPI::all_gather(
               triangulation.get_communicator(), points))
          all.insert(all.end(), part.begin(), part.end());
        return all;
      }
    } // namespace



    template <int dim>
    std::vector<bool>
    HybridSpace<dim>::mark_zones(
      const dealii::Triangulation<dim> &triangulation)
    {
      // Zones. Layer 1: cells with a vertex on an essential boundary face
      // (or a material interface);
      // each further layer adds the cells sharing a vertex with the band.
      // The vertices and face centres of the essential faces also serve as
      // the boundary points of a band of fixed width (below). On a
      // distributed mesh a rank decides for its own cells (p4est's ghost
      // layer holds every cell that shares a vertex with them) and learns
      // its ghost cells' zones from their owners after each step.
      const unsigned int n_vertices = triangulation.n_vertices();
      std::vector<bool>  in_band(n_vertices, false);
      const auto         boundary_points = seed_band(triangulation,
                                             essential_ids,
                                             settings.fe_band_at_interfaces,
                                             in_band);
      const auto         known           = [](const auto &cell) {
        return !cell->is_artificial();
      };
      zones.assign(triangulation.n_active_cells(), Zone::meshfree);
      for (unsigned int layer = 0; layer < settings.n_fe_layers; ++layer)
        {
          for (const auto &cell : triangulation.active_cell_iterators())
            if (known(cell))
              for (const unsigned int v : cell->vertex_indices())
                if (in_band[cell->vertex_index(v)])
                  {
                    zones[cell->active_cell_index()] = Zone::fe;
                    break;
                  }
          exchange_zones(triangulation);
          for (const auto &cell : triangulation.active_cell_iterators())
            if (known(cell) && zones[cell->active_cell_index()] == Zone::fe)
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
              if (!known(cell))
                continue;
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
      // Now in_band marks exactly the vertices of FE cells (on a
      // distributed mesh: those of the rank's own cells).
      for (const auto &cell : triangulation.active_cell_iterators())
        if (known(cell) && zones[cell->active_cell_index()] != Zone::fe)
          for (const unsigned int v : cell->vertex_indices())
            if (in_band[cell->vertex_index(v)])
              {
                zones[cell->active_cell_index()] = Zone::transition;
                break;
              }
      exchange_zones(triangulation);
      return in_band;
    }



    template <int dim>
    void
    HybridSpace<dim>::place_particles(
      const dealii::Triangulation<dim> &triangulation,
      const std::vector<bool>          &in_band)
    {
      // Bridging: particles at every vertex, also inside the band.
      const std::vector<bool> none(in_band.size(), false);
      const bool bridging = settings.coupling == Coupling::bridging;
      // Particles: every vertex that is not an FE node, of the mesh itself
      // or of a copy refined particle_refinement more times (a refined
      // vertex is an FE node position when it lies on the closure of a cell
      // whose ancestor on this mesh is an FE cell).
      if (settings.particle_refinement == 0)
        cloud = vertex_particles(triangulation,
                                 settings.dilation,
                                 settings.perturbation,
                                 settings.seed,
                                 bridging ? none : in_band,
                                 settings.shape == Meshfree::SupportShape::box,
                                 settings.perturbation_draws);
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
              if (!bridging && zones[here->active_cell_index()] == Zone::fe)
                for (const unsigned int v : cell->vertex_indices())
                  skip[cell->vertex_index(v)] = true;
            }
          cloud =
            vertex_particles(refined,
                             settings.dilation,
                             settings.perturbation,
                             settings.seed,
                             skip,
                             settings.shape == Meshfree::SupportShape::box,
                             settings.perturbation_draws);
        }
    }



    template <int dim>
    void
    HybridSpace<dim>::grade_dilation(
      const dealii::Triangulation<dim> &triangulation)
    {
      // The transition cells' boxes: a support reaches a cell if it meets
      // the cell's bounding box (conservative: a particle kept wide too
      // many costs time, one shrunk wrongly its moment matrix).
      std::vector<dealii::BoundingBox<dim>> boxes;
      for (const auto &cell : triangulation.active_cell_iterators())
        if (zones[cell->active_cell_index()] == Zone::transition)
          boxes.push_back(cell->bounding_box());
      const auto   tree   = dealii::pack_rtree(boxes);
      const double factor = settings.interior_dilation / settings.dilation;
      const bool   ball   = settings.shape == Meshfree::SupportShape::ball;
      std::vector<dealii::BoundingBox<dim>> found;
      for (unsigned int j = 0; j < cloud.size(); ++j)
        {
          found.clear();
          tree.query(boost::geometry::index::intersects(cloud.support_box(j)),
                     std::back_inserter(found));
          const auto &x       = cloud.position(j);
          bool        reaches = !ball && !found.empty();
          for (unsigned int b = 0; ball && b < found.size() && !reaches; ++b)
            {
              // The distance from x to the box, against the radius.
              const auto [lo, hi] = found[b].get_boundary_points();
              double d2           = 0;
              for (unsigned int k = 0; k < dim; ++k)
                {
                  const double t = std::max({lo[k] - x[k], 0., x[k] - hi[k]});
                  d2 += t * t;
                }
              reaches = d2 <= cloud.radii(j)[0] * cloud.radii(j)[0];
            }
          if (!reaches)
            cloud.scale_support(j, factor);
        }
    }



#define MESHBLEND_INSTANTIATE(dim)                         \
  template std::vector<bool> HybridSpace<dim>::mark_zones( \
    const dealii::Triangulation<dim> &);                   \
  template void HybridSpace<dim>::grade_dilation(          \
    const dealii::Triangulation<dim> &);                   \
  template void HybridSpace<dim>::place_particles(         \
    const dealii::Triangulation<dim> &, const std::vector<bool> &);
    MESHBLEND_INSTANTIATE(1)
    MESHBLEND_INSTANTIATE(2)
    MESHBLEND_INSTANTIATE(3)
#undef MESHBLEND_INSTANTIATE
  } // namespace Spaces
} // namespace meshblend
