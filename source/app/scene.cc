#include <deal.II/base/exceptions.h>
#include <deal.II/base/patterns.h>
#include <deal.II/base/utilities.h>

#include <meshblend/app/equations.h>
#include <meshblend/app/method_comparison.h>
#include <meshblend/app/methods.h>
#include <meshblend/app/scene.h>
#include <meshblend/app/unused_entries.h>
#include <meshblend/io/error_message.h>
#include <meshblend/io/parameters.h>
#include <meshblend/meshfree/kernel.h>

#include <algorithm>
#include <climits>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <sstream>

namespace meshblend
{
  namespace App
  {
    void
    Scene::declare_parameters(dealii::ParameterHandler &prm)
    {
      using namespace dealii::Patterns;
      using IO::declare;
      const Scene defaults;
      prm.enter_subsection("Problem");
      declare(prm,
              "Dimension",
              IO::parameter_text(defaults.dimension),
              Integer(1, 3),
              "Space dimension of the mesh and the problem.");
      declare(prm,
              "Title",
              defaults.title,
              Anything(),
              "A name for the scene, printed above its tables.");
      declare(prm,
              "Equation",
              defaults.equation,
              Selection(equation_names()),
              equations_documentation());
      prm.leave_subsection();
      IO::MeshParameters::declare_parameters(prm);
      Physics::DiffusionParameters::declare_parameters(prm);
      Physics::ElasticityParameters::declare_parameters(prm);
      Physics::WaveParameters::declare_parameters(prm);
      Spaces::ParticleLayout::declare_parameters(prm);
      MethodParameters::declare_parameters(prm);
      Boundary::WeakDirichletSettings::declare_parameters(prm);
      LinearAlgebra::SolverSettings::declare_parameters(prm);
      OutputParameters::declare_parameters(prm);
      ExpectationParameters::declare_parameters(prm);
    }



    void
    Scene::parse_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Problem");
      dimension = prm.get_integer("Dimension");
      title     = prm.get("Title");
      equation  = prm.get("Equation");
      prm.leave_subsection();
      mesh.parse_parameters(prm);
      diffusion.parse_parameters(prm);
      elasticity.parse_parameters(prm);
      wave.parse_parameters(prm);
      particles.parse_parameters(prm);
      method.parse_parameters(prm);
      weak_dirichlet.parse_parameters(prm);
      solver.parse_parameters(prm);
      output.parse_parameters(prm);
      expectations.parse_parameters(prm);
    }



    DistributedConditions
    Scene::distributed_conditions() const
    {
      DistributedConditions conditions;
      conditions.equation      = equation;
      conditions.dimension     = dimension;
      conditions.particle_file = !particles.particle_file.empty();
      conditions.vertex_particles_need_shared_mesh =
        particles.perturbation > 0 &&
        particles.perturbation_draws == Spaces::PerturbationDraws::sequence;
      return conditions;
    }



    void
    Scene::check_expected_pairs() const
    {
      // Before any work: an expectation that compares two methods needs
      // both in Method/Compare.
      check_comparison_names(*this);
      if (!expectations.hybrid_boundary_equals_fem)
        return;
      bool        found = false;
      std::string compared;
      for (const auto &fem : method.methods)
        {
          compared += (compared.empty() ? "" : ", ") + fem.name + ":" +
                      std::to_string(fem.degree);
          for (const auto &hybrid : method.methods)
            found = found ||
                    holds_the_same_boundary_dofs({fem.name, fem.degree},
                                                 {hybrid.name, hybrid.degree},
                                                 method.fe_band_degree);
        }
      AssertThrow(found,
                  dealii::ExcMessage(
                    "Expectations/Hybrid boundary equals FEM compares the "
                    "boundary error of fem and a hybrid of the same degree, "
                    "but Method/Compare (" +
                    compared +
                    ") has no such pair: add one (e.g. fem:1, hybrid:1) or "
                    "set the expectation to false."));
    }



