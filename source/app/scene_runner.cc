#include <deal.II/base/convergence_table.h>
#include <deal.II/base/data_out_base.h>
#include <deal.II/base/exceptions.h>
#include <deal.II/base/function_parser.h>

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>

#include <meshblend/app/methods.h>
#include <meshblend/app/scene_runner.h>
#include <meshblend/app/steady_expectations.h>
#include <meshblend/app/steady_output.h>
#include <meshblend/app/study_results.h>
#include <meshblend/app/wave_runner.h>
#include <meshblend/io/atomic_file.h>
#include <meshblend/io/error_message.h>
#include <meshblend/io/gnuplot.h>
#include <meshblend/io/json.h>
#include <meshblend/io/memory.h>
#include <meshblend/io/mesh_reader.h>
#include <meshblend/io/progress.h>
#include <meshblend/linear_algebra/partition_by_cost.h>
#include <meshblend/physics/diffusion_problem.h>
#include <meshblend/physics/elasticity_problem.h>
#include <meshblend/postprocess/convergence_rate.h>
#include <meshblend/postprocess/particle_output.h>
#include <meshblend/postprocess/solution_output.h>
#include <meshblend/spaces/efg_space.h>
#include <meshblend/spaces/fe_space.h>
#include <meshblend/spaces/hybrid_space.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <memory>
#include <sstream>

#ifndef MESHBLEND_DEFAULT_MESH_DIR
#  define MESHBLEND_DEFAULT_MESH_DIR "build/meshes"
#endif
#ifndef MESHBLEND_GNUPLOT
#  define MESHBLEND_GNUPLOT ""
#endif

namespace meshblend
{
  namespace App
  {
    std::vector<std::string>
    search_directories(const Scene &scene)
    {
      std::vector<std::string> directories{scene.scene_directory, "."};
      if (const char *env = std::getenv("MESHBLEND_MESH_DIR"))
        directories.push_back(env);
      directories.push_back(MESHBLEND_DEFAULT_MESH_DIR);
      return directories;
    }

    namespace
    {
      using Clock = std::chrono::steady_clock;

      double
      seconds_since(const Clock::time_point start)
      {
        return std::chrono::duration<double>(Clock::now() - start).count();
      }

      /// A file named by a scene: absolute, or found in the search path.
      std::string
      resolve(const Scene       &scene,
              const std::string &name,
              const std::string &what)
      {
        if (name.empty() || name[0] == '/')
          return name;
        std::string looked;
        for (const auto &directory : search_directories(scene))
          {
            const std::string candidate = directory + "/" + name;
            if (std::filesystem::exists(candidate))
              return candidate;
            looked += "\n  " + candidate;
          }
        AssertThrow(false,
                    dealii::ExcMessage(
                      "The " + what + " '" + name +
                      "' was not found; looked for:" + looked +
                      "\nGive an absolute path, or build the gmsh meshes "
                      "(scripts/build.sh writes them to build/meshes)."));
        return name;
      }

      using IO::json_number;
      using IO::json_string;

      /// A number as a short label ("0.4999", "1e+04").
      std::string
      short_number(const double x)
      {
        std::ostringstream s;
        s << x;
        return s.str();
      }

      double
      median(std::vector<double> values)
      {
        std::sort(values.begin(), values.end());
        const auto n = values.size();
        return n % 2 ? values[n / 2]
                     : 0.5 * (values[n / 2 - 1] + values[n / 2]);
      }

      template <int dim>
      class SceneRunner
      {
      public:
        SceneRunner(const Scene       &scene,
                    const std::string &output_directory,
                    std::ostream      &out,
                    SceneReport       *report);

        int
        run();

      private:
        void
        check_inputs();
        void
        make_coarse_mesh();
        std::unique_ptr<dealii::FunctionParser<dim>>
        expression(const std::string &entry,
                   const std::string &text,
                   unsigned int       n_components   = 1,
                   bool               time_dependent = false) const;
        /// Parses the elasticity expressions for the current Poisson ratio
        /// (they may use the constants E, nu, lambda and mu).
        void
        setup_elasticity_data();
        void
        setup_diffusion_data();
        /// The exact solution of the equation, or null.
        const dealii::Function<dim> *
        exact_solution() const
        {
          return elasticity ? exact_u.get() : exact.get();
        }
        Physics::ElasticitySettings
        elasticity_settings_for(const MethodChoice &choice) const;
        void
        refine(unsigned int level, dealii::Triangulation<dim> &tria) const;
        std::unique_ptr<Spaces::ApproximationSpace<dim>>
        make_space(const MethodChoice               &choice,
                   const dealii::Triangulation<dim> &tria) const;
        Physics::DiffusionSettings
        settings_for(const MethodChoice &choice) const;
        /// The boundary ids where the equation's essential data live.
        std::set<dealii::types::boundary_id>
        essential_ids() const;
        void
        run_method(MethodRecord &record);
        /// probes.csv rows and errors of this level (they replace those of
        /// the coarser one); returns the largest stress error at the probes
        /// (elasticity with an exact solution, NaN otherwise).
        double
        evaluate_probes(MethodRecord                          &record,
                        const dealii::Triangulation<dim>      &tria,
                        const Spaces::ApproximationSpace<dim> &space,
                        const Physics::DiffusionProblem<dim>  *diffusion,
                        const Physics::ElasticityProblem<dim> *elastic) const;
        /// Whether probe stresses are compared with an exact solution.
        bool
        has_probe_stress() const
        {
          return elasticity && exact_u && !probe_points.empty();
        }
        /// The header of probes.csv.
        std::string
        probe_header() const;
        /// The von Mises stress of sigma (with sigma_zz of plane strain).
        double
        von_mises(const dealii::SymmetricTensor<2, dim> &sigma,
                  dealii::types::material_id             m) const;
        void
        write_level_output(const MethodRecord                    &record,
                           unsigned int                           level,
                           const dealii::Triangulation<dim>      &tria,
                           const Spaces::ApproximationSpace<dim> &space,
                           const dealii::Vector<double>          &solution,
                           const Physics::ElasticityProblem<dim> *elastic);

