// Tests of runner/input/object_library.cc and sim::PartShapeName: the test library in
// tests/data/objects, every class of bad object file (tests/data/objects/bad), footprints, and
// that every shipped model in assets/objects reads cleanly.
#include "runner/input/object_library.h"

#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <string>

#include <gtest/gtest.h>

#include "runner/input/input_error.h"
#include "tests/support/build_paths.h"

namespace irl::runner {
namespace {

namespace fs = std::filesystem;

std::string ObjectsDir() { return std::string(irl::test_support::TestDataDir()) + "/objects"; }
std::string BadObjectPath(const std::string& name) {
  return ObjectsDir() + "/bad/" + name + ".json";
}

// tests/data/objects/bad/<name>.json fails with exactly `key`; what() names the file and
// contains every word of `words`.
void ExpectObjectError(const std::string& name, const std::string& key,
                       std::initializer_list<std::string> words) {
  const std::string path = BadObjectPath(name);
  try {
    ReadObjectModel(path);
    ADD_FAILURE() << path << ": expected an InputError, none was thrown";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.key(), key) << what;
    EXPECT_EQ(e.file(), path) << what;
    EXPECT_NE(what.find(path), std::string::npos) << what;
    for (const std::string& w : words) {
      EXPECT_NE(what.find(w), std::string::npos) << "missing `" << w << "` in: " << what;
    }
  }
}

TEST(ObjectLibraryTest, ListsModelsSortedAndIgnoresSubfolders) {
  const ObjectLibrary lib(ObjectsDir());
  EXPECT_EQ(lib.ModelNames(), (std::vector<std::string>{"cube", "mug", "screwdriver"}));
  EXPECT_TRUE(lib.Has("mug"));
  EXPECT_FALSE(lib.Has("bad"));  // a folder, not a model
  EXPECT_FALSE(lib.Has("hammer"));
  EXPECT_FALSE(lib.Has("../objects/mug"));
  EXPECT_EQ(lib.dir(), ObjectsDir());
}

TEST(ObjectLibraryTest, MissingFolderHasNoModels) {
  const ObjectLibrary lib(ObjectsDir() + "/no_such_folder");
  EXPECT_TRUE(lib.ModelNames().empty());
  EXPECT_FALSE(lib.Has("mug"));
}

TEST(ObjectLibraryTest, LoadsEveryField) {
  const sim::ObjectModel m = ObjectLibrary(ObjectsDir()).Load("screwdriver");
  EXPECT_EQ(m.model, "screwdriver");
  EXPECT_EQ(m.description, "flat-head screwdriver lying on the table");
  EXPECT_DOUBLE_EQ(m.friction, 0.8);
  EXPECT_EQ(m.default_grasp_part, "handle");
  ASSERT_EQ(m.parts.size(), 3u);
  EXPECT_EQ(PartNames(m), (std::vector<std::string>{"handle", "shaft", "tip"}));

  const sim::PartModel& handle = m.parts[0];
  EXPECT_EQ(handle.shape, sim::PartShape::kCylinder);
  EXPECT_EQ(handle.size, (std::array<double, 3>{0.012, 0.04, 0.0}));  // unused entry 0
  EXPECT_EQ(handle.pos, (std::array<double, 3>{-0.03, 0.0, 0.012}));
  EXPECT_EQ(handle.euler_deg, (std::array<double, 3>{0.0, 90.0, 0.0}));
  EXPECT_EQ(handle.rgba, (std::array<double, 4>{0.8, 0.1, 0.1, 1.0}));
  EXPECT_DOUBLE_EQ(handle.mass_kg, 0.05);

  const sim::PartModel& tip = m.parts[2];
  EXPECT_EQ(tip.shape, sim::PartShape::kBox);
  EXPECT_EQ(tip.size, (std::array<double, 3>{0.004, 0.003, 0.001}));
  EXPECT_EQ(tip.euler_deg, (std::array<double, 3>{0.0, 0.0, 0.0}));   // default
  EXPECT_EQ(tip.rgba, (std::array<double, 4>{0.5, 0.5, 0.5, 1.0}));   // default
}

TEST(ObjectLibraryTest, DefaultFriction) {
  const sim::ObjectModel m = ObjectLibrary(ObjectsDir()).Load("cube");
  EXPECT_DOUBLE_EQ(m.friction, 0.8);
}

TEST(ObjectLibraryTest, LoadUnknownModelListsAvailable) {
  try {
    ObjectLibrary(ObjectsDir()).Load("cubes");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.key(), "");
    EXPECT_NE(what.find("unknown object model `cubes`"), std::string::npos) << what;
    EXPECT_NE(what.find("did you mean `cube`?"), std::string::npos) << what;
    EXPECT_NE(what.find("`cube`, `mug`, `screwdriver`"), std::string::npos) << what;
  }
}