    namespace
    {
      /// The elasticity entries, and those that need elasticity.
      void
      check_elasticity(const std::string                   &equation,
                       const Physics::ElasticityParameters &elasticity,
                       const unsigned int                   dimension,
                       const Physics::IntegrationScheme     integration,
                       const double                         max_locking_growth)
      {
        AssertThrow(max_locking_growth < 0 ||
                      (equation == "elasticity" &&
                       elasticity.poisson_sweep.size() >= 2),
                    dealii::ExcMessage(
                      "Expectations/Max locking growth compares the errors "
                      "along a Poisson ratio sweep: it needs Problem/Equation "
                      "= elasticity and Elasticity/Poisson ratio sweep with "
                      "two values or more."));
        if (equation != "elasticity")
          return;
        elasticity.check(dimension, integration);
      }


      /// The expectations on probes and rates, against what the scene has.
      void
      check_probe_and_rate_expectations(const Scene &scene)
      {
        AssertThrow(scene.expectations.max_probe_error < 0 ||
                      ((!scene.diffusion.exact_solution.empty() ||
                        !scene.elasticity.exact_displacement.empty()) &&
                       (!scene.output.probe_points.empty() ||
                        !scene.output.probe_file.empty())),
                    dealii::ExcMessage(
                      "Expectations/Max probe error needs an exact solution "
                      "and probe points (Output/Probe points or Probe file)."));
        AssertThrow(
          (scene.expectations.max_probe_stress_error < 0 &&
           scene.expectations.min_probe_stress_rate < 0) ||
            (scene.equation == "elasticity" &&
             !scene.elasticity.exact_displacement.empty() &&
             (!scene.output.probe_points.empty() ||
              !scene.output.probe_file.empty())),
          dealii::ExcMessage(
            "Expectations/Max probe stress error and Min probe stress "
            "rate need Problem/Equation = elasticity, an "
            "Elasticity/Exact displacement and probe points "
            "(Output/Probe points or Probe file)."));
        AssertThrow(scene.mesh.refinements >= 2 ||
                      (scene.expectations.expected_l2_rate < 0 &&
                       scene.expectations.expected_h1_rate < 0 &&
                       !scene.expectations.optimal_rates &&
                       scene.expectations.min_l2_rate < 0 &&
                       scene.expectations.min_h1_rate < 0 &&
                       scene.expectations.min_probe_stress_rate < 0),
                    dealii::ExcMessage(
                      "Expectations on rates need Mesh/Refinements >= 2."));
      }
    } // namespace



