#ifndef meshblend_meshfree_particle_cloud_h
#define meshblend_meshfree_particle_cloud_h

#include <deal.II/base/config.h>

#include <deal.II/base/bounding_box.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <vector>

namespace meshblend
{
  namespace Meshfree
  {
    /**
     * Particles: positions x_j, support half-widths r_j (one per direction;
     * equal for a round support) and nodal volumes V_j (used by RKPM and SPH).
     * A plain container; it knows no mesh.
     */
    template <int dim>
    class ParticleCloud
    {
    public:
      ParticleCloud() = default;

      /// Adds a particle with an isotropic support radius; returns its index.
      unsigned int
      add(const dealii::Point<dim> &position, double radius, double volume = 1);
      /// Adds a particle with per-direction half-widths; returns its index.
      unsigned int
      add(const dealii::Point<dim>     &position,
          const dealii::Tensor<1, dim> &radii,
          double                        volume = 1);

      unsigned int
      size() const
      {
        return positions.size();
      }
      const dealii::Point<dim> &
      position(unsigned int j) const
      {
        return positions[j];
      }
      const dealii::Tensor<1, dim> &
      radii(unsigned int j) const
      {
        return support_radii[j];
      }
      double
      volume(unsigned int j) const
      {
        return volumes[j];
      }
      void
      set_volume(unsigned int j, double v)
      {
        volumes[j] = v;
      }
      /// Scales the support half-widths of particle @p j by @p factor.
      void
      scale_support(unsigned int j, double factor)
      {
        support_radii[j] *= factor;
      }
      /// The largest half-width over all particles and directions.
      double
      max_radius() const;
      /// The axis-aligned box that contains the support of particle @p j.
      dealii::BoundingBox<dim>
      support_box(unsigned int j) const;

      /**
       * A lattice of (n_0 + 1) x ... particles on the box [lower, upper],
       * support radius dilation * spacing (per direction), volume the lattice
       * cell (halved on faces), optionally perturbed by up to
       * perturbation * spacing in each direction with a seeded generator.
       */
      static ParticleCloud<dim>
      lattice(const dealii::Point<dim>            &lower,
              const dealii::Point<dim>            &upper,
              const std::array<unsigned int, dim> &n_intervals,
              double                               dilation,
              double                               perturbation = 0,
              unsigned int                         seed         = 1);

    private:
      std::vector<dealii::Point<dim>>     positions;
      std::vector<dealii::Tensor<1, dim>> support_radii;
      std::vector<double>                 volumes;
    };
  } // namespace Meshfree
} // namespace meshblend

#endif
