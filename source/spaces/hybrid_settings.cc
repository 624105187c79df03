#include <deal.II/base/exceptions.h>

#include <meshblend/io/mesh_reader.h>
#include <meshblend/spaces/efg_space.h>
#include <meshblend/spaces/hybrid_space.h>

#include <string>

namespace meshblend
{
  namespace Spaces
  {
    // The settings the hybrid refuses, apart from the rest of its setup.

    template <int dim>
    void
    HybridSpace<dim>::check_settings(
      const dealii::Triangulation<dim> &triangulation)
    {
      AssertThrow(settings.degree == 1 || settings.degree == 2,
                  dealii::ExcMessage("The hybrid space is built for degree 1 "
                                     "(Q1 + linear particles) or 2 (Q2 + "
                                     "quadratic particles); got " +
                                     std::to_string(settings.degree) + "."));
      AssertThrow(
        settings.fe_degree == 0 ||
          (settings.fe_degree >= settings.degree && settings.fe_degree <= 2),
        dealii::ExcMessage("The hybrid's FE band degree must lie between the "
                           "particles' degree (" +
                           std::to_string(settings.degree) +
                           ", the degree it reproduces) and 2; got " +
                           std::to_string(settings.fe_degree) +
                           ". Use Method/FE band degree = 0 for the method's "
                           "degree."));
      AssertThrow(settings.n_fe_layers >= 1,
                  dealii::ExcMessage("The hybrid needs at least one layer of "
                                     "FE cells along the essential boundary."));
      AssertThrow(settings.fe_band_width >= 0,
                  dealii::ExcMessage("The FE band width must be >= 0 (0: "
                                     "the band is the FE layers only)."));
      AssertThrow(settings.perturbation >= 0 && settings.perturbation < 0.5,
                  dealii::ExcMessage(
                    "The particle perturbation must lie in [0, 0.5) of the "
                    "spacing (got " +
                    std::to_string(settings.perturbation) + ")."));
      AssertThrow(!essential_ids.empty(),
                  dealii::ExcMessage(
                    "The hybrid space places its FE band along the essential "
                    "(Dirichlet) boundary, but none is given; without one, "
                    "use the pure EFG space."));
      IO::check_boundary_ids(triangulation,
                             essential_ids,
                             "The hybrid's essential boundary ids");
      if (settings.dilation <= 0)
        settings.dilation = EFGSpace<dim>::default_dilation(settings.degree);
      AssertThrow(settings.dilation >= 1.0,
                  dealii::ExcMessage(
                    "The hybrid's support dilation must be at least 1 (got " +
                    std::to_string(settings.dilation) +
                    "): a smaller support does not reach the neighbouring "
                    "particles, and the moment matrices are singular. Use "
                    "Method/Dilation >= 1, or 0 for the default of the "
                    "degree (" +
                    std::to_string(
                      EFGSpace<dim>::default_dilation(settings.degree)) +
                    ")."));
      if (settings.interior_dilation > 0)
        {
          AssertThrow(!distributed,
                      dealii::ExcMessage(
                        "Method/Interior dilation needs the shared mesh: on "
                        "a distributed one a rank does not see every "
                        "transition cell its particles' supports may reach. "
                        "Set Method/Interior dilation = 0, or Mesh/Parallel "
                        "mesh = shared."));
          AssertThrow(settings.interior_dilation >= 1.0 &&
                        settings.interior_dilation <= settings.dilation,
                      dealii::ExcMessage(
                        "Method/Interior dilation must lie between 1 and "
                        "Method/Dilation (" +
                        std::to_string(settings.dilation) +
                        "), or be 0 for the same support everywhere."));
        }
    }



    template void
    HybridSpace<1>::check_settings(const dealii::Triangulation<1> &);
    template void
    HybridSpace<2>::check_settings(const dealii::Triangulation<2> &);
    template void
    HybridSpace<3>::check_settings(const dealii::Triangulation<3> &);
  } // namespace Spaces
} // namespace meshblend
