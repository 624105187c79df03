#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>

#include <deal.II/distributed/tria.h>

#include <meshblend/spaces/hybrid_space.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "test_helpers.h"

using namespace meshblend;

namespace
{
  /// The shape values of @p data at point @p q, sorted: the same functions
  /// at the same point, whatever their numbering.
  std::vector<double>
  sorted_values(const Spaces::CellShapeData<2> &data, const unsigned int q)
  {
    std::vector<double> v(data.values.begin() + q * data.n_dofs(),
                          data.values.begin() + (q + 1) * data.n_dofs());
    std::sort(v.begin(), v.end());
    return v;
  }
} // namespace

// On any number of ranks (ctest runs this on one, and mpi.distributed.
// hybrid_space on three): the hybrid on a distributed mesh gives each own
// cell the zone and the functions of the serial hybrid, has as many FE
// nodes and particles, and its ranks own every DoF once. A band of three
// layers and one of fixed width cross the ranks' borders; both couplings.
TEST(DistributedHybrid, ZonesFunctionsAndOwnedDofsAreTheSerialOnes)
{
  const MPI_Comm                                  comm = MPI_COMM_WORLD;
  dealii::Triangulation<2>                        serial;
  dealii::parallel::distributed::Triangulation<2> mesh(comm);
  test_support::distorted_square_twins(3, 4, serial, mesh);

  for (const auto coupling :
       {Spaces::Coupling::blended, Spaces::Coupling::bridging})
    for (const double width : {0., 0.3})
      {
        Spaces::HybridSettings settings;
        settings.coupling      = coupling;
        settings.n_fe_layers   = 3;
        settings.fe_band_width = width;
        const Spaces::HybridSpace<2> reference(serial, {0}, settings);
        const Spaces::HybridSpace<2> space(mesh, {0}, settings);
        ASSERT_EQ(space.n_dofs(), reference.n_dofs());
        ASSERT_EQ(space.n_fe_dofs(), reference.n_fe_dofs());
        EXPECT_EQ(space.zone_counts(), reference.zone_counts());

        // Every DoF is owned by one rank.
        const auto owned = space.locally_owned_dofs();
        ASSERT_EQ(owned.size(), space.n_dofs());
        std::vector<unsigned int> seen(space.n_dofs(), 0);
        for (const auto &part : dealii::Utilities::MPI::all_gather(
               comm,
               std::vector<dealii::types::global_dof_index>(owned.begin(),
                                                            owned.end())))
          for (const auto i : part)
            ++seen.at(i);
        for (unsigned int i = 0; i < seen.size(); ++i)
          EXPECT_EQ(seen[i], 1u) << "DoF " << i;

        const dealii::QGauss<2>  quadrature(2);
        Spaces::CellShapeData<2> data, serial_data;
        for (const auto &cell : mesh.active_cell_iterators())
          if (cell->is_locally_owned())
            {
              // (p4est numbers the coarse cells its own way, so the serial
              // twin is found by the centre, not by the CellId.)
              const auto twin =
                dealii::GridTools::find_active_cell_around_point(
                  serial, cell->center());
              ASSERT_LT(twin->center().distance(cell->center()), 1e-12);
              ASSERT_EQ(space.zone(cell), reference.zone(twin))
                << "cell " << cell->id().to_string();
              space.reinit(cell, quadrature, data);
              reference.reinit(twin, quadrature, serial_data);
              ASSERT_EQ(data.n_dofs(), serial_data.n_dofs());
              for (const auto dof : data.dofs)
                EXPECT_LT(dof, space.n_dofs());
              for (unsigned int q = 0; q < data.n_points(); ++q)
                {
                  const auto a = sorted_values(data, q);
                  const auto b = sorted_values(serial_data, q);
                  for (unsigned int i = 0; i < a.size(); ++i)
                    EXPECT_NEAR(a[i], b[i], 1e-12)
                      << "cell " << cell->id().to_string() << ", point " << q;
                }
            }
      }
}
