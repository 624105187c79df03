#include <deal.II/base/exceptions.h>

#include <meshblend/app/equations.h>
#include <meshblend/app/methods.h>

#include <algorithm>

namespace meshblend
{
  namespace App
  {
    namespace
    {
      using Boundary::DirichletMethod;
      using Meshfree::Correction;

      // "steady": every steady equation of the equation table.
      const std::vector<std::string> steady{"steady"};
      const std::vector<std::string> all{"steady", "wave"};
      const std::vector<std::string> wave{"wave"};

      std::vector<MethodDescription>
      make_table()
      {
        using S = SpaceKind;
        using C = Correction;
        using D = DirichletMethod;
        using B = Spaces::Coupling;
        // One row per method: name, space, correction, Dirichlet treatment,
        // smoothed, twin (the unsmoothed method), equations, lowest and
        // highest degree, label suffix, and its line in --help (empty:
        // described by the row above).
        // clang-format off
        return {
          {"fem", S::fe, C::mls, D::constraints, false, "", all, 1, 3, "",
           "fem: FE_Q(p) with Dirichlet data as constraints."},
          {"efg-nitsche", S::efg, C::mls, D::nitsche, false, "", steady, 1, 2, "-nitsche",
           "efg-nitsche, efg-penalty, efg-lagrange: pure element-free "
           "Galerkin (MLS) with Dirichlet data by Nitsche, penalty or "
           "Lagrange multipliers (diffusion only);"},
          {"efg-penalty", S::efg, C::mls, D::penalty, false, "", steady, 1, 2, "-penalty", ""},
          {"efg-lagrange", S::efg, C::mls, D::lagrange, false, "", {"diffusion"}, 1, 2, "-lagrange", ""},
          {"efg-rkpm-nitsche", S::efg, C::rkpm, D::nitsche, false, "", steady, 1, 2, "-nitsche",
           "efg-rkpm-nitsche, efg-rkpm-penalty: the same with RKPM particles "
           "and Nitsche or penalty;"},
          {"efg-rkpm-penalty", S::efg, C::rkpm, D::penalty, false, "", steady, 1, 2, "-penalty", ""},
          {"hybrid", S::hybrid, C::mls, D::constraints, false, "", all, 1, 2, "",
           "hybrid: FE band at the Dirichlet boundary and MLS particles "
           "inside;"},
          {"hybrid-rkpm", S::hybrid, C::rkpm, D::constraints, false, "", all, 1, 2, "",
           "hybrid-rkpm: the same with RKPM;"},
          {"hybrid-bridging", S::hybrid, C::mls, D::constraints, false, "", all, 1, 2, "",
           "hybrid-bridging, hybrid-bridging-rkpm: the FE band with "
           "bridging-scale enrichment (Wagner & Liu 2001): MLS or RKPM "
           "particles everywhere, their FE interpolant subtracted in the "
           "band, Dirichlet data exact at the FE nodes.", B::bridging},
          {"hybrid-bridging-rkpm", S::hybrid, C::rkpm, D::constraints, false, "", all, 1, 2, "", "", B::bridging},
          {"hybrid-smoothed", S::hybrid, C::mls, D::constraints, true, "hybrid", wave, 1, 2, "-smoothed",
           "For waves also collocation (1D strong form, degree 2) and "
           "collocation-smoothed / hybrid-smoothed (with conservative "
           "smoothing)."},
          {"collocation", S::collocation, C::mls, D::constraints, false, "", wave, 2, 2, "", ""},
          {"collocation-smoothed", S::collocation, C::mls, D::constraints, true, "collocation", wave, 2, 2, "-smoothed", ""}};
        // clang-format on
      }

      /// The names of the methods that Problem/Equation = @p equation
      /// accepts, as "a, b and c".
      std::string
      names_for(const std::string &equation)
      {
        std::vector<std::string> names;
        for (const auto &m : method_table())
          if (m.accepts(equation))
            names.push_back(m.name);
        std::string text;
        for (unsigned int i = 0; i < names.size(); ++i)
          text += (i == 0                  ? ""
                   : i + 1 == names.size() ? " and "
                                           : ", ") +
                  names[i];
        return text;
      }
    } // namespace



