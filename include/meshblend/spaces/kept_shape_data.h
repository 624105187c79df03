#ifndef meshblend_spaces_kept_shape_data_h
#define meshblend_spaces_kept_shape_data_h

#include <deal.II/base/config.h>

#include <meshblend/spaces/cell_shape_data.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

namespace meshblend
{
  namespace Spaces
  {
    /**
     * The shape data of the cells of one pass, kept for a second pass over
     * the same cells and points: VCI's pass and the assembly after it ask
     * for the very same points, and evaluating the meshfree functions
     * there is most of either pass. Bounded: once the byte limit is
     * reached further cells are not kept, and a pass that finds no data
     * for a cell evaluates them again.
     *
     * The data are copied into large blocks, not kept as one object per
     * cell: a block is asked for in 2 MiB pages where the system offers
     * them (transparent huge pages), since first touching fresh memory page
     * by page cost as much as evaluating the functions (measured under
     * this machine's virtualisation).
     *
     * put() and get() may run on many threads at once for different cells
     * (the WorkStream passes visit each cell once); start() and clear()
     * must not run during a pass.
     */
    template <int dim>
    class KeptShapeData
    {
    public:
      KeptShapeData() = default;
      ~KeptShapeData();
      KeptShapeData(const KeptShapeData &) = delete;
      KeptShapeData &
      operator=(const KeptShapeData &) = delete;

      /// Makes room for @p n_cells cells (by active cell index) and keeps
      /// data of at most @p byte_limit bytes in all; 0 keeps nothing.
      void
      start(unsigned int n_cells, std::size_t byte_limit);

      /// Frees every kept cell and keeps nothing more.
      void
      clear();

      /// Whether start() asked for anything to be kept.
      bool
      active() const
      {
        return limit > 0;
      }

      /// Copies the kept data of cell @p cell_index into @p data; false if
      /// that cell has none.
      bool
      get(unsigned int cell_index, CellShapeData<dim> &data) const;

      /// Keeps a copy of @p data for cell @p cell_index if it fits within
      /// the limit.
      void
      put(unsigned int cell_index, const CellShapeData<dim> &data);

      /// The bytes kept.
      std::size_t
      bytes() const
      {
        return used;
      }

      /// The bytes one cell's @p data take when kept.
      static std::size_t
      bytes_of(const CellShapeData<dim> &data);

    private:
      /// Where a cell's data are, and their sizes.
      struct Record
      {
        char         *start  = nullptr;
        std::uint32_t n_dofs = 0, n_points = 0, n_normals = 0, n_hessians = 0;
      };
      /// @p bytes of room in the current block, or in a new one; nullptr
      /// beyond the limit.
      char *
      reserve(std::size_t bytes);

      std::vector<Record> records;
      std::vector<char *> blocks;
      std::size_t         limit = 0, used = 0, block_used = 0;
      std::mutex          mutex;
    };
  } // namespace Spaces
} // namespace meshblend

#endif
