#include <deal.II/base/exceptions.h>
#include <deal.II/base/quadrature.h>

#include <deal.II/lac/trilinos_vector.h>

#include <deal.II/grid/grid_tools.h>

#include <deal.II/dofs/dof_handler.h>

#include <deal.II/fe/fe_dgq.h>
#include <deal.II/fe/fe_system.h>

#include <deal.II/numerics/data_out.h>

#include <deal.II/distributed/tria_base.h>

#include <meshblend/io/atomic_file.h>
#include <meshblend/linear_algebra/cell_coefficients.h>
#include <meshblend/postprocess/solution_output.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

namespace meshblend
{
  namespace Postprocess
  {
    namespace
    {
      /// The ranks that share @p triangulation (1 for a serial one).
      template <int dim>
      unsigned int
      n_pieces(const dealii::Triangulation<dim> &triangulation)
      {
        const auto *parallel =
          dynamic_cast<const dealii::parallel::TriangulationBase<dim> *>(
            &triangulation);
        return parallel ? dealii::Utilities::MPI::n_mpi_processes(
                            parallel->get_communicator())
                        : 1;
      }

      /**
       * One VTU, or on a parallel triangulation one piece per rank (its
       * locally owned cells: DataOut's default selection) and, from rank
       * 0, the PVTU record that lists them.
       */
      template <int dim>
      void
      write_pieces(const dealii::DataOut<dim>       &data_out,
                   const dealii::Triangulation<dim> &triangulation,
                   const std::string                &filename)
      {
        std::ostringstream vtu;
        data_out.write_vtu(vtu);
        const unsigned int n = n_pieces(triangulation);
        if (n == 1)
          {
            IO::write_file_atomically(filename, vtu.str());
            return;
          }
        const auto  stem = std::filesystem::path(filename).replace_extension();
        const auto  base = stem.filename().string();
        const auto &comm =
          dynamic_cast<const dealii::parallel::TriangulationBase<dim> &>(
            triangulation)
            .get_communicator();
        const unsigned int rank =
          dealii::Utilities::MPI::this_mpi_process(comm);
        const auto piece = [&base](const unsigned int r) {
          return base + "." + dealii::Utilities::int_to_string(r, 4) + ".vtu";
        };
        IO::write_file_atomically_on_this_rank(
          (stem.parent_path() / piece(rank)).string(), vtu.str());
        std::vector<std::string> pieces;
        for (unsigned int r = 0; r < n; ++r)
          pieces.push_back(piece(r));
        std::ostringstream pvtu;
        data_out.write_pvtu_record(pvtu, pieces);
        IO::write_file_atomically(stem.string() + ".pvtu", pvtu.str());
      }

      /**
       * A vector of the DG samples on @p dof_handler's own DoFs, those of
       * this rank's cells (all that DataOut reads), so that no rank holds
       * the samples of every cell. Fill it, then compress it.
       */
      template <int dim>
      dealii::TrilinosWrappers::MPI::Vector
      own_samples(const dealii::DoFHandler<dim> &dof_handler)
      {
        const auto *parallel =
          dynamic_cast<const dealii::parallel::TriangulationBase<dim> *>(
            &dof_handler.get_triangulation());
        return dealii::TrilinosWrappers::MPI::Vector(
          dof_handler.locally_owned_dofs(),
          parallel ? parallel->get_communicator() : MPI_COMM_SELF);
      }
    } // namespace



    template <int dim>
    std::string
    vtu_file_name(const dealii::Triangulation<dim> &triangulation,
                  const std::string                &stem)
    {
      return stem + (n_pieces(triangulation) > 1 ? ".pvtu" : ".vtu");
    }



