#include <deal.II/base/bounding_box.h>
#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/grid_tools_cache.h>

#include <meshblend/spaces/particle_file.h>
#include <meshblend/spaces/vertex_particles.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <vector>

namespace meshblend
{
  namespace Spaces
  {
    namespace
    {
      /**
       * The dim coordinates of one line of a particle file (comments
       * already removed), or nothing for a blank line. Refuses, naming the
       * line (@p where) and the word, a line with too few or too many
       * numbers, a word that is not a number as a whole, and a coordinate
       * that is not finite.
       */
      template <int dim>
      std::optional<dealii::Point<dim>>
      parse_particle_line(const std::string &line, const std::string &where)
      {
        std::istringstream       stream(line);
        std::vector<std::string> words;
        for (std::string w; stream >> w;)
          words.push_back(w);
        if (words.empty())
          return std::nullopt;
        AssertThrow(words.size() == dim,
                    dealii::ExcMessage(
                      where + ": expected " + std::to_string(dim) +
                      " coordinates per line, found " +
                      std::to_string(words.size()) + " ('" + line + "')."));
        dealii::Point<dim> x;
        for (unsigned int d = 0; d < dim; ++d)
          {
            const char *begin = words[d].c_str();
            char       *end   = nullptr;
            x[d]              = std::strtod(begin, &end);
            AssertThrow(end != begin && *end == '\0',
                        dealii::ExcMessage(where + ": '" + words[d] +
                                           "' is not a number."));
            AssertThrow(std::isfinite(x[d]),
                        dealii::ExcMessage(
                          where + ": coordinate " + std::to_string(d + 1) +
                          " is '" + words[d] +
                          "'; every coordinate must be a finite number."));
          }
        return x;
      }



      /// "file:line".
      std::string
      where(const std::string &file, const unsigned int line)
      {
        return file + ":" + std::to_string(line);
      }



      /**
       * Calls @p visit(x, line) for every particle of @p file in order (a
       * parse error stops every rank alike: each reads the same lines).
       */
      template <int dim>
      void
      read_particle_file(const std::string                       &file,
                         const std::function<void(const dealii::Point<dim> &,
                                                  unsigned int)> &visit)
      {
        std::ifstream in(file);
        AssertThrow(in.good(),
                    dealii::ExcMessage("Cannot read the particle file '" +
                                       file + "'."));
        std::string  line;
        unsigned int line_number = 0;
        while (std::getline(in, line))
          {
            ++line_number;
            const auto hash = line.find('#');
            if (hash != std::string::npos)
              line.erase(hash);
            const auto x =
              parse_particle_line<dim>(line, where(file, line_number));
            if (x)
              visit(*x, line_number);
          }
      }



      /// Where a particle sits: the cells that hold it that this rank knows
      /// (not artificial), their lowest owner, and the largest one's size.
      struct Holder
      {
        bool         found = false;
        unsigned int owner = std::numeric_limits<unsigned int>::max();
        double       h     = 0;
      };

      template <int dim>
      Holder
      holder_of(const dealii::GridTools::Cache<dim> &cache,
                const dealii::Point<dim>            &x)
      {
        Holder     result;
        const auto first =
          dealii::GridTools::find_active_cell_around_point(cache, x);
        if (first.first.state() != dealii::IteratorState::valid)
          return result;
        for (const auto &[cell, unit] :
             dealii::GridTools::find_all_active_cells_around_point(
               cache.get_mapping(), cache.get_triangulation(), x, 1e-10, first))
          if (!cell->is_artificial())
            {
              result.found = true;
              result.owner = std::min(result.owner, cell->subdomain_id());
              result.h =
                std::max(result.h, cell->diameter() / std::sqrt(double(dim)));
            }
        return result;
      }



      /// Refuses a particle at the position of one before it (per rank: a
      /// repeated position goes to the rank of the first).
      template <int dim>
      void
      check_fresh(std::map<std::array<double, dim>, unsigned int> &seen,
                  const dealii::Point<dim>                        &x,
                  const std::string                               &file,
                  const unsigned int                               line)
      {
        std::array<double, dim> key;
        for (unsigned int d = 0; d < dim; ++d)
          key[d] = x[d];
        const auto [it, fresh] = seen.emplace(key, line);
        AssertThrow(fresh,
                    dealii::ExcMessage(
                      where(file, line) +
                      ": the particle repeats the one of "
                      "line " +
                      std::to_string(it->second) +
                      " (same position); two particles at one place make "
                      "the system singular. Remove one of them."));
      }



      /// The message for a particle outside the mesh.
      std::string
      outside(const std::string &file, const unsigned int line)
      {
        return where(file, line) +
               ": the particle lies outside the domain; every particle must "
               "be inside the mesh.";
      }
    } // namespace



