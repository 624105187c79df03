/*
 * Spurious low-energy modes of the meshfree stiffness under each
 * integration scheme (seed §4.3 and §6: direct nodal integration "appears
 * to suffer from instability"; here it is measured).
 *
 * EFG (MLS, degree 1, cubic spline, the default dilation) with one particle
 * at every vertex of an n x n square, on the lattice and with the interior
 * particles moved at random by 0.3 of their spacing; diffusion (kappa = 1)
 * and plane-strain elasticity (E = 1, nu = 0.3), held at zero on the whole
 * boundary by the penalty term (the same, Gauss-integrated face term for
 * every scheme, so that the rigid modes are gone and the schemes differ
 * only in the cells). For each scheme S it assembles the stiffness K_S and
 * solves the generalized eigenproblem K_S v = mu K_gauss v (LAPACK): mu is
 * the energy the scheme gives a function against its Gauss-integrated
 * energy. A stable scheme keeps every mu near 1; a mode with mu << 1 is
 * one the scheme hardly resists (a spurious low-energy mode; mu = 0 is a
 * zero-energy mode). Reported: the smallest mu, the number of modes with
 * mu < 0.1.
 *
 *   integration_spectrum [--cells N] [--output DIR] [--check]
 *
 * It sweeps the dilation (1.6, the smallest that keeps every moment matrix
 * invertible here, and the default 2.5) and the mesh (8, 12 and 16 cells a
 * side), or runs one of each with --dilation D and --cells N. Writes
 * DIR/integration_spectrum.csv and .md (DIR: "."). With --check it exits
 * with 1 unless direct nodal integration has modes with mu < 0.1 at the
 * smallest dilation on the finest lattice, and stress points, SCNI and
 * nodal + least squares (factor 0.1) have none anywhere. SCNI with
 * beta = 0 (gradients smoothed over whole cells) is reported beside them.
 */
#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>

#include <deal.II/lac/lapack_full_matrix.h>

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>

#include <meshblend/io/atomic_file.h>
#include <meshblend/io/error_message.h>
#include <meshblend/physics/diffusion_problem.h>
#include <meshblend/physics/elasticity_problem.h>
#include <meshblend/spaces/efg_space.h>

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

using namespace meshblend;

namespace
{
  /// The schemes compared, each with its name in the tables and whether
  /// --check expects it free of soft modes.
  struct SchemeRow
  {
    std::string                  name;
    Physics::IntegrationSettings settings;
    bool                         stable;
  };
  const std::vector<SchemeRow> schemes = {
    {"gauss", Physics::IntegrationScheme::gauss, true},
    {"nodal", Physics::IntegrationScheme::nodal, false},
    {"stress points", Physics::IntegrationScheme::stress_points, true},
    {"scni", Physics::IntegrationScheme::scni, true},
    {"scni, beta 0", {Physics::IntegrationScheme::scni, 0.1, 0.}, false},
    {"nodal + least squares",
     Physics::IntegrationScheme::nodal_least_squares,
     true}};

  /// The stiffness, held by the penalty term on the whole boundary, of
  /// diffusion or plane-strain elasticity on @p space with @p scheme, as a
  /// dense matrix.
  dealii::LAPACKFullMatrix<double>
  stiffness(const dealii::Triangulation<2>     &tria,
            const Spaces::EFGSpace<2>          &space,
            const bool                          elasticity,
            const Physics::IntegrationSettings &scheme)
  {
    const dealii::Functions::ZeroFunction<2> zero(elasticity ? 2 : 1);
    const auto dense = [](const dealii::TrilinosWrappers::SparseMatrix &m) {
      dealii::LAPACKFullMatrix<double> full(m.m(), m.n());
      for (unsigned int r = 0; r < m.m(); ++r)
        for (auto it = m.begin(r); it != m.end(r); ++it)
          full(r, it->column()) = it->value();
      return full;
    };
    Physics::SteadySettings settings;
    settings.method      = Physics::DirichletMethod::penalty;
    settings.integration = scheme;
    settings.threads     = 1;
    if (elasticity)
      {
        Physics::ElasticityData<2> data;
        data.dirichlet          = &zero;
        data.dirichlet_parts[0] = {true, true};
        Physics::ElasticitySettings s;
        static_cast<Physics::SteadySettings &>(s) = settings;
        Physics::ElasticityProblem<2> problem(tria, space, data, s);
        problem.assemble_only();
        return dense(problem.matrix());
      }
    Physics::DiffusionData<2> data;
    data.dirichlet     = &zero;
    data.dirichlet_ids = {0};
    Physics::DiffusionSettings s;
    static_cast<Physics::SteadySettings &>(s) = settings;
    Physics::DiffusionProblem<2> problem(tria, space, data, s);
    problem.assemble_only();
    return dense(problem.matrix());
  }



  struct Spectrum
  {
    unsigned int rows = 0;
    /// The smallest mu of K_S v = mu K_gauss v, and how many are below 0.1.
    double       smallest_mu = 0;
    unsigned int soft_modes  = 0;
  };