        const Scene                                 &scene;
        const std::string                            output_directory;
        std::ostream                                &out;
        dealii::Triangulation<dim>                   coarse;
        std::string                                  mesh_path;
        std::vector<dealii::Point<dim>>              probe_points;
        std::unique_ptr<dealii::FunctionParser<dim>> exact, source, kappa,
          reaction, dirichlet, neumann;
        Physics::DiffusionData<dim>                  data;
        const bool                                   elasticity;
        double                                       current_nu;
        std::unique_ptr<dealii::FunctionParser<dim>> exact_u, body_force,
          displacement, traction;
        Physics::ElasticityData<dim>                edata;
        SceneReport                                *report;
        std::vector<MethodRecord>                   records;
        std::vector<std::pair<double, std::string>> pvd_records;
      };



      template <int dim>
      SceneRunner<dim>::SceneRunner(const Scene       &scene,
                                    const std::string &output_directory,
                                    std::ostream      &out,
                                    SceneReport       *report)
          : scene(scene)
          , output_directory(output_directory)
          , out(out)
          , elasticity(scene.equation == "elasticity")
          , current_nu(scene.elasticity.poisson_ratio)
          , report(report)
      {}



      template <int dim>
      std::unique_ptr<dealii::FunctionParser<dim>>
      SceneRunner<dim>::expression(const std::string &entry,
                                   const std::string &text,
                                   const unsigned int n_components,
                                   const bool         time_dependent) const
      {
        // Fourth-order differences for gradients of the exact solution;
        // the step is relative to the mesh size so that scaled domains work.
        double extent = 1;
        if (coarse.n_active_cells() > 0)
          {
            const auto box = dealii::GridTools::compute_bounding_box(coarse);
            extent         = box.side_length(0);
            for (unsigned int d = 1; d < dim; ++d)
              extent = std::max(extent, box.side_length(d));
          }
        auto f = std::make_unique<dealii::FunctionParser<dim>>(n_components,
                                                               0.0,
                                                               1e-4 * extent);
        std::map<std::string, double> constants = scene.diffusion.constants;
        constants["pi"]                         = M_PI;
        if (elasticity)
          {
            // The elastic constants of the run, so that exact solutions
            // and loads follow a Poisson-ratio sweep.
            const double E = scene.elasticity.youngs_modulus, nu = current_nu;
            const double mu     = E / (2 * (1 + nu));
            double       lambda = E * nu / ((1 + nu) * (1 - 2 * nu));
            if (scene.elasticity.plane_stress)
              lambda = 2 * lambda * mu / (lambda + 2 * mu);
            constants["E"]      = E;
            constants["nu"]     = nu;
            constants["mu"]     = mu;
            constants["lambda"] = lambda;
          }
        std::vector<std::string> parts{text};
        if (n_components > 1)
          parts = dealii::Utilities::split_string_list(text, ';');
        AssertThrow(parts.size() == n_components,
                    dealii::ExcMessage(
                      entry + " = '" + text + "' needs " +
                      std::to_string(n_components) +
                      " expressions separated by ';' (one per component)."));
        const std::string variables =
          dim == 1 ? "x" : (dim == 2 ? "x,y" : "x,y,z");
        try
          {
            // A time-dependent parser takes t as its last variable.
            f->initialize(time_dependent ? variables + ",t" : variables,
                          parts,
                          constants,
                          time_dependent);
            f->value(dealii::Point<dim>()); // muparser parses lazily
          }
        catch (const std::exception &e)
          {
            AssertThrow(false,
                        dealii::ExcMessage(entry + " = '" + text +
                                           "' is not a valid expression in " +
                                           variables +
                                           (time_dependent ? ",t" : "") +
                                           " and the scene's constants:\n" +
                                           IO::error_message(e)));
          }
        f->set_formula(dealii::AutoDerivativeFunction<dim>::FourthOrder);
        return f;
      }



      template <int dim>
      void
      SceneRunner<dim>::make_coarse_mesh()
      {
        if (!scene.mesh.mesh_file.empty())
          {
            mesh_path = resolve(scene, scene.mesh.mesh_file, "mesh file");
            IO::read_gmsh(mesh_path, coarse);
          }
        else if (scene.mesh.generator == "hyper_rectangle")
          {
            dealii::Point<dim>        lower, upper;
            std::vector<unsigned int> cells(dim);
            for (unsigned int d = 0; d < dim; ++d)
              {
                lower[d] = scene.mesh.lower_corner[d];
                upper[d] = scene.mesh.upper_corner[d];
                cells[d] = scene.mesh.rectangle_subdivisions[d];
              }
            dealii::GridGenerator::subdivided_hyper_rectangle(
              coarse, cells, lower, upper, true);
          }
        else
          dealii::GridGenerator::subdivided_hyper_cube(
            coarse,
            scene.mesh.generator_subdivisions,
            scene.mesh.generator_left,
            scene.mesh.generator_right,
            true);
      }