    void
    Scene::check() const
    {
      check_elasticity(equation,
                       elasticity,
                       dimension,
                       method.integration.scheme,
                       expectations.max_locking_growth);
      {
        std::vector<std::pair<std::string, unsigned int>> names;
        for (const auto &m : method.methods)
          names.emplace_back(m.name, m.degree);
        check_methods(names, equation, dimension, method.vci);
        check_integration_degrees(method.integration.scheme, names);
        check_band_degree(names, method.fe_band_degree);
        check_parallel_mesh(mesh.parallel_mesh,
                            names,
                            distributed_conditions());
      }
      check_expected_pairs();
      const bool is_wave = equation == "wave";
      if (is_wave)
        {
          wave.check();
          AssertThrow(diffusion.dirichlet_data.empty() ||
                        diffusion.dirichlet_data == "0",
                      dealii::ExcMessage(
                        "Waves hold their fixed parts at u = 0: leave "
                        "Equation/Dirichlet data empty or 0."));
          AssertThrow((expectations.min_time_rate < 0 &&
                       expectations.expected_time_rate < 0) ||
                        wave.time_refinements >= 2,
                      dealii::ExcMessage("Expectations/Min time rate needs "
                                         "Wave/Time refinements >= 2."));
          AssertThrow(!expectations.smoothing_reduces_oscillation ||
                        (!wave.profile_times.empty() && dimension == 1),
                      dealii::ExcMessage(
                        "Expectations/Smoothing reduces oscillation needs "
                        "Wave/Profile times of a 1D string."));
          AssertThrow((expectations.min_l2_rate < 0 &&
                       expectations.max_l2_error < 0) ||
                        !wave.wave_exact.empty(),
                      dealii::ExcMessage("Expectations on L2 errors of a "
                                         "wave need Wave/Exact solution."));
        }
      else
        AssertThrow(expectations.min_time_rate < 0 &&
                      expectations.expected_time_rate < 0 &&
                      expectations.max_energy_drift < 0,
                    dealii::ExcMessage(
                      "Expectations/Time rate, Min time rate and Max energy "
                      "drift are "
                      "for Problem/Equation = wave."));
      AssertThrow(equation == "elasticity" || is_wave ||
                    !(diffusion.dirichlet_ids.empty() &&
                      diffusion.exact_solution.empty() &&
                      diffusion.right_hand_side == "0"),
                  dealii::ExcMessage(
                    "The scene has no Dirichlet boundary, no right-hand side "
                    "and no exact solution: there is nothing to solve."));
      AssertThrow(is_wave || diffusion.dirichlet_ids.empty() ||
                    !diffusion.exact_solution.empty() ||
                    !diffusion.dirichlet_data.empty(),
                  dealii::ExcMessage(
                    "Equation/Dirichlet boundary ids are given but neither "
                    "Equation/Dirichlet data nor Equation/Exact solution: set "
                    "one of them."));
      for (const auto id : diffusion.dirichlet_ids)
        AssertThrow(
          diffusion.neumann_ids.count(id) == 0,
          dealii::ExcMessage(
            "Boundary id " + std::to_string(id) +
            " is both in Equation/Dirichlet boundary ids and in "
            "Equation/Neumann boundary ids; give it to one of them."));
      diffusion.check();
      mesh.check(dimension);
      for (const auto &p : output.probe_points)
        AssertThrow(p.size() == dimension,
                    dealii::ExcMessage(
                      "Output/Probe points: every point needs " +
                      std::to_string(dimension) +
                      " coordinates (Problem/"
                      "Dimension); separate points with ';'."));
      check_probe_and_rate_expectations(*this);
    }


    namespace
    {
      /// Whether any method of Method/Compare satisfies @p predicate.
      template <typename Predicate>
      bool
      any_method(const Scene &scene, const Predicate &predicate)
      {
        for (const auto &m : scene.method.methods)
          if (predicate(find_method(m.name)))
            return true;
        return false;
      }
    } // namespace



