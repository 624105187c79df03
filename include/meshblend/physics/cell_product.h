#ifndef meshblend_physics_cell_product_h
#define meshblend_physics_cell_product_h

#include <meshblend/meshfree/batched_products.h>

#include <cstddef>
#include <vector>

namespace meshblend
{
  namespace Physics
  {
    /**
     * The operands of a cell matrix formed as one product out = T G in the
     * vectorized unit (Meshfree::BatchedProducts::combine): T n_rows x m,
     * G m x n with its rows padded by zeros to whole blocks, out[r * n_pad
     * + k]. A thread's scratch keeps one, so that no cell allocates; the
     * diffusion and elasticity cell matrices fill T and G their own way.
     */
    struct CellProduct
    {
      std::vector<double> T, G, out;
      std::size_t         n_rows = 0, m = 0, n_pad = 0;

      /// Sizes T and out, and zeroes G (its padding must stay zero).
      void
      reinit(const std::size_t rows,
             const std::size_t inner,
             const std::size_t n)
      {
        constexpr std::size_t block = Meshfree::BatchedProducts::row_block;
        n_rows                      = rows;
        m                           = inner;
        n_pad                       = (n + block - 1) / block * block;
        T.resize(n_rows * m);
        G.assign(m * n_pad, 0.);
        out.resize(n_rows * n_pad);
      }

      /// out = T G (nothing where T has no rows).
      void
      multiply()
      {
        if (n_rows > 0)
          Meshfree::BatchedProducts::combine(
            n_rows, m, n_pad, T.data(), G.data(), out.data());
      }
    };
  } // namespace Physics
} // namespace meshblend

#endif
