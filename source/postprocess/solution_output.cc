#include <deal.II/base/exceptions.h>
#include <deal.II/base/quadrature.h>

#include <deal.II/grid/grid_tools.h>

#include <deal.II/dofs/dof_handler.h>

#include <deal.II/fe/fe_dgq.h>

#include <deal.II/numerics/data_out.h>

#include <meshblend/io/atomic_file.h>
#include <meshblend/postprocess/solution_output.h>

#include <sstream>

namespace meshblend
{
  namespace Postprocess
  {
    template <int dim>
    void
    write_vtu(const dealii::Triangulation<dim>      &triangulation,
              const Spaces::ApproximationSpace<dim> &space,
              const dealii::Vector<double>          &coefficients,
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
      dealii::Vector<double>        u(dof_handler.n_dofs()), error;
      if (exact)
        error.reinit(dof_handler.n_dofs());
      dealii::Vector<float>      material(triangulation.n_active_cells());
      Spaces::CellShapeData<dim> data;
      std::vector<dealii::types::global_dof_index> dg_dofs(
        fe.n_dofs_per_cell());
      for (const auto &cell : dof_handler.active_cell_iterators())
        {
          const typename dealii::Triangulation<dim>::active_cell_iterator
            tria_cell(&triangulation, cell->level(), cell->index());
          space.reinit(tria_cell, points, data);
          cell->get_dof_indices(dg_dofs);
          for (unsigned int q = 0; q < data.n_points(); ++q)
            {
              double value = 0;
              for (unsigned int i = 0; i < data.n_dofs(); ++i)
                value += coefficients[data.dofs[i]] * data.value(i, q);
              u[dg_dofs[q]] = value;
              if (exact)
                error[dg_dofs[q]] = value - exact->value(data.points[q]);
            }
          material[cell->active_cell_index()] = cell->material_id();
        }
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
      std::ostringstream vtu;
      data_out.write_vtu(vtu);
      IO::write_file_atomically(filename, vtu.str());
    }



    template <int dim>
    std::vector<PointValue<dim>>
    evaluate_at_points(const dealii::Triangulation<dim>      &triangulation,
                       const Spaces::ApproximationSpace<dim> &space,
                       const dealii::Vector<double>          &coefficients,
                       const std::vector<dealii::Point<dim>> &points)
    {
      std::vector<PointValue<dim>> result;
      Spaces::CellShapeData<dim>   data;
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
          PointValue<dim> v;
          v.point = p;
          for (unsigned int i = 0; i < data.n_dofs(); ++i)
            {
              v.value += coefficients[data.dofs[i]] * data.value(i, 0);
              v.gradient += coefficients[data.dofs[i]] * data.gradient(i, 0);
            }
          result.push_back(v);
        }
      return result;
    }



    template void
    write_vtu(
      const dealii::Triangulation<1> &,
      const Spaces::ApproximationSpace<1> &,
      const dealii::Vector<double> &,
      const dealii::Function<1> *,
      const std::string &,
      unsigned int,
      const std::vector<std::pair<std::string, dealii::Vector<float>>> &);
    template void
    write_vtu(
      const dealii::Triangulation<2> &,
      const Spaces::ApproximationSpace<2> &,
      const dealii::Vector<double> &,
      const dealii::Function<2> *,
      const std::string &,
      unsigned int,
      const std::vector<std::pair<std::string, dealii::Vector<float>>> &);
    template void
    write_vtu(
      const dealii::Triangulation<3> &,
      const Spaces::ApproximationSpace<3> &,
      const dealii::Vector<double> &,
      const dealii::Function<3> *,
      const std::string &,
      unsigned int,
      const std::vector<std::pair<std::string, dealii::Vector<float>>> &);
    template std::vector<PointValue<1>>
    evaluate_at_points(const dealii::Triangulation<1> &,
                       const Spaces::ApproximationSpace<1> &,
                       const dealii::Vector<double> &,
                       const std::vector<dealii::Point<1>> &);
    template std::vector<PointValue<2>>
    evaluate_at_points(const dealii::Triangulation<2> &,
                       const Spaces::ApproximationSpace<2> &,
                       const dealii::Vector<double> &,
                       const std::vector<dealii::Point<2>> &);
    template std::vector<PointValue<3>>
    evaluate_at_points(const dealii::Triangulation<3> &,
                       const Spaces::ApproximationSpace<3> &,
                       const dealii::Vector<double> &,
                       const std::vector<dealii::Point<3>> &);
  } // namespace Postprocess
} // namespace meshblend