  Spectrum
  spectrum_of(const dealii::LAPACKFullMatrix<double> &k_scheme,
              const dealii::LAPACKFullMatrix<double> &k_gauss)
  {
    Spectrum s;
    s.rows                                = k_scheme.m();
    auto                                a = k_scheme, b = k_gauss;
    std::vector<dealii::Vector<double>> vectors(1,
                                                dealii::Vector<double>(s.rows));
    a.compute_generalized_eigenvalues_symmetric(b, vectors);
    s.smallest_mu = std::numeric_limits<double>::max();
    for (unsigned int i = 0; i < s.rows; ++i)
      {
        const double mu = a.eigenvalue(i).real();
        s.smallest_mu   = std::min(s.smallest_mu, mu);
        s.soft_modes += mu < 0.1;
      }
    return s;
  }
} // namespace



int
main(int argc, char **argv)
{
  try
    {
      dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
      std::vector<unsigned int>                cell_counts = {8, 12, 16};
      std::vector<double>                      dilations   = {1.6, 2.5};
      std::string                              output      = ".";
      bool                                     check       = false;
      for (int i = 1; i < argc; ++i)
        {
          const std::string a = argv[i];
          if (a == "--cells" && i + 1 < argc)
            cell_counts = {static_cast<unsigned int>(std::stoi(argv[++i]))};
          else if (a == "--dilation" && i + 1 < argc)
            dilations = {std::stod(argv[++i])};
          else if (a == "--output" && i + 1 < argc)
            output = argv[++i];
          else if (a == "--check")
            check = true;
          else
            AssertThrow(false,
                        dealii::ExcMessage(
                          "Unknown argument '" + a +
                          "'. Usage: integration_spectrum [--cells N] "
                          "[--dilation D] [--output DIR] [--check]"));
        }
      for (const auto cells : cell_counts)
        AssertThrow(cells >= 2 && cells <= 16,
                    dealii::ExcMessage("--cells must lie in [2, 16] (dense "
                                       "eigenvalues of every DoF)."));

      std::ostringstream csv, md;
      csv << "dilation,cells,particles,equation,scheme,rows,"
             "smallest_mu,modes_mu_below_0.1\n";
      md << "| dilation | cells | particles | equation | scheme | rows | "
            "smallest mu | modes with mu < 0.1 |\n"
         << "|---|---|---|---|---|---|---|---|\n";
      // What --check asks: nodal integration has soft modes at the smallest
      // supports on the finest lattice, the stable schemes none.
      bool nodal_soft = false, remedies_stable = true;
      for (const double dilation : dilations)
        for (const auto cells : cell_counts)
          {
            dealii::Triangulation<2> tria;
            dealii::GridGenerator::subdivided_hyper_cube(tria, cells);
            for (const double perturbation : {0., 0.3})
              {
                Spaces::EFGSettings s;
                s.perturbation = perturbation;
                s.dilation     = dilation;
                // The kernel of the figures in examples/integration (the
                // default until the Wendland C2 kernel replaced it).
                s.kernel = Meshfree::KernelType::cubic_spline;
                const Spaces::EFGSpace<2> space(tria, s);
                const std::string         layout =
                  perturbation == 0 ? "lattice" : "perturbed 0.3";
                for (const bool elasticity : {false, true})
                  {
                    const auto k_gauss =
                      stiffness(tria,
                                space,
                                elasticity,
                                Physics::IntegrationScheme::gauss);
                    for (const auto &scheme : schemes)
                      {
                        const auto sp = spectrum_of(
                          stiffness(tria, space, elasticity, scheme.settings),
                          k_gauss);
                        const std::string equation =
                          elasticity ? "elasticity" : "diffusion";
                        const std::string &name = scheme.name;
                        std::ostringstream row;
                        row << dilation << ',' << cells << ',' << layout << ','
                            << equation << ',' << name << ',' << sp.rows << ','
                            << std::setprecision(3) << std::scientific
                            << sp.smallest_mu << std::defaultfloat << ','
                            << sp.soft_modes;
                        csv << row.str() << '\n';
                        std::string cells_md = row.str();
                        for (std::string::size_type k = 0;
                             (k = cells_md.find(',', k)) != std::string::npos;)
                          cells_md.replace(k, 1, " | ");
                        md << "| " << cells_md << " |\n";
                        std::cout << "dilation " << dilation << ", " << cells
                                  << " x " << cells << ", " << layout << ", "
                                  << equation << ", " << name
                                  << ": smallest mu " << sp.smallest_mu << ", "
                                  << sp.soft_modes << " modes with mu < 0.1\n";
                        if (scheme.name == "nodal" &&
                            dilation == dilations.front() &&
                            cells == cell_counts.back() && perturbation == 0)
                          nodal_soft = sp.soft_modes > 0;
                        if (scheme.stable && scheme.name != "gauss")
                          remedies_stable =
                            remedies_stable && sp.soft_modes == 0;
                      }
                  }
              }
          }
      IO::ensure_directory(output);
      IO::write_file_atomically(output + "/integration_spectrum.csv",
                                csv.str());
      IO::write_file_atomically(output + "/integration_spectrum.md", md.str());
      std::cout << "wrote " << output << "/integration_spectrum.csv, .md\n";
      if (check && !(nodal_soft && remedies_stable))
        {
          std::cout << "FAIL: expected modes with mu < 0.1 under nodal "
                       "integration (smallest dilation, finest lattice: "
                    << (nodal_soft ? "yes" : "no")
                    << ") and none under stress points, scni and nodal + "
                       "least squares ("
                    << (remedies_stable ? "none" : "some") << ")\n";
          return 1;
        }
      return 0;
    }
  catch (const std::exception &e)
    {
      std::cerr << "integration_spectrum: error: " << IO::error_message(e)
                << '\n';
      return 2;
    }
}