    void
    Scene::check_entries_apply(dealii::ParameterHandler &prm) const
    {
      const bool is_wave   = equation == "wave";
      const bool penalty   = any_method(*this, [](const MethodDescription &m) {
        return m.dirichlet == Boundary::DirichletMethod::penalty;
      });
      const bool nitsche   = any_method(*this, [](const MethodDescription &m) {
        return m.dirichlet == Boundary::DirichletMethod::nitsche;
      });
      const bool hybrid    = any_method(*this, [](const MethodDescription &m) {
        return m.space == SpaceKind::hybrid;
      });
      const bool particles = any_method(*this, [](const MethodDescription &m) {
        return m.space == SpaceKind::hybrid || m.space == SpaceKind::efg;
      });
      const bool meshfree  = any_method(*this, [](const MethodDescription &m) {
        return m.is_meshfree();
      });
      const std::string compare = " (no method of Method/Compare uses it)";
      const std::vector<EntryRule> rules{
        {"Elasticity",
         {},
         equation == "elasticity",
         " (Problem/Equation is " + equation + ")"},
        {"Wave", {}, is_wave, " (Problem/Equation is " + equation + ")"},
        {"Equation",
         {"Exact solution",
          "Right-hand side",
          "Diffusion coefficient",
          "Reaction coefficient",
          "Neumann data",
          "Diffusion per material",
          "Reaction per material"},
         equation == "diffusion",
         " (Problem/Equation is " + equation + ")"},
        {"Equation",
         // Waves are free (du/dn = 0) on their Neumann parts.
         {"Dirichlet data", "Dirichlet boundary ids", "Neumann boundary ids"},
         equation != "elasticity",
         " (elasticity takes Elasticity/Displacement boundary ids)"},
        {"Solver",
         {},
         !is_wave,
         " (the wave equation factors its mass matrix directly)"},
        {"Method", {"VCI"}, !is_wave, " (not for the wave equation)"},
        {"Solver",
         {"Direct ordering"},
         solver.direct == "mumps",
         " (Solver/Direct solver is " + solver.direct +
           ", which orders by itself)"},
        {"Solver",
         {"Kept shape data MiB"},
         method.vci && !is_wave,
         is_wave ? " (the wave equation has no VCI)"
                 : " (Method/VCI is false)"},
        {"Output",
         {"Accuracy target"},
         output.error_vs_runtime,
         " (Output/Error vs runtime plot is false)"},
        {"Method", {"Dirichlet penalty"}, penalty, compare},
        {"Method", {"Nitsche parameter"}, nitsche, compare},
        {"Method",
         {"FE layers",
          "FE band width",
          "FE band degree",
          "FE band at interfaces",
          "Interior dilation"},
         hybrid,
         compare},
        {"Method",
         {"Dilation", "Kernel", "Support shape", "Integration"},
         meshfree,
         compare},
        {"Method",
         {"Least squares factor"},
         method.integration.scheme ==
           Physics::IntegrationScheme::nodal_least_squares,
         " (Method/Integration is not nodal + least squares)"},
        {"Method",
         {"SCNI stabilisation"},
         method.integration.scheme == Physics::IntegrationScheme::scni,
         " (Method/Integration is not scni)"},
        {"Particles", {}, particles, compare}};

      dealii::ParameterHandler defaults;
      declare_parameters(defaults);
      refuse_unused_entries(prm, defaults, rules);
    }



    namespace
    {
      /// @p text with every byte outside printable ASCII as \xNN.
      std::string
      escaped(const std::string &text)
      {
        std::ostringstream out;
        for (const unsigned char c : text)
          if (c >= 0x20 && c < 0x7f)
            out << c;
          else
            out << "\\x" << std::hex << std::setw(2) << std::setfill('0')
                << static_cast<unsigned int>(c) << std::dec;
        return out.str();
      }



      /// Up to 40 bytes of the line that starts at @p line_start, around
      /// position @p i.
      std::string
      excerpt(const std::string &content,
              const std::size_t  line_start,
              const std::size_t  i)
      {
        const std::size_t start = std::max(line_start, i >= 20 ? i - 20 : 0);
        const std::size_t end   = std::min(content.find('\n', i), start + 40);
        return content.substr(start, end - start);
      }



