#ifndef meshblend_source_app_wave_discretization_h
#define meshblend_source_app_wave_discretization_h

// One method of a wave scene on one level: the space and its semi-discrete
// wave (or the 1D collocation string), with what the wave driver asks of it.
// Private to source/app (wave_runner.cc runs the study on it).

#include <deal.II/base/function.h>

#include <deal.II/lac/vector.h>

#include <deal.II/grid/tria.h>

#include <meshblend/app/scene.h>
#include <meshblend/app/scene_mesh.h>
#include <meshblend/linear_algebra/partition_by_cost.h>
#include <meshblend/meshfree/kernel.h>
#include <meshblend/meshfree/particle_cloud.h>
#include <meshblend/physics/collocation_wave_1d.h>
#include <meshblend/physics/wave_problem.h>
#include <meshblend/spaces/approximation_space.h>
#include <meshblend/spaces/fe_space.h>
#include <meshblend/time/semi_discrete_wave.h>

#include <memory>
#include <string>
#include <vector>

namespace meshblend
{
  namespace App
  {
    namespace internal
    {
      /// A space and its semi-discrete wave, or the 1D collocation string.
      template <int dim>
      struct WaveDiscretization
      {
        /// Refines @p mesh to @p level and builds @p choice on it, with the
        /// scene's wave speed, fixed parts and mass matrix.
        void
        build(const Scene          &scene,
              const SceneMesh<dim> &mesh,
              const MethodChoice   &choice,
              unsigned int          level);

        const Time::SemiDiscreteWave &
        system() const
        {
          if (galerkin)
            return *galerkin;
          return *collocation;
        }

        /// The coefficients of the initial displacement @p u0 and velocity
        /// @p v0: L2 projections (Galerkin) or nodal values (collocation).
        void
        initial_state(const dealii::Function<dim> &u0,
                      const dealii::Function<dim> &v0,
                      Time::StateVector           &u,
                      Time::StateVector           &v) const;

        /// u_h at N + 1 equidistant points of the (1D) domain [left, right],
        /// N the number of cells.
        std::vector<double>
        sample(double left, double right, const Time::StateVector &u) const;

        /// ||u_h - u||_L2 with @p exact at its current time.
        double
        l2_error(const Time::StateVector     &u,
                 const dealii::Function<dim> &exact) const;

        /// u_h (and @p exact, when given, at its current time) as VTU.
        void
        write_vtu(const Time::StateVector     &u,
                  const dealii::Function<dim> *exact,
                  const std::string           &filename,
                  unsigned int                 subdivisions) const;

        /// On several ranks the mesh @p kind: parallel::shared (the
        /// Galerkin matrices are then distributed; collocation runs on
        /// every rank) or parallel::distributed.
        explicit WaveDiscretization(const LinearAlgebra::ParallelMesh kind =
                                      LinearAlgebra::ParallelMesh::shared)
            : mesh(LinearAlgebra::make_triangulation<dim>(MPI_COMM_WORLD, kind))
            , tria(*mesh)
        {}

        std::unique_ptr<dealii::Triangulation<dim>>      mesh;
        dealii::Triangulation<dim>                      &tria;
        std::unique_ptr<Spaces::ApproximationSpace<dim>> space;
        std::unique_ptr<Physics::WaveProblem<dim>>       galerkin;
        Meshfree::ParticleCloud<1>                       cloud;
        std::unique_ptr<Meshfree::Kernel<1>>             kernel;
        std::unique_ptr<Physics::CollocationWave1D>      collocation;
        /// Linear elements on the same mesh, to write collocation VTU.
        std::unique_ptr<Spaces::FESpace<dim>> vertex_space;

      private:
        /// The collocation string on the vertices (1D).
        void
        build_collocation(const Scene &scene, const MethodChoice &choice);
      };
    } // namespace internal
  }   // namespace App
} // namespace meshblend

#endif