    template <int dim>
    Meshfree::ParticleCloud<dim>
    file_particles(const dealii::Triangulation<dim> &mesh,
                   const dealii::Mapping<dim>       &mapping,
                   const std::string                &file,
                   const double                      dilation)
    {
      const dealii::GridTools::Cache<dim>             cache(mesh, mapping);
      std::map<std::array<double, dim>, unsigned int> seen;
      Meshfree::ParticleCloud<dim>                    cloud;
      read_particle_file<dim>(
        file, [&](const dealii::Point<dim> &x, const unsigned int line) {
          check_fresh<dim>(seen, x, file, line);
          const Holder holder = holder_of(cache, x);
          AssertThrow(holder.found, dealii::ExcMessage(outside(file, line)));
          cloud.add(x, dilation * holder.h, std::pow(holder.h, dim));
        });
      AssertThrow(cloud.size() > 0,
                  dealii::ExcMessage("The particle file '" + file +
                                     "' holds no particles."));
      return cloud;
    }



    template <int dim>
    DistributedParticles<dim>
    distributed_file_particles(const dealii::Triangulation<dim> &mesh,
                               const dealii::Mapping<dim>       &mapping,
                               const std::string                &file,
                               const double                      dilation,
                               const MPI_Comm                    communicator)
    {
      const unsigned int rank =
        dealii::Utilities::MPI::this_mpi_process(communicator);
      const dealii::GridTools::Cache<dim>             cache(mesh, mapping);
      std::map<std::array<double, dim>, unsigned int> seen;
      DistributedParticles<dim>                       result;
      // The file order of the particles kept, to find one no rank kept.
      std::vector<unsigned int> kept;
      unsigned int              n_in_file = 0;
      // Only points in the box of the own cells need a cell search (each
      // cell's box widened as particle_query_box() widens it, which covers
      // the curved side of a boundary cell).
      std::optional<dealii::BoundingBox<dim>> own_box;
      for (const auto &cell : mesh.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            const auto box = particle_query_box<dim>(cell);
            if (own_box)
              own_box->merge_with(box);
            else
              own_box = box;
          }
      read_particle_file<dim>(
        file, [&](const dealii::Point<dim> &x, const unsigned int line) {
          const Holder holder = own_box && own_box->point_inside(x)
                                  ? holder_of(cache, x)
                                  : Holder();
          if (holder.found && holder.owner == rank)
            {
              check_fresh<dim>(seen, x, file, line);
              result.cloud.add(x, dilation * holder.h, std::pow(holder.h, dim));
              kept.push_back(n_in_file);
            }
          ++n_in_file;
        });
      AssertThrow(n_in_file > 0,
                  dealii::ExcMessage("The particle file '" + file +
                                     "' holds no particles."));
      if (dealii::Utilities::MPI::sum(kept.size(), communicator) < n_in_file)
        {
          // The first particle that no rank holds: the smallest m with
          // fewer than m + 1 particles below m + 1 held, by bisection over
          // the ranks' counts (kept is sorted).
          const auto held_below = [&](const unsigned int m) {
            return dealii::Utilities::MPI::sum(
              static_cast<unsigned int>(
                std::lower_bound(kept.begin(), kept.end(), m) - kept.begin()),
              communicator);
          };
          unsigned int low = 0, high = n_in_file - 1;
          while (low < high)
            {
              const unsigned int mid = (low + high) / 2;
              if (held_below(mid + 1) < mid + 1)
                high = mid;
              else
                low = mid + 1;
            }
          unsigned int k = 0, line_of_missing = 0;
          read_particle_file<dim>(file,
                                  [&](const dealii::Point<dim> &,
                                      const unsigned int line) {
                                    if (k++ == low)
                                      line_of_missing = line;
                                  });
          AssertThrow(false,
                      dealii::ExcMessage(outside(file, line_of_missing)));
        }
      result.n_owned = result.cloud.size();
      number_and_share_particles(mesh, communicator, result);
      return result;
    }



#define MESHBLEND_INSTANTIATE(dim)                               \
  template Meshfree::ParticleCloud<dim> file_particles(          \
    const dealii::Triangulation<dim> &,                          \
    const dealii::Mapping<dim> &,                                \
    const std::string &,                                         \
    double);                                                     \
  template DistributedParticles<dim> distributed_file_particles( \
    const dealii::Triangulation<dim> &,                          \
    const dealii::Mapping<dim> &,                                \
    const std::string &,                                         \
    double,                                                      \
    MPI_Comm);
    MESHBLEND_INSTANTIATE(1)
    MESHBLEND_INSTANTIATE(2)
    MESHBLEND_INSTANTIATE(3)
#undef MESHBLEND_INSTANTIATE
  } // namespace Spaces
} // namespace meshblend