      template <int dim>
      void
      SceneRunner<dim>::setup_diffusion_data()
      {
        const auto optional = [this](const std::string &entry,
                                     const std::string &text) {
          return text.empty() ? nullptr : expression(entry, text);
        };
        exact =
          optional("Equation/Exact solution", scene.diffusion.exact_solution);
        source = expression("Equation/Right-hand side",
                            scene.diffusion.right_hand_side);
        kappa  = expression("Equation/Diffusion coefficient",
                           scene.diffusion.coefficient);
        reaction =
          expression("Equation/Reaction coefficient", scene.diffusion.reaction);
        dirichlet =
          optional("Equation/Dirichlet data", scene.diffusion.dirichlet_data);
        neumann =
          expression("Equation/Neumann data", scene.diffusion.neumann_data);
        // Coefficients at the coarse vertices: a negative or NaN kappa or c
        // is a scene error, not a solver failure later.
        for (const auto &v : coarse.get_vertices())
          {
            const double       k = kappa->value(v), c = reaction->value(v);
            std::ostringstream where;
            where << v;
            AssertThrow(std::isfinite(k) && k > 0,
                        dealii::ExcMessage(
                          "Equation/Diffusion coefficient is " +
                          std::to_string(k) + " at (" + where.str() +
                          "); it must be positive and finite."));
            AssertThrow(std::isfinite(c) && c >= 0,
                        dealii::ExcMessage(
                          "Equation/Reaction coefficient is " +
                          std::to_string(c) + " at (" + where.str() +
                          "); it must be non-negative and finite."));
          }

        data.kappa     = kappa.get();
        data.reaction  = reaction.get();
        data.source    = source.get();
        data.exact     = exact.get();
        data.dirichlet = dirichlet ? dirichlet.get() : exact.get();
        data.neumann   = neumann.get();
        data.dirichlet_ids.insert(scene.diffusion.dirichlet_ids.begin(),
                                  scene.diffusion.dirichlet_ids.end());
        data.neumann_ids.insert(scene.diffusion.neumann_ids.begin(),
                                scene.diffusion.neumann_ids.end());
        for (const auto &[m, factor] : scene.diffusion.diffusion_per_material)
          data.kappa_per_material[m] = factor;
        for (const auto &[m, factor] : scene.diffusion.reaction_per_material)
          data.reaction_per_material[m] = factor;
      }



      template <int dim>
      void
      SceneRunner<dim>::setup_elasticity_data()
      {
        const auto optional = [this](const std::string &entry,
                                     const std::string &text) {
          return text.empty() ? nullptr
                              : expression("Elasticity/" + entry, text, dim);
        };
        exact_u =
          optional("Exact displacement", scene.elasticity.exact_displacement);
        body_force = optional("Body force", scene.elasticity.body_force);
        displacement =
          optional("Displacement data", scene.elasticity.displacement_data);
        traction = optional("Traction data", scene.elasticity.traction_data);
        edata    = Physics::ElasticityData<dim>();
        edata.material     = {scene.elasticity.youngs_modulus, current_nu};
        edata.plane_stress = scene.elasticity.plane_stress;
        for (const auto &[m, values] : scene.elasticity.elastic_per_material)
          edata.per_material[m] = {values.first, values.second};
        edata.body_force = body_force.get();
        edata.dirichlet  = displacement ? displacement.get() : exact_u.get();
        edata.traction   = traction.get();
        edata.exact      = exact_u.get();
        edata.traction_from_exact = scene.elasticity.traction_from_exact;
        for (const auto &[id, mask] : scene.elasticity.displacement_parts)
          edata.dirichlet_parts[id] =
            std::vector<bool>(mask.begin(), mask.begin() + dim);
        edata.traction_ids.insert(scene.elasticity.traction_ids.begin(),
                                  scene.elasticity.traction_ids.end());
      }



