// IO::LargeBlocksFromTheSystem: inside it a large block is mapped from the
// system (so freeing it gives the memory back), even where mapping was
// turned off before; after it, the process maps as it did before.

#include <meshblend/io/memory.h>

#include <gtest/gtest.h>

#include <cstdlib>

#if defined(__GLIBC__) && (__GLIBC__ > 2 || __GLIBC_MINOR__ >= 33)
#  include <malloc.h>

using namespace meshblend;

namespace
{
  constexpr std::size_t block_bytes = std::size_t(48) << 20;

  /// Whether a block of block_bytes, never touched, is mapped. (The free
  /// top of the heap, which serves a block before glibc would map it,
  /// goes back to the system first.)
  bool
  large_block_is_mapped()
  {
    malloc_trim(0);
    const std::size_t before = mallinfo2().hblkhd;
    void *volatile block     = std::malloc(block_bytes);
    const bool mapped        = mallinfo2().hblkhd >= before + block_bytes;
    std::free(block);
    return mapped;
  }
} // namespace

TEST(LargeBlocksFromTheSystem, MapsThemEvenWhereMappingWasOff)
{
  mallopt(M_MMAP_MAX, 0); // mapping off, as in meshblend's runs
  ASSERT_FALSE(large_block_is_mapped());
  {
    const IO::LargeBlocksFromTheSystem guard;
    EXPECT_TRUE(large_block_is_mapped());
  }
  EXPECT_FALSE(large_block_is_mapped());
  mallopt(M_MMAP_MAX, 1 << 16); // glibc's default again
}

TEST(LargeBlocksFromTheSystem, LeavesMappingOnWhereItWasOn)
{
  mallopt(M_MMAP_MAX, 1 << 16);
  ASSERT_TRUE(large_block_is_mapped());
  {
    const IO::LargeBlocksFromTheSystem guard;
    EXPECT_TRUE(large_block_is_mapped());
  }
  EXPECT_TRUE(large_block_is_mapped());
}
#endif