    bool
    MethodDescription::accepts(const std::string &equation) const
    {
      const auto listed = [this](const std::string &name) {
        return std::find(equations.begin(), equations.end(), name) !=
               equations.end();
      };
      return listed(equation) ||
             (listed("steady") && find_equation(equation).is_steady());
    }



    const std::vector<MethodDescription> &
    method_table()
    {
      static const std::vector<MethodDescription> table = make_table();
      return table;
    }



    const MethodDescription &
    find_method(const std::string &name)
    {
      for (const auto &m : method_table())
        if (m.name == name)
          return m;
      std::string known;
      for (const auto &m : method_table())
        known += (known.empty() ? "" : ", ") + m.name;
      AssertThrow(false,
                  dealii::ExcMessage("Unknown method '" + name +
                                     "'; Method/Compare knows " + known + "."));
      return method_table().front();
    }



    std::string
    method_names()
    {
      // Degrees 1 and 2 pass the pattern for every method, so that a
      // method's own degree range is refused by check_methods() with a
      // message that says what the method runs with.
      std::string names;
      for (const auto &m : method_table())
        {
          names += (names.empty() ? "" : "|") + m.name;
          for (unsigned int p = 1; p <= std::max(2u, m.max_degree); ++p)
            names += "|" + m.name + ":" + std::to_string(p);
        }
      return names;
    }



    std::string
    methods_documentation()
    {
      std::string text =
        "Methods to run on the same mesh, each optionally with ':degree' "
        "(else Degree below).";
      for (const auto &m : method_table())
        if (!m.description.empty())
          text += " " + m.description;
      return text;
    }



    void
    check_methods(
      const std::vector<std::pair<std::string, unsigned int>> &names,
      const std::string                                       &equation,
      const unsigned int                                       dimension,
      const bool                                               vci)
    {
      for (const auto &[name, degree] : names)
        {
          const MethodDescription &m     = find_method(name);
          const std::string        entry = "Method/Compare: '" + name + "'";
          if (!m.accepts(equation))
            {
              AssertThrow(!(m.equations == wave),
                          dealii::ExcMessage(
                            entry + " is a method for Problem/Equation = "
                                    "wave."));
              AssertThrow(equation != "wave",
                          dealii::ExcMessage(
                            entry +
                            " cannot hold a fixed boundary exactly; waves run "
                            "with " +
                            names_for("wave") + "."));
              AssertThrow(m.dirichlet != DirichletMethod::lagrange,
                          dealii::ExcMessage(
                            "Elasticity is implemented with constraints (fem, "
                            "hybrid), nitsche and penalty, not with Lagrange "
                            "multipliers."));
              AssertThrow(false,
                          dealii::ExcMessage(entry +
                                             " does not run for "
                                             "Problem/Equation = " +
                                             equation + "; use " +
                                             names_for(equation) + "."));
            }
          AssertThrow(m.space != SpaceKind::collocation ||
                        (dimension == 1 && degree == 2),
                      dealii::ExcMessage(
                        "Method/Compare: collocation is the 1D string with "
                        "MLS of degree 2 (Problem/Dimension = 1, "
                        "collocation:2)."));
          AssertThrow(degree >= m.min_degree && degree <= m.max_degree,
                      dealii::ExcMessage(
                        entry + " with degree " + std::to_string(degree) +
                        ": particle bases go up to degree 2; use degree 1 or "
                        "2 (degree 3 is available for fem only)."));
          AssertThrow(!vci || m.dirichlet != DirichletMethod::lagrange,
                      dealii::ExcMessage(
                        "Method/VCI = true works with Dirichlet data as "
                        "constraints, penalty or Nitsche, not with '" +
                        name +
                        "'; remove it from Method/Compare or set VCI "
                        "to false."));
        }
    }


