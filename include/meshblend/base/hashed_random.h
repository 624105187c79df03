#ifndef meshblend_base_hashed_random_h
#define meshblend_base_hashed_random_h

#include <deal.II/base/config.h>

#include <deal.II/base/point.h>

#include <cstdint>
#include <cstring>

namespace meshblend
{
  namespace Base
  {
    /**
     * A pseudo-random number in [-1, 1) that depends on @p name only
     * (SplitMix64 of it). Drawn per name rather than from a sequence, a
     * quantity gets the same number on every rank and in every numbering,
     * and no rank needs the draws of the others.
     */
    inline double
    uniform_of_name(const std::uint64_t name)
    {
      std::uint64_t z = (name + 12345) * 0x9e3779b97f4a7c15ULL;
      z               = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
      z               = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
      z ^= z >> 31;
      return 2. * static_cast<double>(z >> 11) * 0x1.0p-53 - 1.;
    }

    /**
     * A name for the point @p x, mixed with @p salt: its coordinates in
     * single precision, so that the same point computed on another cell
     * (a last bit apart) gets the same name.
     */
    template <int dim>
    std::uint64_t
    name_of_point(const dealii::Point<dim> &x, const std::uint64_t salt)
    {
      std::uint64_t name = 0xcbf29ce484222325ULL ^ salt;
      for (unsigned int d = 0; d < dim; ++d)
        {
          const float   coordinate = static_cast<float>(x[d]);
          std::uint32_t bits;
          std::memcpy(&bits, &coordinate, sizeof bits);
          name = (name ^ bits) * 0x100000001b3ULL;
        }
      return name;
    }
  } // namespace Base
} // namespace meshblend

#endif