      template <int dim>
      void
      SceneRunner<dim>::check_inputs()
      {
        make_coarse_mesh();
        const auto ids       = coarse.get_boundary_ids();
        const auto check_ids = [&ids](const std::set<unsigned int> &wanted,
                                      const std::string            &entry) {
          for (const auto id : wanted)
            if (std::find(ids.begin(), ids.end(), id) == ids.end())
              {
                std::string available;
                for (const auto i : ids)
                  available += " " + std::to_string(i);
                AssertThrow(false,
                            dealii::ExcMessage(
                              entry + ": boundary id " + std::to_string(id) +
                              " is not in the mesh, whose boundary ids "
                              "are:" +
                              available + "."));
              }
        };
        check_ids(scene.mesh.spherical_boundary_ids,
                  "Mesh/Spherical boundary ids");
        if (scene.mesh.grading > 0)
          {
            const auto box = dealii::GridTools::compute_bounding_box(coarse);
            double     measure = 0;
            for (const auto &cell : coarse.active_cell_iterators())
              measure += cell->measure();
            AssertThrow(std::abs(measure / box.volume() - 1) < 1e-10 &&
                          scene.mesh.spherical_boundary_ids.empty(),
                        dealii::ExcMessage(
                          "Mesh/Grading maps the mesh's bounding box onto "
                          "itself, so it needs a box domain without curved "
                          "boundaries; this mesh fills only part of its "
                          "bounding box."));
          }
        if (elasticity)
          {
            std::set<unsigned int> ids;
            for (const auto &part : scene.elasticity.displacement_parts)
              ids.insert(part.first);
            check_ids(ids, "Elasticity/Displacement boundary ids");
            check_ids(scene.elasticity.traction_ids,
                      "Elasticity/Traction boundary ids");
            setup_elasticity_data();
          }
        else
          {
            check_ids(scene.diffusion.dirichlet_ids,
                      "Equation/Dirichlet boundary ids");
            check_ids(scene.diffusion.neumann_ids,
                      "Equation/Neumann boundary ids");
            if (scene.equation == "diffusion")
              setup_diffusion_data();
          }

        // Probe points from the scene and from a file.
        std::vector<std::vector<double>> points = scene.output.probe_points;
        if (!scene.output.probe_file.empty())
          {
            const std::string path =
              resolve(scene, scene.output.probe_file, "probe file");
            std::ifstream in(path);
            AssertThrow(in,
                        dealii::ExcMessage("Cannot read the probe file '" +
                                           path + "'."));
            unsigned int line_number = 0;
            for (std::string line; std::getline(in, line);)
              {
                ++line_number;
                if (line.find('#') != std::string::npos)
                  line.erase(line.find('#'));
                std::istringstream  words(line);
                std::vector<double> p;
                for (double x; words >> x;)
                  p.push_back(x);
                if (p.empty() && words.eof())
                  continue;
                AssertThrow(p.size() == dim && words.eof(),
                            dealii::ExcMessage(
                              "Probe file '" + path + "', line " +
                              std::to_string(line_number) + ": expected " +
                              std::to_string(dim) + " numbers."));
                points.push_back(p);
              }
          }
        for (const auto &p : points)
          {
            dealii::Point<dim> x;
            for (unsigned int d = 0; d < dim; ++d)
              x[d] = p[d];
            probe_points.push_back(x);
          }
        // Every probe point must be inside the (coarse) mesh now, not after
        // the solves.
        if (!probe_points.empty())
          {
            const Spaces::FESpace<dim> fe(coarse, 1);
            Postprocess::evaluate_at_points(coarse,
                                            fe,
                                            dealii::Vector<double>(fe.n_dofs()),
                                            probe_points);
          }

        // The output directory must be writable before any work is done.
        IO::ensure_directory(output_directory);
        IO::write_file_atomically(output_directory + "/.meshblend-write-test",
                                  "");
        std::filesystem::remove(output_directory + "/.meshblend-write-test");
      }



      template <int dim>
      void
      SceneRunner<dim>::refine(const unsigned int          level,
                               dealii::Triangulation<dim> &tria) const
      {
        tria.clear();
        tria.copy_triangulation(coarse);
        if constexpr (dim > 1)
          {
            dealii::Point<dim> centre;
            for (unsigned int d = 0; d < dim; ++d)
              centre[d] = scene.mesh.spherical_center[d];
            for (const auto id : scene.mesh.spherical_boundary_ids)
              IO::attach_spherical_boundary(tria, id, centre);
          }
        tria.refine_global(level + scene.mesh.initial_refinement);
        if (scene.mesh.grading > 0)
          {
            // The check in check_inputs() made sure the mesh fills its box.
            const auto   box = dealii::GridTools::compute_bounding_box(coarse);
            const double p   = 1 + scene.mesh.grading;
            dealii::GridTools::transform(
              [&box, p](const dealii::Point<dim> &x) {
                dealii::Point<dim> y;
                for (unsigned int d = 0; d < dim; ++d)
                  {
                    const double t =
                      (x[d] - box.lower_bound(d)) / box.side_length(d);
                    y[d] = box.lower_bound(d) +
                           box.side_length(d) * std::pow(std::max(t, 0.), p);
                  }
                return y;
              },
              tria);
          }
      }



      template <int dim>
      std::unique_ptr<Spaces::ApproximationSpace<dim>>
      SceneRunner<dim>::make_space(const MethodChoice               &choice,
                                   const dealii::Triangulation<dim> &tria) const
      {
        const MethodDescription &method = find_method(choice.name);
        Assert(method.space != SpaceKind::collocation,
               dealii::ExcMessage("Collocation builds no space."));
        if (method.space == SpaceKind::fe)
          return std::make_unique<Spaces::FESpace<dim>>(tria, choice.degree);
        Spaces::ParticleSettings particles;
        particles.degree     = choice.degree;
        particles.correction = method.correction;
        particles.dilation   = scene.method.dilation;
        particles.kernel =
          Meshfree::kernel_type_from_string(scene.method.kernel);
        particles.shape =
          Meshfree::support_shape_from_string(scene.method.support_shape);
        particles.perturbation        = scene.particles.perturbation;
        particles.seed                = scene.particles.seed;
        particles.particle_refinement = scene.particles.particle_refinement;
        if (method.space == SpaceKind::hybrid && !essential_ids().empty())
          {
            Spaces::HybridSettings s;
            static_cast<Spaces::ParticleSettings &>(s) = particles;
            s.n_fe_layers                              = scene.method.fe_layers;
            s.fe_band_width = scene.method.fe_band_width;
            return std::make_unique<Spaces::HybridSpace<dim>>(tria,
                                                              essential_ids(),
                                                              s);
          }
        // Without an essential boundary the hybrid has no FE band: it is
        // the pure meshfree space (of its correction).
        Spaces::EFGSettings s;
        static_cast<Spaces::ParticleSettings &>(s) = particles;
        s.mapping_degree                           = choice.degree;
        s.particle_file =
          scene.particles.particle_file.empty()
            ? ""
            : resolve(scene, scene.particles.particle_file, "particle file");
        return std::make_unique<Spaces::EFGSpace<dim>>(tria, s);
      }