TEST(ObjectLibraryTest, FootprintRadius) {
  const ObjectLibrary lib(ObjectsDir());
  // Cube: box corners at (±0.02, ±0.02).
  EXPECT_NEAR(FootprintRadius(lib.Load("cube")), std::hypot(0.02, 0.02), 1e-12);
  // Mug: handle box corner at (0.045, ±0.015) beyond the body's radius 0.03.
  EXPECT_NEAR(FootprintRadius(lib.Load("mug")), std::hypot(0.045, 0.015), 1e-12);
  // Screwdriver: the tip box corner (0.088, ±0.003) beyond the shaft end 0.08 + 0.003.
  EXPECT_NEAR(FootprintRadius(lib.Load("screwdriver")), std::hypot(0.088, 0.003), 1e-12);

  // A cylinder lying along x (euler y = 90 deg) vs standing: end points + radius.
  sim::ObjectModel m;
  sim::PartModel p;
  p.shape = sim::PartShape::kCylinder;
  p.size = {0.01, 0.05, 0.0};
  m.parts = {p};
  EXPECT_NEAR(FootprintRadius(m), 0.01, 1e-12);
  m.parts[0].euler_deg = {0.0, 90.0, 0.0};
  EXPECT_NEAR(FootprintRadius(m), 0.06, 1e-12);
  // A box rotated 45 deg about z: its corner (0.02, 0) -> still at 0.02 * sqrt(2) from O.
  sim::PartModel b;
  b.shape = sim::PartShape::kBox;
  b.size = {0.02, 0.01, 0.01};
  b.euler_deg = {0.0, 0.0, 45.0};
  m.parts = {b};
  EXPECT_NEAR(FootprintRadius(m), std::hypot(0.02, 0.01), 1e-12);
  b.shape = sim::PartShape::kSphere;
  b.size = {0.03, 0.0, 0.0};
  b.pos = {0.03, 0.04, 0.5};
  m.parts = {b};
  EXPECT_NEAR(FootprintRadius(m), 0.05 + 0.03, 1e-12);
}

TEST(ObjectLibraryTest, PartShapeNames) {
  EXPECT_STREQ(sim::PartShapeName(sim::PartShape::kBox), "box");
  EXPECT_STREQ(sim::PartShapeName(sim::PartShape::kCylinder), "cylinder");
  EXPECT_STREQ(sim::PartShapeName(sim::PartShape::kCapsule), "capsule");
  EXPECT_STREQ(sim::PartShapeName(sim::PartShape::kSphere), "sphere");
  EXPECT_STREQ(sim::PartShapeName(sim::PartShape::kEllipsoid), "ellipsoid");
}

