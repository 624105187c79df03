#ifndef meshblend_app_wave_runner_h
#define meshblend_app_wave_runner_h

#include <deal.II/grid/tria.h>

#include <meshblend/app/scene.h>
#include <meshblend/app/scene_mesh.h>
#include <meshblend/app/scene_runner.h>
#include <meshblend/spaces/approximation_space.h>

#include <memory>
#include <ostream>
#include <string>

namespace meshblend
{
  namespace App
  {
    /// What the scene runner has prepared for a wave scene: the scene and
    /// its checked mesh, so that wave scenes name meshes, spaces and data
    /// exactly as the steady ones do.
    template <int dim>
    struct WaveSceneContext
    {
      const Scene          &scene;
      std::string           output_directory;
      std::ostream         &out;
      const SceneMesh<dim> &mesh;
      SceneReport          *report = nullptr;
    };

    /**
     * Runs a wave scene: for every method and level the critical step, a
     * leap-frog run with progress, energy_<method>.csv, a VTU/PVD series of
     * the finest level, the L2 error at the end time; then the temporal
     * convergence on the finest level (Wave/Time refinements), profiles and
     * the node-to-node oscillation table (1D), convergence.csv and
     * summary.json. Returns 0 when every expectation holds, 1 otherwise;
     * throws on bad input and on an unstable run (after its energy history
     * is written).
     */
    template <int dim>
    int
    run_wave_scene(const WaveSceneContext<dim> &context);
  } // namespace App
} // namespace meshblend

#endif