      template <int dim>
      std::set<dealii::types::boundary_id>
      SceneRunner<dim>::essential_ids() const
      {
        std::set<dealii::types::boundary_id> ids;
        if (scene.equation == "elasticity")
          for (const auto &part : scene.elasticity.displacement_parts)
            ids.insert(part.first);
        else
          ids.insert(scene.diffusion.dirichlet_ids.begin(),
                     scene.diffusion.dirichlet_ids.end());
        return ids;
      }



      template <int dim>
      Physics::DiffusionSettings
      SceneRunner<dim>::settings_for(const MethodChoice &choice) const
      {
        const MethodDescription   &method = find_method(choice.name);
        Physics::DiffusionSettings s;
        s.method         = method.dirichlet;
        s.weak_dirichlet = scene.weak_dirichlet;
        // FE shape functions are polynomials that the Gauss rule integrates
        // exactly: VCI would change nothing but the symmetry of the system.
        s.vci               = scene.method.vci && method.is_meshfree();
        s.quadrature_points = scene.method.quadrature_points;
        s.solver            = scene.solver;
        s.threads           = scene.method.assembly_threads;
        return s;
      }



      template <int dim>
      double
      SceneRunner<dim>::evaluate_probes(
        MethodRecord                          &record,
        const dealii::Triangulation<dim>      &tria,
        const Spaces::ApproximationSpace<dim> &space,
        const Physics::DiffusionProblem<dim>  *diffusion,
        const Physics::ElasticityProblem<dim> *elastic) const
      {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        record.probes.clear();
        record.probe_errors.clear();
        if (!elastic)
          {
            for (const auto &p : Postprocess::evaluate_at_points(
                   tria, space, diffusion->solution(), probe_points))
              {
                std::vector<double> row;
                for (unsigned int d = 0; d < dim; ++d)
                  row.push_back(p.point[d]);
                row.push_back(p.value);
                for (unsigned int d = 0; d < dim; ++d)
                  row.push_back(p.gradient[d]);
                const double u = exact ? exact->value(p.point) : nan;
                row.push_back(u);
                record.probes.push_back(row);
                record.probe_errors.push_back(std::abs(p.value - u));
              }
            return nan;
          }
        // One scalar evaluation per component of the interleaved solution.
        double                 worst_stress = 0;
        const auto            &solution     = elastic->solution();
        dealii::Vector<double> component(space.n_dofs());
        std::vector<std::vector<Postprocess::PointValue<dim>>> values;
        for (unsigned int c = 0; c < dim; ++c)
          {
            for (unsigned int i = 0; i < space.n_dofs(); ++i)
              component[i] = solution[dim * i + c];
            values.push_back(Postprocess::evaluate_at_points(
              tria, space, component, probe_points));
          }
        for (unsigned int k = 0; k < probe_points.size(); ++k)
          {
            const auto            &x = probe_points[k];
            std::vector<double>    row(x.begin_raw(), x.end_raw());
            dealii::Tensor<2, dim> grad;
            for (unsigned int c = 0; c < dim; ++c)
              {
                row.push_back(values[c][k].value);
                grad[c] = values[c][k].gradient;
              }
            const auto cell =
              dealii::GridTools::find_active_cell_around_point(space.mapping(),
                                                               tria,
                                                               x);
            const auto material = cell.first->material_id();
            const auto sigma    = elastic->stress(grad, material);
            for (unsigned int a = 0; a < dim; ++a)
              for (unsigned int b = a; b < dim; ++b)
                row.push_back(sigma[a][b]);
            row.push_back(von_mises(sigma, material));
            double error = 0;
            for (unsigned int c = 0; c < dim; ++c)
              {
                const double u = exact_u ? exact_u->value(x, c) : nan;
                row.push_back(u);
                error = std::max(error, std::abs(values[c][k].value - u));
              }
            if (exact_u)
              {
                // sigma of the exact displacement (its gradient by the
                // parser's finite differences, accurate to about 1e-8).
                dealii::Tensor<2, dim> exact_grad;
                for (unsigned int c = 0; c < dim; ++c)
                  exact_grad[c] = exact_u->gradient(x, c);
                const auto exact_sigma = elastic->stress(exact_grad, material);
                for (unsigned int a = 0; a < dim; ++a)
                  for (unsigned int b = a; b < dim; ++b)
                    {
                      row.push_back(exact_sigma[a][b]);
                      worst_stress =
                        std::max(worst_stress,
                                 std::abs(sigma[a][b] - exact_sigma[a][b]));
                    }
              }
            record.probes.push_back(row);
            record.probe_errors.push_back(exact_u ? error : nan);
          }
        return exact_u ? worst_stress : nan;
      }



