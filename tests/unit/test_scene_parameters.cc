// --print-parameters must write a scene that reads back as the same scene:
// printing the printed file again gives the same text. Checked here for
// every shipped scene in one process (the command-line path is checked on
// the built-in default scene by
// verification.scene.print_parameters_round_trip).
#include <meshblend/app/scene.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
  namespace fs = std::filesystem;

  std::vector<fs::path>
  shipped_scenes()
  {
    std::vector<fs::path> scenes;
    for (const auto &entry :
         fs::recursive_directory_iterator(MESHBLEND_SCENE_DIR))
      if (entry.is_regular_file() && entry.path().extension() == ".prm")
        scenes.push_back(entry.path());
    std::sort(scenes.begin(), scenes.end());
    return scenes;
  }

  std::string
  printed(const std::string &scene)
  {
    std::ostringstream out;
    meshblend::App::print_scene_parameters(scene, {}, out);
    return out.str();
  }
} // namespace

TEST(SceneParameters, PrintedSceneReadsBackAsTheSameScene)
{
  const auto scenes = shipped_scenes();
  // The folder holds well over fifty scenes; finding few means a wrong path.
  ASSERT_GT(scenes.size(), 50u) << MESHBLEND_SCENE_DIR;
  const fs::path work = fs::temp_directory_path() / "meshblend_round_trip";
  fs::create_directories(work);
  for (const auto &scene : scenes)
    {
      SCOPED_TRACE(scene.string());
      const std::string first = printed(scene.string());
      EXPECT_NE(first.find("subsection Method"), std::string::npos);
      const fs::path copy = work / scene.filename();
      std::ofstream(copy) << first;
      EXPECT_EQ(first, printed(copy.string()));
    }
  fs::remove_all(work);
}