    template <int dim, typename VectorType>
    void
    write_vtu(const dealii::Triangulation<dim>      &triangulation,
              const Spaces::ApproximationSpace<dim> &space,
              const VectorType                      &coefficients,
              const dealii::Function<dim>           *exact,
              const std::string                     &filename,
              const unsigned int                     subdivisions,
              const std::vector<std::pair<std::string, dealii::Vector<float>>>
                &cell_fields)
    {
      const dealii::FE_DGQ<dim> fe(std::max(1u, space.degree()));
      dealii::DoFHandler<dim>   dof_handler(triangulation);
      dof_handler.distribute_dofs(fe);
      // FE_DGQ's DoF i sits at unit support point i: sampling u_h there
      // interpolates it into the DG space cell by cell.
      const dealii::Quadrature<dim> points(fe.get_unit_support_points());
      auto                          u = own_samples(dof_handler), error = u;
      dealii::Vector<float>         material(triangulation.n_active_cells());
      Spaces::CellShapeData<dim>    data;
      std::vector<dealii::types::global_dof_index> dg_dofs(
        fe.n_dofs_per_cell());
      std::vector<double> a;
      for (const auto &cell : dof_handler.active_cell_iterators())
        {
          // Other ranks write the cells they own.
          if (!cell->is_locally_owned())
            continue;
          const typename dealii::Triangulation<dim>::active_cell_iterator
            tria_cell(&triangulation, cell->level(), cell->index());
          space.reinit(tria_cell, points, data);
          LinearAlgebra::cell_coefficients(coefficients, data.dofs, 1, a);
          cell->get_dof_indices(dg_dofs);
          for (unsigned int q = 0; q < data.n_points(); ++q)
            {
              double value = 0;
              for (unsigned int i = 0; i < data.n_dofs(); ++i)
                value += a[i] * data.value(i, q);
              u[dg_dofs[q]] = value;
              if (exact)
                error[dg_dofs[q]] = value - exact->value(data.points[q]);
            }
          material[cell->active_cell_index()] = cell->material_id();
        }
      u.compress(dealii::VectorOperation::insert);
      error.compress(dealii::VectorOperation::insert);
      dealii::DataOut<dim> data_out;
      data_out.attach_dof_handler(dof_handler);
      data_out.add_data_vector(u, "u_h");
      if (exact)
        data_out.add_data_vector(error, "error");
      data_out.add_data_vector(material, "material_id");
      for (const auto &[name, field] : cell_fields)
        data_out.add_data_vector(field,
                                 name,
                                 dealii::DataOut<dim>::type_cell_data);
      data_out.build_patches(space.mapping(),
                             subdivisions,
                             dealii::DataOut<dim>::curved_inner_cells);
      write_pieces(data_out, triangulation, filename);
    }



    template <int dim, typename VectorType>
    void
    write_fields_vtu(
      const dealii::Triangulation<dim>      &triangulation,
      const Spaces::ApproximationSpace<dim> &space,
      const VectorType                      &coefficients,
      const unsigned int                     n_components,
      const std::vector<std::string>        &names,
      const PointFields<dim>                &evaluate,
      const std::string                     &filename,
      const unsigned int                     subdivisions,
      const std::vector<std::pair<std::string, dealii::Vector<float>>>
        &cell_fields)
    {
      const unsigned int          n_fields = names.size();
      const dealii::FE_DGQ<dim>   scalar_fe(std::max(1u, space.degree()));
      const dealii::FESystem<dim> fe(scalar_fe, n_fields);
      dealii::DoFHandler<dim>     dof_handler(triangulation);
      dof_handler.distribute_dofs(fe);
      const dealii::Quadrature<dim> points(scalar_fe.get_unit_support_points());
      auto                          fields = own_samples(dof_handler);
      dealii::Vector<float>         material(triangulation.n_active_cells());
      Spaces::CellShapeData<dim>    data;
      std::vector<dealii::types::global_dof_index> dofs(fe.n_dofs_per_cell());
      std::vector<double>                          u(n_components), values, a;
      std::vector<dealii::Tensor<1, dim>>          grad(n_components);
      // values[q * n_fields + k], then scattered to the DG DoFs.
      std::vector<double> per_point;
      for (const auto &cell : dof_handler.active_cell_iterators())
        {
          // Other ranks write the cells they own.
          if (!cell->is_locally_owned())
            continue;
          const typename dealii::Triangulation<dim>::active_cell_iterator
            tria_cell(&triangulation, cell->level(), cell->index());
          space.reinit(tria_cell, points, data);
          LinearAlgebra::cell_coefficients(coefficients,
                                           data.dofs,
                                           n_components,
                                           a);
          per_point.assign(data.n_points() * n_fields, 0.);
          for (unsigned int q = 0; q < data.n_points(); ++q)
            {
              std::fill(u.begin(), u.end(), 0.);
              std::fill(grad.begin(), grad.end(), dealii::Tensor<1, dim>());
              for (unsigned int i = 0; i < data.n_dofs(); ++i)
                for (unsigned int c = 0; c < n_components; ++c)
                  {
                    const double a_ic = a[n_components * i + c];
                    u[c] += a_ic * data.value(i, q);
                    grad[c] += a_ic * data.gradient(i, q);
                  }
              values.assign(n_fields, 0.);
              evaluate(data.points[q], tria_cell, u, grad, values);
              for (unsigned int k = 0; k < n_fields; ++k)
                per_point[q * n_fields + k] = values[k];
            }
          cell->get_dof_indices(dofs);
          for (unsigned int k = 0; k < fe.n_dofs_per_cell(); ++k)
            {
              const auto [field, q] = fe.system_to_component_index(k);
              fields[dofs[k]]       = per_point[q * n_fields + field];
            }
          material[cell->active_cell_index()] = cell->material_id();
        }
      fields.compress(dealii::VectorOperation::insert);
      std::vector<
        dealii::DataComponentInterpretation::DataComponentInterpretation>
        interpretation(
          n_fields, dealii::DataComponentInterpretation::component_is_scalar);
      for (unsigned int k = 0; k + dim <= n_fields; ++k)
        if (dim > 1 &&
            std::count(names.begin() + k, names.begin() + k + dim, names[k]) ==
              dim)
          {
            for (unsigned int d = 0; d < dim; ++d)
              interpretation[k + d] = dealii::DataComponentInterpretation::
                component_is_part_of_vector;
            k += dim - 1;
          }
      dealii::DataOut<dim> data_out;
      data_out.attach_dof_handler(dof_handler);
      data_out.add_data_vector(fields,
                               names,
                               dealii::DataOut<dim>::type_dof_data,
                               interpretation);
      data_out.add_data_vector(material, "material_id");
      for (const auto &[name, field] : cell_fields)
        data_out.add_data_vector(field,
                                 name,
                                 dealii::DataOut<dim>::type_cell_data);
      data_out.build_patches(space.mapping(),
                             subdivisions,
                             dealii::DataOut<dim>::curved_inner_cells);
      write_pieces(data_out, triangulation, filename);
    }