TEST(ObjectLibraryTest, ShapeNamesRoundTripThroughTheReader) {
  for (const sim::PartShape shape :
       {sim::PartShape::kBox, sim::PartShape::kCylinder, sim::PartShape::kCapsule,
        sim::PartShape::kSphere, sim::PartShape::kEllipsoid}) {
    const int n = shape == sim::PartShape::kSphere ? 1
                  : (shape == sim::PartShape::kBox || shape == sim::PartShape::kEllipsoid) ? 3
                                                                                           : 2;
    std::string size = "[0.01";
    for (int i = 1; i < n; ++i) size += ", 0.02";
    size += "]";
    const std::string text = std::string(R"({"schema_version": 1, "model": "m",
        "default_grasp_part": "p", "parts": [{"name": "p", "shape": ")") +
                             sim::PartShapeName(shape) + R"(", "size": )" + size +
                             R"(, "pos": [0, 0, 0.01], "mass_kg": 0.1}]})";
    const sim::ObjectModel m = ParseObjectModel(text, "m.json", "m");
    EXPECT_EQ(m.parts[0].shape, shape) << sim::PartShapeName(shape);
  }
}

// Every model the lead ships in assets/objects must read cleanly.
TEST(ObjectLibraryTest, ShippedAssetsAreValid) {
  const ObjectLibrary lib(std::string(irl::test_support::AssetsDir()) + "/objects");
  const std::vector<std::string> names = lib.ModelNames();
  if (names.empty()) GTEST_SKIP() << "no models in " << lib.dir();
  for (const std::string& name : names) {
    try {
      const sim::ObjectModel m = lib.Load(name);
      EXPECT_EQ(m.model, name);
      EXPECT_GT(FootprintRadius(m), 0.0) << name;
    } catch (const InputError& e) {
      ADD_FAILURE() << e.what();
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Bad object files: one per error class.

TEST(ObjectFileErrorTest, MissingFile) {
  try {
    ReadObjectModel(ObjectsDir() + "/nothing.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "");
    EXPECT_NE(std::string(e.what()).find("no such file"), std::string::npos) << e.what();
  }
}

TEST(ObjectFileErrorTest, ModelNotFileStem) {
  ExpectObjectError("wrong_model", "model",
                    {"found `mug`", "expected `wrong_model`", "file name"});
}

TEST(ObjectFileErrorTest, UnsupportedSchemaVersion) {
  ExpectObjectError("bad_schema", "schema_version",
                    {"unsupported schema_version 2; this irlbench reads 1"});
}

TEST(ObjectFileErrorTest, UnknownKey) {
  ExpectObjectError("unknown_key", "frcition", {"unknown key `frcition`", "did you mean `friction`?"});
}

TEST(ObjectFileErrorTest, UnknownShape) {
  ExpectObjectError("bad_shape", "parts[0].shape",
                    {"unknown shape `cylindre`", "did you mean `cylinder`?", "`ellipsoid`"});
}

TEST(ObjectFileErrorTest, SizeCountForShape) {
  ExpectObjectError("bad_size_count", "parts[0].size",
                    {"found 3 numbers", "a cylinder takes [radius, half-length]"});
}

TEST(ObjectFileErrorTest, SizeOutOfRange) {
  ExpectObjectError("bad_size_range", "parts[1].size[1]", {"found 0.6", "(0, 0.5]"});
}

TEST(ObjectFileErrorTest, EulerWrongLength) {
  ExpectObjectError("bad_euler", "parts[0].euler_deg", {"found 2 entries", "exactly 3"});
}

TEST(ObjectFileErrorTest, DuplicatePartName) {
  ExpectObjectError("duplicate_part", "parts[1].name",
                    {"duplicate part name `body`", "parts[0]"});
}

TEST(ObjectFileErrorTest, DefaultGraspPartNotAPart) {
  ExpectObjectError("bad_default_part", "default_grasp_part",
                    {"`hndle` is not a part of `bad_default_part`", "did you mean `handle`?",
                     "`body`, `handle`"});
}

TEST(ObjectFileErrorTest, MissingDefaultGraspPart) {
  ExpectObjectError("missing_default_part", "default_grasp_part",
                    {"missing required key `default_grasp_part`"});
}

TEST(ObjectFileErrorTest, RgbaOutOfRange) {
  ExpectObjectError("bad_rgba", "parts[1].rgba[1]", {"found 1.5", "[0, 1]"});
}

TEST(ObjectFileErrorTest, MassNotPositive) {
  ExpectObjectError("bad_mass", "parts[0].mass_kg", {"found 0", "(0, 10]"});
}

TEST(ObjectFileErrorTest, NoParts) {
  ExpectObjectError("no_parts", "parts", {"found 0 parts", "1 to 16 parts"});
}

TEST(ObjectFileErrorTest, TooManyParts) {
  ExpectObjectError("too_many_parts", "parts", {"found 17 parts", "1 to 16 parts"});
}

}  // namespace
}  // namespace irl::runner