      /**
       * Refuses a scene file that is not text (a binary or a wrong file):
       * deal.II's parser would echo its bytes, escape sequences included,
       * to the terminal. Control characters other than tab and carriage
       * return, and bytes that are not UTF-8, are refused with the line,
       * the column and a short escaped excerpt.
       */
      void
      check_is_text(std::istream &in, const std::string &filename)
      {
        const std::string content((std::istreambuf_iterator<char>(in)),
                                  std::istreambuf_iterator<char>());
        unsigned int      line = 1, column = 0;
        std::size_t       line_start = 0;
        for (std::size_t i = 0; i < content.size(); ++i)
          {
            const unsigned char c = content[i];
            if (c == '\n')
              {
                ++line;
                column     = 0;
                line_start = i + 1;
                continue;
              }
            ++column;
            bool bad = (c < 0x20 && c != '\t' && c != '\r') || c == 0x7f;
            if (c >= 0x80)
              {
                // The continuation bytes of a UTF-8 sequence.
                const unsigned int n = (c & 0xe0) == 0xc0   ? 1
                                       : (c & 0xf0) == 0xe0 ? 2
                                       : (c & 0xf8) == 0xf0 ? 3
                                                            : 0;
                bad                  = n == 0 || i + n >= content.size();
                for (unsigned int k = 1; !bad && k <= n; ++k)
                  bad =
                    (static_cast<unsigned char>(content[i + k]) & 0xc0) != 0x80;
                if (!bad)
                  i += n;
              }
            if (!bad)
              continue;
            std::ostringstream byte;
            byte << "0x" << std::hex << std::setw(2) << std::setfill('0')
                 << static_cast<unsigned int>(c);
            AssertThrow(false,
                        dealii::ExcMessage(
                          "The scene file '" + filename +
                          "' is not a text file: line " + std::to_string(line) +
                          ", column " + std::to_string(column) +
                          " holds the byte " + byte.str() + " ('" +
                          escaped(excerpt(content, line_start, i)) +
                          "'). A scene is a deal.II parameter file of text "
                          "lines; meshblend --print-parameters writes a "
                          "complete one."));
          }
      }
    } // namespace



    namespace
    {
      /// Declares, parses the scene file (or the default scene) and applies
      /// the overrides; returns the directory of the scene file.
      std::string
      fill(dealii::ParameterHandler       &prm,
           const std::string              &filename,
           const std::vector<std::string> &overrides)
      {
        Scene::declare_parameters(prm);
        std::string directory = ".";
        if (filename.empty())
          prm.parse_input_from_string(default_scene_text(), "", false);
        else
          {
            std::ifstream in(filename);
            AssertThrow(in,
                        dealii::ExcMessage("Cannot open the scene file '" +
                                           filename +
                                           "': check the path (meshblend "
                                           "--help shows the usage)."));
            check_is_text(in, filename);
            prm.parse_input(filename, "", false, false);
            const auto slash = filename.rfind('/');
            directory =
              slash == std::string::npos ? "." : filename.substr(0, slash);
          }
        for (const auto &assignment : overrides)
          {
            const auto equal = assignment.find('=');
            const auto path =
              dealii::Utilities::split_string_list(assignment.substr(0, equal),
                                                   '/');
            AssertThrow(equal != std::string::npos && path.size() >= 2,
                        dealii::ExcMessage("--set '" + assignment +
                                           "': expected Section/Entry=value, "
                                           "e.g. Mesh/Refinements=3."));
            const std::string value =
              dealii::Utilities::trim(assignment.substr(equal + 1));
            try
              {
                for (unsigned int i = 0; i + 1 < path.size(); ++i)
                  prm.enter_subsection(path[i]);
                prm.set(path.back(), value);
                for (unsigned int i = 0; i + 1 < path.size(); ++i)
                  prm.leave_subsection();
              }
            catch (const std::exception &e)
              {
                AssertThrow(false,
                            dealii::ExcMessage(
                              "--set '" + assignment + "' is not valid:\n" +
                              IO::error_message(e) +
                              "\n(meshblend --print-parameters lists every "
                              "entry with its allowed values.)"));
              }
          }
        return directory;
      }
    } // namespace



    Scene
    read_scene(const std::string              &filename,
               const std::vector<std::string> &overrides)
    {
      dealii::ParameterHandler prm;
      const std::string        directory = fill(prm, filename, overrides);
      Scene                    scene;
      scene.parse_parameters(prm);
      scene.scene_directory = directory;
      scene.check();
      scene.check_entries_apply(prm);
      return scene;
    }



    void
    print_scene_parameters(const std::string              &filename,
                           const std::vector<std::string> &overrides,
                           std::ostream                   &out)
    {
      dealii::ParameterHandler prm;
      fill(prm, filename, overrides);
      prm.print_parameters(out,
                           dealii::ParameterHandler::PRM |
                             dealii::ParameterHandler::KeepDeclarationOrder);
    }
  } // namespace App
} // namespace meshblend
