#include <deal.II/base/bounding_box.h>
#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/grid_tools_cache.h>

#include <deal.II/numerics/rtree.h>

#include <meshblend/base/cells_holding.h>
#include <meshblend/spaces/particle_file.h>
#include <meshblend/spaces/vertex_particles.h>

#include <algorithm>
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
             Base::cells_holding(cache, x, 1e-10, first))
          if (!cell->is_artificial())
            {
              result.found = true;
              result.owner = std::min(result.owner, cell->subdomain_id());
              result.h =
                std::max(result.h, cell->diameter() / std::sqrt(double(dim)));
            }
        return result;
      }



      /// The position of a particle as a key, to find one given twice.
      template <int dim>
      std::array<double, dim>
      key_of(const dealii::Point<dim> &x)
      {
        std::array<double, dim> key;
        for (unsigned int d = 0; d < dim; ++d)
          key[d] = x[d];
        return key;
      }



      /// The message for a particle at the position of one before it (its
      /// moment matrix rows would repeat: a singular system).
      std::string
      repeat(const std::string &file,
             const unsigned int line,
             const unsigned int original)
      {
        return where(file, line) + ": the particle repeats the one of line " +
               std::to_string(original) +
               " (same position); two particles at one place make the system "
               "singular. Remove one of them.";
      }



      /// The message for a particle outside the mesh.
      std::string
      outside(const std::string &file, const unsigned int line)
      {
        return where(file, line) +
               ": the particle lies outside the domain; every particle must "
               "be inside the mesh.";
      }



      /**
       * The first particle (in file order) that no rank holds, given the
       * sorted file indices @p kept of the particles this rank holds: the
       * smallest m with fewer than m + 1 particles below m + 1 held, by
       * bisection over the ranks' counts (the same sums on every rank).
       */
      unsigned int
      first_not_held(const std::vector<unsigned int> &kept,
                     const unsigned int               n_in_file,
                     const MPI_Comm                   communicator)
      {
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
        return low;
      }



      /// The line of @p file that holds its particle number @p k (from 0).
      template <int dim>
      unsigned int
      line_of_particle(const std::string &file, const unsigned int k)
      {
        unsigned int count = 0, line_of_k = 0;
        read_particle_file<dim>(file,
                                [&](const dealii::Point<dim> &,
                                    const unsigned int line) {
                                  if (count++ == k)
                                    line_of_k = line;
                                });
        return line_of_k;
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
          const auto [it, fresh] = seen.emplace(key_of<dim>(x), line);
          AssertThrow(fresh,
                      dealii::ExcMessage(repeat(file, line, it->second)));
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
      // Only points in an own cell's box need a cell search (the box
      // widened as particle_query_box() widens it, which covers the curved
      // side of a boundary cell): a search for a point among cells this
      // rank does not see would fall back to trying every cell.
      std::vector<dealii::BoundingBox<dim>> own_boxes;
      for (const auto &cell : mesh.active_cell_iterators())
        if (cell->is_locally_owned())
          own_boxes.push_back(particle_query_box<dim>(cell));
      const auto own_tree = dealii::pack_rtree(own_boxes);
      const auto near_own = [&](const dealii::Point<dim> &x) {
        return own_tree.qbegin(boost::geometry::index::intersects(x)) !=
               own_tree.qend();
      };
      // The first repeated particle this rank finds (its line and the
      // line it repeats), refused on every rank together below.
      std::pair<unsigned int, unsigned int> repeated = {
        std::numeric_limits<unsigned int>::max(), 0};
      read_particle_file<dim>(
        file, [&](const dealii::Point<dim> &x, const unsigned int line) {
          const Holder holder = near_own(x) ? holder_of(cache, x) : Holder();
          if (holder.found && holder.owner == rank)
            {
              const auto [it, fresh] = seen.emplace(key_of<dim>(x), line);
              if (!fresh && line < repeated.first)
                repeated = {line, it->second};
              result.cloud.add(x, dilation * holder.h, std::pow(holder.h, dim));
              kept.push_back(n_in_file);
            }
          ++n_in_file;
        });
      AssertThrow(n_in_file > 0,
                  dealii::ExcMessage("The particle file '" + file +
                                     "' holds no particles."));
      // The first faulty line, named on every rank as one process names
      // it: a repeated particle (both copies sit on one rank) or one that
      // no rank holds, whichever comes first in the file.
      constexpr unsigned int none = std::numeric_limits<unsigned int>::max();
      const unsigned int     first_repeat =
        dealii::Utilities::MPI::min(repeated.first, communicator);
      const unsigned int first_outside =
        dealii::Utilities::MPI::sum(kept.size(), communicator) < n_in_file
          ? line_of_particle<dim>(file,
                                  first_not_held(kept, n_in_file, communicator))
          : none;
      AssertThrow(first_outside == none || first_outside > first_repeat,
                  dealii::ExcMessage(outside(file, first_outside)));
      if (first_repeat != none)
        {
          const unsigned int original =
            dealii::Utilities::MPI::max(repeated.first == first_repeat
                                          ? repeated.second
                                          : 0u,
                                        communicator);
          AssertThrow(false,
                      dealii::ExcMessage(repeat(file, first_repeat, original)));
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
