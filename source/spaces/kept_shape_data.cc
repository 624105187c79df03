#include <deal.II/base/exceptions.h>

#include <meshblend/spaces/kept_shape_data.h>

#include <cstdlib>
#include <cstring>

#ifdef __linux__
#  include <sys/mman.h>
#endif

namespace meshblend
{
  namespace Spaces
  {
    namespace
    {
      /// The size of one block, a multiple of the 2 MiB huge page.
      constexpr std::size_t block_bytes = std::size_t(64) << 20;
      constexpr std::size_t huge_page   = std::size_t(2) << 20;

      /// Copies @p n elements from @p from to @p to and advances @p to.
      template <typename T>
      void
      write(char *&to, const T *from, const std::size_t n)
      {
        if (n > 0)
          std::memcpy(to, from, n * sizeof(T));
        to += n * sizeof(T);
      }

      /// Sizes @p v to @p n elements read from @p from, and advances it.
      template <typename T>
      void
      read(const char *&from, std::vector<T> &v, const std::size_t n)
      {
        v.resize(n);
        if (n > 0)
          std::memcpy(static_cast<void *>(v.data()), from, n * sizeof(T));
        from += n * sizeof(T);
      }
    } // namespace



    template <int dim>
    KeptShapeData<dim>::~KeptShapeData()
    {
      clear();
    }



    template <int dim>
    void
    KeptShapeData<dim>::start(const unsigned int n_cells,
                              const std::size_t  byte_limit)
    {
      clear();
      limit = byte_limit;
      if (limit > 0)
        records.resize(n_cells);
    }



    template <int dim>
    void
    KeptShapeData<dim>::clear()
    {
      for (char *block : blocks)
        std::free(block);
      std::vector<char *>().swap(blocks);
      std::vector<Record>().swap(records);
      limit      = 0;
      used       = 0;
      block_used = block_bytes;
    }



    template <int dim>
    char *
    KeptShapeData<dim>::reserve(const std::size_t bytes)
    {
      const std::lock_guard<std::mutex> lock(mutex);
      if (used + bytes > limit || bytes > block_bytes)
        return nullptr;
      if (blocks.empty() || block_used + bytes > block_bytes)
        {
          void *block = std::aligned_alloc(huge_page, block_bytes);
          AssertThrow(block,
                      dealii::ExcMessage(
                        "Could not allocate memory to keep shape data; "
                        "lower Solver/Kept shape data MiB."));
#ifdef __linux__
          madvise(block, block_bytes, MADV_HUGEPAGE);
#endif
          blocks.push_back(static_cast<char *>(block));
          block_used = 0;
        }
      char *start = blocks.back() + block_used;
      block_used += bytes;
      used += bytes;
      return start;
    }



    template <int dim>
    bool
    KeptShapeData<dim>::get(const unsigned int  cell_index,
                            CellShapeData<dim> &data) const
    {
      if (cell_index >= records.size() || !records[cell_index].start)
        return false;
      const Record &r    = records[cell_index];
      const char   *from = r.start;
      read(from, data.dofs, r.n_dofs);
      read(from, data.points, r.n_points);
      read(from, data.JxW, r.n_points);
      read(from, data.normals, r.n_normals);
      read(from, data.values, std::size_t(r.n_dofs) * r.n_points);
      read(from, data.gradients, std::size_t(r.n_dofs) * r.n_points);
      read(from, data.hessians, r.n_hessians);
      return true;
    }



    template <int dim>
    void
    KeptShapeData<dim>::put(const unsigned int        cell_index,
                            const CellShapeData<dim> &data)
    {
      if (cell_index >= records.size() || records[cell_index].start)
        return;
      Assert(data.values.size() == data.dofs.size() * data.points.size() &&
               data.gradients.size() == data.values.size() &&
               data.JxW.size() == data.points.size(),
             dealii::ExcInternalError());
      char *to = reserve(bytes_of(data));
      if (!to)
        return;
      Record r;
      r.start      = to;
      r.n_dofs     = data.dofs.size();
      r.n_points   = data.points.size();
      r.n_normals  = data.normals.size();
      r.n_hessians = data.hessians.size();
      write(to, data.dofs.data(), data.dofs.size());
      write(to, data.points.data(), data.points.size());
      write(to, data.JxW.data(), data.JxW.size());
      write(to, data.normals.data(), data.normals.size());
      write(to, data.values.data(), data.values.size());
      write(to, data.gradients.data(), data.gradients.size());
      write(to, data.hessians.data(), data.hessians.size());
      records[cell_index] = r;
    }



    template <int dim>
    std::size_t
    KeptShapeData<dim>::bytes_of(const CellShapeData<dim> &data)
    {
      return data.dofs.size() * sizeof(data.dofs[0]) +
             data.points.size() * sizeof(dealii::Point<dim>) +
             data.JxW.size() * sizeof(double) +
             data.normals.size() * sizeof(dealii::Tensor<1, dim>) +
             data.values.size() * sizeof(double) +
             data.gradients.size() * sizeof(dealii::Tensor<1, dim>) +
             data.hessians.size() * sizeof(dealii::Tensor<2, dim>);
    }



    template class KeptShapeData<1>;
    template class KeptShapeData<2>;
    template class KeptShapeData<3>;
  } // namespace Spaces
} // namespace meshblend
