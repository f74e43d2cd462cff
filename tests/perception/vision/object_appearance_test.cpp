#include "perception/vision/object_appearance.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/input_error.h"

namespace kitchensim::perception {
namespace {

std::filesystem::path WriteTemp(const std::string& name, const std::string& text) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("kitchensim_objects_" + name);
  std::ofstream(path) << text;
  return path;
}

TEST(ObjectAppearanceTest, DefaultCatalogueListsTheKitchenTargets) {
  const ObjectCatalogue catalogue =
      ObjectCatalogue::Load(std::string(KITCHENSIM_SOURCE_DIR) + "/assets/perception/objects.yaml");
  for (const char* name : {"red_cup", "blue_bowl", "green_can", "yellow_box", "white_plate"}) {
    EXPECT_NO_THROW(catalogue.Find(name)) << name;
  }
  EXPECT_DOUBLE_EQ(catalogue.Find("red_cup").size_m, 0.08);
  EXPECT_TRUE(catalogue.Find("white_plate").colour.AnyHue());
  EXPECT_TRUE(catalogue.Find("white_plate").colour.value_relative);
}

TEST(ObjectAppearanceTest, UnknownObjectNamesTheKnownOnes) {
  const ObjectCatalogue catalogue =
      ObjectCatalogue::Load(std::string(KITCHENSIM_SOURCE_DIR) + "/assets/perception/objects.yaml");
  try {
    catalogue.Find("purple_teapot");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "purple_teapot");
    EXPECT_NE(e.message().find("red_cup"), std::string::npos);
  }
}

TEST(ObjectAppearanceTest, RangeFromRgbCentresTheHue) {
  // pure hues: red 0 deg (the range wraps), green 120, blue 240
  const ColourRange red = ColourRangeFromRgb({255, 0, 0});
  EXPECT_DOUBLE_EQ(red.hue_lo_deg, 346.0);
  EXPECT_DOUBLE_EQ(red.hue_hi_deg, 14.0);
  const ColourRange green = ColourRangeFromRgb({0, 255, 0});
  EXPECT_DOUBLE_EQ(green.hue_lo_deg, 106.0);
  EXPECT_DOUBLE_EQ(green.hue_hi_deg, 134.0);
  EXPECT_DOUBLE_EQ(ColourRangeFromRgb({0, 0, 255}).hue_lo_deg, 226.0);
  EXPECT_DOUBLE_EQ(green.saturation_min, 0.5);
}

TEST(ObjectAppearanceTest, ParsesAnExplicitRange) {
  const ColourRange range = ParseColourRange("350, 10, 0.5, 1, 0.1, 1", "<command line>", "--hsv");
  EXPECT_EQ(range.hue_lo_deg, 350.0);
  EXPECT_EQ(range.hue_hi_deg, 10.0);
  EXPECT_EQ(range.saturation_min, 0.5);
  EXPECT_EQ(range.value_min, 0.1);
  for (const char* bad : {"1,2,3", "0,10,0.5,1,0.1,x", "0,400,0,1,0,1", "0,10,0.9,0.5,0,1"}) {
    EXPECT_THROW(ParseColourRange(bad, "<command line>", "--hsv"), InputError) << bad;
  }
}

TEST(ObjectAppearanceTest, MalformedTablesNameFileLineAndKey) {
  struct Case {
    const char* text;
    const char* key;
    int line;
  };
  const std::vector<Case> cases = {
      {"objects:\n  - name: cup\n    size_m: 0.08\n", "objects[0]", 2},
      {"objects:\n  - name: cup\n    rgb: [300, 0, 0]\n    size_m: 0.08\n", "objects[0].rgb", 3},
      {"objects:\n  - name: cup\n    rgb: [200, 0, 0]\n    size_m: -1\n", "objects[0].size_m", 4},
      {"objects:\n  - name: cup\n    rgb: [200, 0, 0]\n    size_m: 0.08\n    colour: red\n",
       "objects[0].colour", 5},
      {"objects:\n  - {name: cup, rgb: [200, 0, 0], size_m: 0.08}\n  - {name: cup, rgb: [0, 0, "
       "200], size_m: 0.1}\n",
       "objects[1].name", 3},
      {"objects:\n  - name: cup\n    rgb: [200, 0, 0]\n    size_m: 0.08\n    hsv_range: [0, 10, "
       "0.5]\n",
       "objects[0].hsv_range", 5},
  };
  int index = 0;
  for (const Case& c : cases) {
    const std::filesystem::path path = WriteTemp(std::to_string(index++) + ".yaml", c.text);
    try {
      ObjectCatalogue::Load(path);
      ADD_FAILURE() << c.text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path.string());
      EXPECT_EQ(e.key(), c.key) << e.what();
      EXPECT_EQ(e.line(), c.line) << e.what();
    }
    std::filesystem::remove(path);
  }
}

TEST(ObjectAppearanceTest, AValueReferenceMakesARelativeRangeAbsolute) {
  ColourRange relative = ColourRangeFromRgb({240, 240, 235});
  ASSERT_TRUE(relative.value_relative);
  const ColourRange absolute = WithValueReference(relative, 0.8);
  EXPECT_FALSE(absolute.value_relative);
  EXPECT_DOUBLE_EQ(absolute.value_min, relative.value_min * 0.8);
  EXPECT_EQ(absolute.value_max, 1.0);  // "up to the brightest", not up to the reference
  EXPECT_EQ(absolute.saturation_max, relative.saturation_max);
  relative.value_max = 0.9;
  EXPECT_DOUBLE_EQ(WithValueReference(relative, 0.5).value_max, 0.45);
  // an absolute range stays as it is
  const ColourRange green = ColourRangeFromRgb({30, 170, 50});
  EXPECT_EQ(WithValueReference(green, 0.5).value_min, green.value_min);
  EXPECT_FALSE(WithValueReference(green, 0.5).value_relative);
}

}  // namespace
}  // namespace kitchensim::perception