    void
    check_band_degree(
      const std::vector<std::pair<std::string, unsigned int>> &names,
      const unsigned int                                       fe_band_degree)
    {
      if (fe_band_degree == 0)
        return;
      for (const auto &[name, degree] : names)
        AssertThrow(
          find_method(name).space != SpaceKind::hybrid ||
            (fe_band_degree >= degree && fe_band_degree <= 2),
          dealii::ExcMessage(
            "Method/Compare: '" + name + ":" + std::to_string(degree) +
            "': the hybrid's FE band degree must lie between "
            "the particles' degree (" +
            std::to_string(degree) + ", the degree it reproduces) and 2; got " +
            std::to_string(fe_band_degree) +
            ". Use Method/FE band degree = 0 for the "
            "method's degree."));
    }



    void
    check_integration_degrees(
      const Physics::IntegrationScheme                         scheme,
      const std::vector<std::pair<std::string, unsigned int>> &names)
    {
      if (scheme == Physics::IntegrationScheme::gauss)
        return;
      for (const auto &[name, degree] : names)
        {
          AssertThrow(!find_method(name).is_meshfree() || degree == 1,
                      dealii::ExcMessage(
                        "Method/Integration = " + Physics::to_string(scheme) +
                        " reproduces linear fields only, but "
                        "Method/Compare has " +
                        name + ":" + std::to_string(degree) +
                        ": use degree 1 or Method/Integration = gauss."));
          // Nodal volumes and smoothing domains cover the cells outside
          // the FE band, but the bridging hybrid has particles inside it.
          AssertThrow(find_method(name).coupling == Spaces::Coupling::blended,
                      dealii::ExcMessage(
                        "Method/Integration = " + Physics::to_string(scheme) +
                        " builds nodal volumes outside the FE band only, "
                        "but " +
                        name +
                        " has particles inside the band too: use "
                        "Method/Integration = gauss for it."));
        }
    }


    std::string
    why_shared_mesh(const MethodDescription     &method,
                    const DistributedConditions &scene)
    {
      if (scene.dimension < 2)
        return "Mesh/Parallel mesh = distributed needs p4est, which meshes "
               "two and three dimensions; this scene is 1D.";
      if (!method.runs_on_distributed_mesh())
        return "Mesh/Parallel mesh = distributed runs FEM, the hybrids and "
               "EFG; " +
               method.name +
               " still needs every cell on every rank (a "
               "shared mesh).";
      // EFG takes its particles from a file in place of the vertices.
      const bool from_file =
        scene.particle_file && method.space == SpaceKind::efg;
      if (method.is_meshfree() && !from_file &&
          scene.vertex_particles_need_shared_mesh)
        return "Mesh/Parallel mesh = distributed places the particles at the "
               "vertices of the mesh or of its refined copy, unperturbed or "
               "perturbed with Particles/Perturbation draws = position, or "
               "(EFG) where a particle file says; a perturbation drawn in "
               "sequence needs the shared mesh (its draws follow the serial "
               "order of all particles, which no rank of a distributed mesh "
               "knows).";
      return "";
    }



    LinearAlgebra::ParallelMesh
    parallel_mesh(const std::string           &setting,
                  const MethodDescription     &method,
                  const DistributedConditions &scene)
    {
      return setting != "shared" && why_shared_mesh(method, scene).empty()
               ? LinearAlgebra::ParallelMesh::distributed
               : LinearAlgebra::ParallelMesh::shared;
    }



    void
    check_parallel_mesh(
      const std::string                                       &setting,
      const std::vector<std::pair<std::string, unsigned int>> &names,
      const DistributedConditions                             &scene)
    {
      if (setting != "distributed")
        return;
      for (const auto &[name, degree] : names)
        {
          const std::string why = why_shared_mesh(find_method(name), scene);
          AssertThrow(why.empty(),
                      dealii::ExcMessage(
                        why +
                        " Set Mesh/Parallel mesh = auto (a distributed mesh "
                        "where it can be, a shared one elsewhere) or "
                        "shared."));
        }
    }



    bool
    holds_the_same_boundary_dofs(
      const std::pair<std::string, unsigned int> &fem,
      const std::pair<std::string, unsigned int> &hybrid,
      const unsigned int                          fe_band_degree)
    {
      return find_method(fem.first).space == SpaceKind::fe &&
             find_method(hybrid.first).space == SpaceKind::hybrid &&
             fem.second ==
               (fe_band_degree > 0 ? fe_band_degree : hybrid.second);
    }
  } // namespace App
} // namespace meshblend