      template <int dim>
      double
      SceneRunner<dim>::von_mises(const dealii::SymmetricTensor<2, dim> &sigma,
                                  const dealii::types::material_id m) const
      {
        dealii::SymmetricTensor<2, 3> s;
        for (unsigned int a = 0; a < dim; ++a)
          for (unsigned int b = a; b < dim; ++b)
            s[a][b] = sigma[a][b];
        if (dim == 2 && !scene.elasticity.plane_stress)
          {
            const auto   it = edata.per_material.find(m);
            const double nu = it == edata.per_material.end()
                                ? edata.material.poisson_ratio
                                : it->second.poisson_ratio;
            s[2][2]         = nu * (s[0][0] + s[1][1]);
          }
        const auto d = dealii::deviator(s);
        return std::sqrt(1.5 * (d * d));
      }



      template <int dim>
      Physics::ElasticitySettings
      SceneRunner<dim>::elasticity_settings_for(
        const MethodChoice &choice) const
      {
        const auto                  diffusion = settings_for(choice);
        Physics::ElasticitySettings s;
        s.method            = diffusion.method;
        s.weak_dirichlet    = diffusion.weak_dirichlet;
        s.vci               = diffusion.vci;
        s.threads           = diffusion.threads;
        s.quadrature_points = diffusion.quadrature_points;
        s.solver            = diffusion.solver;
        return s;
      }



      template <int dim>
      std::string
      SceneRunner<dim>::probe_header() const
      {
        const char        *names[] = {"x", "y", "z"};
        std::ostringstream h;
        h << "method";
        for (unsigned int d = 0; d < dim; ++d)
          h << ',' << names[d];
        if (!elasticity)
          {
            h << ",u_h";
            for (unsigned int d = 0; d < dim; ++d)
              h << ",du_h/d" << names[d];
            h << ",u_exact\n";
            return h.str();
          }
        for (unsigned int d = 0; d < dim; ++d)
          h << ",u" << names[d] << "_h";
        for (unsigned int a = 0; a < dim; ++a)
          for (unsigned int b = a; b < dim; ++b)
            h << ",sigma_" << names[a] << names[b];
        h << ",von_mises";
        for (unsigned int d = 0; d < dim; ++d)
          h << ",u" << names[d] << "_exact";
        if (exact_u)
          for (unsigned int a = 0; a < dim; ++a)
            for (unsigned int b = a; b < dim; ++b)
              h << ",sigma_" << names[a] << names[b] << "_exact";
        h << '\n';
        return h.str();
      }



      template <int dim>
      void
      SceneRunner<dim>::run_method(MethodRecord &record)
      {
        // On several ranks the mesh is deal.II's parallel::shared
        // triangulation: every rank holds all of it, and its subdomain ids
        // (METIS, weighted by cost once the space exists) say which rank
        // assembles, integrates and writes which cell.
        const auto mesh = LinearAlgebra::make_triangulation<dim>();
        dealii::Triangulation<dim> &tria = *mesh;
        for (unsigned int level = 0; level < scene.mesh.refinements; ++level)
          {
            IO::Progress::message(record.choice.name + " (degree " +
                                  std::to_string(record.choice.degree) +
                                  "), level " + std::to_string(level + 1) +
                                  "/" + std::to_string(scene.mesh.refinements));
            LevelRecord                                      lr;
            std::map<std::string, std::vector<double>>       samples;
            std::unique_ptr<Spaces::ApproximationSpace<dim>> space;
            std::unique_ptr<Physics::DiffusionProblem<dim>>  problem;
            std::unique_ptr<Physics::ElasticityProblem<dim>> elastic;
            for (unsigned int repeat = 0; repeat < scene.output.timing_repeats;
                 ++repeat)
              {
                problem.reset();
                elastic.reset();
                space.reset();
                auto start = Clock::now();
                refine(level, tria);
                const double mesh_seconds = seconds_since(start);
                start                     = Clock::now();
                space                     = make_space(record.choice, tria);
                LinearAlgebra::partition_by_cost(tria, *space);
                const double space_seconds = seconds_since(start);
                if (elasticity)
                  {
                    elastic = std::make_unique<Physics::ElasticityProblem<dim>>(
                      tria,
                      *space,
                      edata,
                      elasticity_settings_for(record.choice));
                    lr.results = elastic->run();
                  }
                else
                  {
                    problem = std::make_unique<Physics::DiffusionProblem<dim>>(
                      tria, *space, data, settings_for(record.choice));
                    lr.results = problem->run();
                  }
                auto &s    = lr.results.seconds;
                s["mesh"]  = mesh_seconds;
                s["space"] = space_seconds;
                s["total"] += mesh_seconds + space_seconds;
                for (const auto &[phase, seconds] : s)
                  samples[phase].push_back(seconds);
              }
            for (const auto &[phase, values] : samples)
              lr.seconds[phase] = median(values);
            lr.level                        = level;
            const MethodDescription &method = find_method(record.choice.name);
            if (record.label.empty() && method.space == SpaceKind::hybrid &&
                essential_ids().empty())
              out << "note: " << record.choice.name
                  << " without an essential boundary has no FE band; it runs "
                     "as the pure meshfree space "
                  << space->name() << ".\n";
            if (record.label.empty())
              record.label = space->name() + method.label_suffix +
                             (scene.elasticity.poisson_sweep.empty()
                                ? ""
                                : "-nu" + short_number(record.nu));
            lr.fe_dofs = space->n_fe_dofs();
            if (const auto *cloud = space->particle_cloud())
              lr.particle_dofs = cloud->size();
            for (const auto &cell : tria.active_cell_iterators())
              ++lr.zones[static_cast<unsigned int>(space->zone(cell))];
            IO::Progress::message("  " + std::to_string(lr.results.n_dofs) +
                                  " DoFs, " + lr.results.solver.solver + " " +
                                  std::to_string(lr.results.solver.iterations) +
                                  " it., " +
                                  std::to_string(lr.seconds["total"]) + " s");
            if (scene.output.vtu)
              {
                const auto start = Clock::now();
                write_level_output(record,
                                   level,
                                   tria,
                                   *space,
                                   elastic ? elastic->solution()
                                           : problem->solution(),
                                   elastic.get());
                lr.seconds["output"] = seconds_since(start);
              }
            if (!probe_points.empty())
              lr.probe_stress_error = evaluate_probes(
                record, tria, *space, problem.get(), elastic.get());
            lr.peak_memory_mb = IO::peak_resident_memory_mb();
            record.levels.push_back(lr);
          }
        if (record.levels.size() >= 2 && exact_solution())
          {
            std::vector<double> hs, l2, h1, energy;
            for (const auto &lr : record.levels)
              {
                hs.push_back(
                  Postprocess::mean_cell_size(lr.results.n_cells, dim));
                l2.push_back(lr.results.l2);
                h1.push_back(lr.results.h1);
                energy.push_back(lr.results.energy);
              }
            record.rate_l2     = Postprocess::fitted_rate(hs, l2);
            record.rate_h1     = Postprocess::fitted_rate(hs, h1);
            record.rate_energy = Postprocess::fitted_rate(hs, energy);
            if (has_probe_stress())
              {
                std::vector<double> stress;
                for (const auto &lr : record.levels)
                  stress.push_back(lr.probe_stress_error);
                record.rate_probe_stress = Postprocess::fitted_rate(hs, stress);
              }
          }
        if (scene.output.vtu)
          {
            std::vector<std::pair<double, std::string>> files;
            for (unsigned int level = 0; level < scene.mesh.refinements;
                 ++level)
              files.emplace_back(
                level,
                Postprocess::vtu_file_name(tria,
                                           record.label + "_level" +
                                             std::to_string(level)));
            std::ostringstream pvd;
            dealii::DataOutBase::write_pvd_record(pvd, files);
            IO::write_file_atomically(output_directory + "/" + record.label +
                                        ".pvd",
                                      pvd.str());
          }
      }



