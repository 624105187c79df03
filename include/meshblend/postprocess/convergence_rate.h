#ifndef meshblend_postprocess_convergence_rate_h
#define meshblend_postprocess_convergence_rate_h

#include <vector>

namespace meshblend
{
  namespace Postprocess
  {
    /**
     * The least-squares slope of log(error) against log(h) over the last
     * @p n_last levels (the finest ones), the rate that verification tests
     * assert on: fitting several levels is less noisy than one ratio.
     */
    double
    fitted_rate(const std::vector<double> &h,
                const std::vector<double> &error,
                unsigned int               n_last = 3);

    /**
     * The mean cell size n_cells^(-1/dim) (up to the fixed factor
     * |Omega|^(1/dim)), the h that rates are fitted against. Under uniform
     * refinement it halves exactly, where the largest cell diameter of a
     * mesh with curved or unstructured cells does not (on the plate with a
     * hole it shrinks by 1.91, then 1.96), which would inflate every rate by
     * the same few per cent.
     */
    double
    mean_cell_size(unsigned int n_cells, unsigned int dim);
  } // namespace Postprocess
} // namespace meshblend

#endif