    template <int dim, typename VectorType>
    std::vector<PointValue<dim>>
    evaluate_at_points(const dealii::Triangulation<dim>      &triangulation,
                       const Spaces::ApproximationSpace<dim> &space,
                       const VectorType                      &coefficients,
                       const std::vector<dealii::Point<dim>> &points,
                       const unsigned int                     n_components,
                       const unsigned int                     component)
    {
      AssertThrow(component < n_components,
                  dealii::ExcIndexRange(component, 0, n_components));
      std::vector<PointValue<dim>> result;
      Spaces::CellShapeData<dim>   data;
      std::vector<double>          a;
      for (const auto &p : points)
        {
          std::pair<typename dealii::Triangulation<dim>::active_cell_iterator,
                    dealii::Point<dim>>
               found;
          bool inside = true;
          try
            {
              found = dealii::GridTools::find_active_cell_around_point(
                space.mapping(), triangulation, p);
              // deal.II returns an invalid iterator (or throws) outside.
              inside = found.first.state() == dealii::IteratorState::valid;
            }
          catch (...)
            {
              inside = false;
            }
          std::ostringstream where;
          where << p;
          AssertThrow(inside,
                      dealii::ExcMessage("The probe point (" + where.str() +
                                         ") is not inside the mesh; move it "
                                         "into the domain."));
          const dealii::Quadrature<dim> one_point(
            std::vector<dealii::Point<dim>>{found.second},
            std::vector<double>{1.});
          space.reinit(found.first, one_point, data);
          LinearAlgebra::cell_coefficients(coefficients,
                                           data.dofs,
                                           n_components,
                                           a);
          PointValue<dim> v;
          v.point = p;
          for (unsigned int i = 0; i < data.n_dofs(); ++i)
            {
              const double a_i = a[n_components * i + component];
              v.value += a_i * data.value(i, 0);
              v.gradient += a_i * data.gradient(i, 0);
            }
          result.push_back(v);
        }
      return result;
    }



    template std::string
    vtu_file_name(const dealii::Triangulation<1> &, const std::string &);
    template std::string
    vtu_file_name(const dealii::Triangulation<2> &, const std::string &);
    template std::string
    vtu_file_name(const dealii::Triangulation<3> &, const std::string &);

#define MESHBLEND_INSTANTIATE(dim, VectorType)                           \
  template void write_vtu(                                               \
    const dealii::Triangulation<dim> &,                                  \
    const Spaces::ApproximationSpace<dim> &,                             \
    const VectorType &,                                                  \
    const dealii::Function<dim> *,                                       \
    const std::string &,                                                 \
    unsigned int,                                                        \
    const std::vector<std::pair<std::string, dealii::Vector<float>>> &); \
  template std::vector<PointValue<dim>> evaluate_at_points(              \
    const dealii::Triangulation<dim> &,                                  \
    const Spaces::ApproximationSpace<dim> &,                             \
    const VectorType &,                                                  \
    const std::vector<dealii::Point<dim>> &,                             \
    unsigned int,                                                        \
    unsigned int);                                                       \
  template void write_fields_vtu(                                        \
    const dealii::Triangulation<dim> &,                                  \
    const Spaces::ApproximationSpace<dim> &,                             \
    const VectorType &,                                                  \
    unsigned int,                                                        \
    const std::vector<std::string> &,                                    \
    const PointFields<dim> &,                                            \
    const std::string &,                                                 \
    unsigned int,                                                        \
    const std::vector<std::pair<std::string, dealii::Vector<float>>> &);

    MESHBLEND_INSTANTIATE(1, dealii::Vector<double>)
    MESHBLEND_INSTANTIATE(2, dealii::Vector<double>)
    MESHBLEND_INSTANTIATE(3, dealii::Vector<double>)
    MESHBLEND_INSTANTIATE(1, dealii::TrilinosWrappers::MPI::Vector)
    MESHBLEND_INSTANTIATE(2, dealii::TrilinosWrappers::MPI::Vector)
    MESHBLEND_INSTANTIATE(3, dealii::TrilinosWrappers::MPI::Vector)
#undef MESHBLEND_INSTANTIATE
  } // namespace Postprocess
} // namespace meshblend