      /// The DoFs each rank owned and held as ghosts ("null" on one rank).
      template <int dim>
      void
      SceneRunner<dim>::write_level_output(
        const MethodRecord                    &record,
        const unsigned int                     level,
        const dealii::Triangulation<dim>      &tria,
        const Spaces::ApproximationSpace<dim> &space,
        const dealii::Vector<double>          &solution,
        const Physics::ElasticityProblem<dim> *elastic)
      {
        // The zone of every cell: 0 FE, 1 transition, 2 meshfree.
        dealii::Vector<float> zone(tria.n_active_cells());
        for (const auto &cell : tria.active_cell_iterators())
          zone[cell->active_cell_index()] =
            static_cast<float>(space.zone(cell));
        const std::string filename = output_directory + "/" + record.label +
                                     "_level" + std::to_string(level) + ".vtu";
        if (elastic)
          {
            // Displacement, its error, the stresses and von Mises.
            const char              *axes[] = {"x", "y", "z"};
            std::vector<std::string> names(dim, "displacement");
            if (exact_u)
              for (unsigned int d = 0; d < dim; ++d)
                names.push_back("error");
            for (unsigned int a = 0; a < dim; ++a)
              for (unsigned int b = a; b < dim; ++b)
                names.push_back(std::string("sigma_") + axes[a] + axes[b]);
            names.push_back("von_mises");
            const auto evaluate =
              [this, elastic](const dealii::Point<dim>                  &x,
                              const dealii::types::material_id           m,
                              const std::vector<double>                 &u,
                              const std::vector<dealii::Tensor<1, dim>> &g,
                              std::vector<double> &fields) {
                unsigned int k = 0;
                for (unsigned int d = 0; d < dim; ++d)
                  fields[k++] = u[d];
                if (exact_u)
                  for (unsigned int d = 0; d < dim; ++d)
                    fields[k++] = u[d] - exact_u->value(x, d);
                dealii::Tensor<2, dim> grad;
                for (unsigned int d = 0; d < dim; ++d)
                  grad[d] = g[d];
                const auto sigma = elastic->stress(grad, m);
                for (unsigned int a = 0; a < dim; ++a)
                  for (unsigned int b = a; b < dim; ++b)
                    fields[k++] = sigma[a][b];
                fields[k] = von_mises(sigma, m);
              };
            Postprocess::write_fields_vtu<dim>(tria,
                                               space,
                                               solution,
                                               dim,
                                               names,
                                               evaluate,
                                               filename,
                                               scene.output.subdivisions,
                                               {{"zone", zone}});
          }
        else
          Postprocess::write_vtu(tria,
                                 space,
                                 solution,
                                 exact.get(),
                                 filename,
                                 scene.output.subdivisions,
                                 {{"zone", zone}});
        const Meshfree::ParticleCloud<dim> *particles = space.particle_cloud();
        if (level + 1 != scene.mesh.refinements || particles == nullptr)
          return;
        const auto            &cloud = *particles;
        const unsigned int     first = space.n_fe_dofs();
        dealii::Vector<double> parameters(cloud.size());
        for (unsigned int j = 0; j < cloud.size(); ++j)
          parameters[j] = elastic ? 0. : solution[first + j];
        Postprocess::write_particles_vtu(cloud,
                                         output_directory + "/" + record.label +
                                           "_particles.vtu",
                                         elastic ? nullptr : &parameters);
      }



