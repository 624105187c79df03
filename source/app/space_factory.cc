#include <deal.II/base/exceptions.h>

#include <meshblend/app/methods.h>
#include <meshblend/app/scene_mesh.h>
#include <meshblend/app/space_factory.h>
#include <meshblend/meshfree/kernel.h>
#include <meshblend/spaces/efg_space.h>
#include <meshblend/spaces/fe_space.h>
#include <meshblend/spaces/hybrid_space.h>

namespace meshblend
{
  namespace App
  {
    template <int dim>
    std::unique_ptr<Spaces::ApproximationSpace<dim>>
    make_space(const Scene                                &scene,
               const MethodChoice                         &choice,
               const dealii::Triangulation<dim>           &tria,
               const std::set<dealii::types::boundary_id> &essential)
    {
      const MethodDescription &method = find_method(choice.name);
      Assert(method.space != SpaceKind::collocation,
             dealii::ExcMessage("Collocation builds no space."));
      if (method.space == SpaceKind::fe)
        return std::make_unique<Spaces::FESpace<dim>>(tria, choice.degree);
      Spaces::ParticleSettings particles;
      particles.degree            = choice.degree;
      particles.correction        = method.correction;
      particles.dilation          = scene.method.dilation;
      particles.interior_dilation = scene.method.interior_dilation;
      particles.kernel = Meshfree::kernel_type_from_string(scene.method.kernel);
      particles.shape =
        Meshfree::support_shape_from_string(scene.method.support_shape);
      particles.perturbation        = scene.particles.perturbation;
      particles.seed                = scene.particles.seed;
      particles.perturbation_draws  = scene.particles.perturbation_draws;
      particles.particle_refinement = scene.particles.particle_refinement;
      if (method.space == SpaceKind::hybrid &&
          (!essential.empty() || scene.method.fe_band_at_interfaces))
        {
          Spaces::HybridSettings s;
          static_cast<Spaces::ParticleSettings &>(s) = particles;
          s.n_fe_layers                              = scene.method.fe_layers;
          s.fe_band_width         = scene.method.fe_band_width;
          s.fe_band_at_interfaces = scene.method.fe_band_at_interfaces;
          s.coupling              = method.coupling;
          s.fe_degree             = scene.method.fe_band_degree;
          return std::make_unique<Spaces::HybridSpace<dim>>(tria, essential, s);
        }
      // Without an essential boundary the hybrid has no FE band: it is
      // the pure meshfree space (of its correction).
      Spaces::EFGSettings s;
      static_cast<Spaces::ParticleSettings &>(s) = particles;
      s.mapping_degree                           = choice.degree;
      s.particle_file =
        scene.particles.particle_file.empty()
          ? ""
          : resolve_file(scene, scene.particles.particle_file, "particle file");
      return std::make_unique<Spaces::EFGSpace<dim>>(tria, s);
    }



#define MESHBLEND_INSTANTIATE(dim)                                           \
  template std::unique_ptr<Spaces::ApproximationSpace<dim>> make_space<dim>( \
    const Scene &,                                                           \
    const MethodChoice &,                                                    \
    const dealii::Triangulation<dim> &,                                      \
    const std::set<dealii::types::boundary_id> &);
    MESHBLEND_INSTANTIATE(1)
    MESHBLEND_INSTANTIATE(2)
    MESHBLEND_INSTANTIATE(3)
#undef MESHBLEND_INSTANTIATE
  } // namespace App
} // namespace meshblend
