#include <meshblend/spaces/kept_shape_data.h>

#include <thread>

#include "test_helpers.h"

using namespace meshblend;
using Spaces::CellShapeData;
using Spaces::KeptShapeData;

namespace
{
  /// Shape data whose every number tells which cell it belongs to.
  CellShapeData<2>
  cell_data(const unsigned int cell, const bool with_hessians)
  {
    CellShapeData<2> d;
    d.resize(3 + cell % 4, 2 + cell % 3);
    for (unsigned int i = 0; i < d.n_dofs(); ++i)
      d.dofs[i] = 1000 * cell + i;
    for (unsigned int q = 0; q < d.n_points(); ++q)
      {
        d.points[q] = dealii::Point<2>(cell, q);
        d.JxW[q]    = 0.5 * cell + q;
      }
    for (unsigned int k = 0; k < d.values.size(); ++k)
      {
        d.values[k]    = cell + 1e-3 * k;
        d.gradients[k] = dealii::Tensor<1, 2>({-double(cell), 1. * k});
      }
    if (with_hessians)
      d.hessians.assign(d.values.size(),
                        dealii::unit_symmetric_tensor<2>() * cell);
    return d;
  }

  void
  expect_equal(const CellShapeData<2> &a, const CellShapeData<2> &b)
  {
    EXPECT_EQ(a.dofs, b.dofs);
    EXPECT_EQ(a.points, b.points);
    EXPECT_EQ(a.JxW, b.JxW);
    EXPECT_EQ(a.normals, b.normals);
    EXPECT_EQ(a.values, b.values);
    EXPECT_EQ(a.gradients, b.gradients);
    EXPECT_EQ(a.hessians, b.hessians);
  }
} // namespace

// What is put comes back bit for bit, into data that held another cell's
// (larger or smaller) arrays before.
TEST(KeptShapeData, GivesBackWhatWasPut)
{
  KeptShapeData<2> kept;
  EXPECT_FALSE(kept.active());
  kept.start(10, 1 << 20);
  EXPECT_TRUE(kept.active());
  for (unsigned int c = 0; c < 10; ++c)
    kept.put(c, cell_data(c, c % 2 == 1));
  CellShapeData<2> out = cell_data(9, true);
  for (unsigned int c : {3u, 0u, 7u, 2u})
    {
      ASSERT_TRUE(kept.get(c, out));
      expect_equal(out, cell_data(c, c % 2 == 1));
    }
  kept.clear();
  EXPECT_FALSE(kept.active());
  EXPECT_FALSE(kept.get(3, out));
  EXPECT_EQ(kept.bytes(), 0u);
}

// The limit holds: cells beyond it are not kept (get says so, and the
// caller evaluates them again), also when threads put at once.
TEST(KeptShapeData, KeepsNoMoreThanTheLimit)
{
  const std::size_t one   = KeptShapeData<2>::bytes_of(cell_data(0, false));
  const std::size_t limit = 5 * one + one / 2;
  KeptShapeData<2>  kept;
  kept.start(8, limit);
  for (unsigned int k = 0; k < 4; ++k)
    kept.put(2, cell_data(0, false));
  EXPECT_EQ(kept.bytes(), one); // a second put of a cell keeps nothing

  kept.start(400, limit);
  std::vector<std::thread> threads;
  for (unsigned int t = 0; t < 4; ++t)
    threads.emplace_back([&kept, t]() {
      for (unsigned int c = t; c < 400; c += 4)
        kept.put(c, cell_data(0, false));
    });
  for (auto &t : threads)
    t.join();
  EXPECT_LE(kept.bytes(), limit);
  unsigned int     n_kept = 0;
  CellShapeData<2> out;
  for (unsigned int c = 0; c < 400; ++c)
    if (kept.get(c, out))
      {
        ++n_kept;
        expect_equal(out, cell_data(0, false));
      }
  EXPECT_EQ(n_kept, 5u);
  EXPECT_EQ(kept.bytes(), 5 * one);
}