      template <int dim>
      int
      SceneRunner<dim>::run()
      {
        check_inputs();
        if (!scene.title.empty())
          out << scene.title << "\n";
        out << "mesh: "
            << (mesh_path.empty() ? "deal.II " + scene.mesh.generator
                                  : mesh_path)
            << ", " << coarse.n_active_cells() << " coarse cells, "
            << scene.mesh.refinements << " level(s)\n";
        if (scene.equation == "wave")
          {
            WaveSceneContext<dim> context{
              scene,
              output_directory,
              out,
              coarse,
              [this](const unsigned int level, dealii::Triangulation<dim> &t) {
                refine(level, t);
              },
              [this](const MethodChoice               &c,
                     const dealii::Triangulation<dim> &t) {
                return make_space(c, t);
              },
              [this](const std::string &entry, const std::string &text) {
                return expression(entry, text, 1, true);
              },
              report};
            return run_wave_scene(context);
          }
        // One pass over the methods per Poisson ratio of a sweep (elasticity);
        // the expressions are parsed again for each, as they may use nu.
        std::vector<double> ratios{current_nu};
        if (elasticity && !scene.elasticity.poisson_sweep.empty())
          ratios = scene.elasticity.poisson_sweep;
        for (const double nu : ratios)
          {
            if (elasticity && nu != current_nu)
              {
                current_nu = nu;
                setup_elasticity_data();
              }
            for (const auto &choice : scene.method.methods)
              {
                MethodRecord record;
                record.choice = choice;
                record.nu     = nu;
                run_method(record);
                records.push_back(std::move(record));
              }
          }
        const StudyResults study{scene,
                                 dim,
                                 mesh_path,
                                 output_directory,
                                 exact_solution() != nullptr,
                                 !essential_ids().empty(),
                                 has_probe_stress(),
                                 records};
        print_convergence_tables(study, out);
        const auto checks = check_expectations(study);
        if (elasticity && !scene.elasticity.poisson_sweep.empty())
          write_locking_table(study, out);

        // Tables after all solves succeeded, summary.json last
        // (convergence.csv also for one level: it holds the phase times).
        IO::write_file_atomically(output_directory + "/convergence.csv",
                                  convergence_csv(study));
        if (!probe_points.empty())
          {
            std::ostringstream csv;
            csv << probe_header() << std::setprecision(12);
            for (const auto &record : records)
              for (const auto &row : record.probes)
                {
                  csv << record.label;
                  for (const double x : row)
                    csv << ',' << x;
                  csv << '\n';
                }
            IO::write_file_atomically(output_directory + "/probes.csv",
                                      csv.str());
          }
        if (scene.output.error_vs_runtime)
          write_error_vs_runtime_plot(study, out);
        IO::write_file_atomically(output_directory + "/summary.json",
                                  summary_json(study, checks));
        if (report)
          {
            report->checks = checks;
            for (const auto &record : records)
              {
                const auto   &r = record.levels.back().results;
                MethodOutcome o;
                o.method               = record.label;
                o.dofs                 = r.n_dofs;
                o.l2                   = r.l2;
                o.h1                   = r.h1;
                o.rate_l2              = record.rate_l2;
                o.rate_h1              = record.rate_h1;
                o.iterations           = r.solver.iterations;
                o.residual             = r.solver.residual;
                o.max_condition_number = r.max_condition_number;
                o.min_covering         = r.min_covering;
                for (const auto &lr : record.levels)
                  o.overshoot = std::max(o.overshoot, lr.results.overshoot);
                report->methods.push_back(o);
              }
          }

        bool passed = true;
        if (!checks.empty())
          out << "\nexpectations\n";
        for (const auto &[what, ok] : checks)
          {
            out << (ok ? "PASS " : "FAIL ") << what << '\n';
            passed = passed && ok;
          }
        out << "\nwrote " << output_directory << "/summary.json"
            << ", convergence.csv"
            << (probe_points.empty() ? "" : ", probes.csv")
            << (scene.output.error_vs_runtime ? ", error_vs_runtime.{csv,png}"
                                              : "")
            << (scene.output.vtu ? ", VTU/PVD per method" : "") << '\n';
        return passed ? 0 : 1;
      }
    } // namespace



    int
    run_scene(const Scene      &scene,
              const RunOptions &options,
              std::ostream     &out,
              SceneReport      *report)
    {
      const std::string directory = options.output_directory.empty()
                                      ? scene.output.output_directory
                                      : options.output_directory;
      switch (scene.dimension)
        {
          case 1:
            return SceneRunner<1>(scene, directory, out, report).run();
          case 2:
            return SceneRunner<2>(scene, directory, out, report).run();
          default:
            return SceneRunner<3>(scene, directory, out, report).run();
        }
    }
  } // namespace App
} // namespace meshblend
