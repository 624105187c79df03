// --print-parameters must write a scene that reads back as the same scene:
// printing the printed file again gives the same text. Checked here for
// every shipped scene in one process (the command-line path is checked on
// the built-in default scene by
// verification.scene.print_parameters_round_trip).
#include <meshblend/app/scene.h>
#include <meshblend/io/parameters.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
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



// The entries declare their defaults as IO::parameter_text() of a
// default-constructed struct: the texts are those a scene file writes, and
// read back through the parsers as the same values.
TEST(SceneParameters, DefaultTextsReadBackAsTheSameValues)
{
  using namespace meshblend::IO;
  EXPECT_EQ(parameter_text(1e-6), "1e-6");
  EXPECT_EQ(parameter_text(1e-12), "1e-12");
  EXPECT_EQ(parameter_text(1e20), "1e+20");
  EXPECT_EQ(parameter_text(1e-4), "0.0001");
  EXPECT_EQ(parameter_text(1e4), "10000");
  EXPECT_EQ(parameter_text(-1.), "-1");
  EXPECT_EQ(parameter_text(0.3), "0.3");
  EXPECT_EQ(parameter_text(20000u), "20000");
  EXPECT_EQ(parameter_text(true), "true");
  EXPECT_EQ(parameter_text(false), "false");

  const std::vector<double> numbers{0, 1.5, 2};
  EXPECT_EQ(parameter_text(numbers), "0, 1.5, 2");
  EXPECT_EQ(doubles(parameter_text(numbers)), numbers);
  EXPECT_EQ(parameter_text(std::vector<unsigned int>{4, 4, 4}), "4, 4, 4");
  const std::set<unsigned int> ids{1, 5};
  EXPECT_EQ(parameter_text(ids), "1, 5");
  EXPECT_EQ(id_set(parameter_text(ids)), ids);
  const std::map<unsigned int, double> factors{{1, 0.5}, {2, 1e4}};
  EXPECT_EQ(parameter_text(factors), "1:0.5, 2:10000");
  EXPECT_EQ(id_map(parameter_text(factors)), factors);
  EXPECT_EQ(parameter_text(std::vector<double>()), "");
  EXPECT_EQ(parameter_text(std::set<unsigned int>()), "");
  EXPECT_EQ(parameter_text(std::map<unsigned int, double>()), "");
}
