#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

#include "glovebridge/model/default_model.hpp"
#include "glovebridge/model/model_file.hpp"
#include "test_models.hpp"

namespace glovebridge::model {

namespace {

std::string error_of(const std::string& text) {
  try {
    model::parse_model(text, "m.gbm");
  } catch (const model::ModelFileError& e) {
    return e.what();
  }
  return "";
}

// The body of a model file without its checksum line; tests edit the body and
// re-seal it (with_checksum) so each reaches the check it is aimed at.
std::string reseal(std::string text) { return text.substr(0, text.rfind("checksum crc32")); }

std::string with_checksum(const std::string& body);

}  // namespace

TEST(ModelFile, RoundTripsExactly) {
  auto spec = test_models::curved_model(3, 17, 6);
  spec.provenance = "line one\nline two";
  spec.clamp_cubics = true;
  const std::string text = model::format_model(spec);
  const auto back = model::parse_model(text, "x");
  EXPECT_EQ(model::format_model(back), text);
  EXPECT_EQ(back.motions.size(), 3u);
  EXPECT_EQ(back.motions[1].trajectory[7], spec.motions[1].trajectory[7]);
  EXPECT_EQ(back.motions[2].cubic[4][1].c, spec.motions[2].cubic[4][1].c);
  EXPECT_EQ(back.provenance, spec.provenance);
  EXPECT_TRUE(back.clamp_cubics);
}

TEST(ModelFile, NaturalPartsRoundTrip) {
  // The mix's open-hand reset and square terms in the maps are written only
  // when present, so an affine model without a reset reads as it always did.
  auto spec = test_models::natural_variant(test_models::curved_model(2, 5, 4), 4);
  const std::string affine = model::format_model(spec);
  EXPECT_NE(affine.find("mix filter 20 0.94999999999999996\n"), std::string::npos);
  spec.mix.reset = 0.15;
  spec.motions[1].map.w2[3] = {0.5, -1.25, 0, 0, 2};
  const std::string text = model::format_model(spec);
  const auto back = model::parse_model(text, "x");
  EXPECT_EQ(model::format_model(back), text);
  EXPECT_DOUBLE_EQ(back.mix.reset, 0.15);
  EXPECT_EQ(back.motions[1].map.w2[3], spec.motions[1].map.w2[3]);
  EXPECT_TRUE(back.motions[1].map.has_squares());
  EXPECT_FALSE(back.motions[0].map.has_squares());
  const auto plain = model::parse_model(affine, "x");
  EXPECT_EQ(plain.mix.reset, 0.0);
}

TEST(ModelFile, DefaultModelParsesAndHasItsFiveObjects) {
  // Fitted from the West/Hogan recordings: one trajectory per object, named
  // MOTION/OBJECT, of four key motions (PROVENANCE.md).
  const auto& spec = model::default_model();
  ASSERT_EQ(spec.motions.size(), 5u);
  EXPECT_EQ(spec.motions[0].name, "grip/screwdriver");
  std::set<std::string> keys;
  for (const auto& m : spec.motions) keys.insert(model::key_motion(m.name));
  EXPECT_EQ(keys, (std::set<std::string>{"grip", "harness", "pinch", "scissors"}));
  EXPECT_FALSE(spec.provenance.empty());
}

TEST(ModelFile, ChecksumCatchesAnyEdit) {
  std::string text = model::format_model(test_models::curved_model(2, 5, 1));
  const auto pos = text.find("point ") + 6;
  text[pos] = text[pos] == '9' ? '8' : '9';
  const std::string err = error_of(text);
  EXPECT_NE(err.find("checksum mismatch"), std::string::npos) << err;
}

TEST(ModelFile, TruncatedFileIsRefused) {
  const std::string text = model::format_model(test_models::curved_model(2, 5, 1));
  const std::string err = error_of(text.substr(0, text.size() / 2));
  EXPECT_FALSE(err.empty());
}

namespace {
std::string with_checksum(const std::string& body) {
  // An independent CRC-32 (IEEE 802.3, reflected, as zlib computes it), so the
  // test does not trust the code it checks.
  std::uint32_t crc = 0xFFFFFFFFu;
  for (unsigned char ch : body) {
    crc ^= ch;
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  char buf[48];
  std::snprintf(buf, sizeof buf, "checksum crc32 0x%08x\n", ~crc);
  return body + buf;
}
}  // namespace

struct BadCase {
  const char* edit_from;
  const char* edit_to;
  const char* message;
};

class ModelFileBad : public ::testing::TestWithParam<BadCase> {};

// Edits `text` as the case says and expects the error to name the edited line.
void expect_refused(const std::string& text, const BadCase& bc) {
  std::string body = reseal(text);
  const auto pos = body.find(bc.edit_from);
  ASSERT_NE(pos, std::string::npos) << bc.edit_from;
  body.replace(pos, std::string(bc.edit_from).size(), bc.edit_to);
  int line = 1;
  for (std::size_t i = 0; i < pos; ++i) line += body[i] == '\n';
  const std::string err = error_of(with_checksum(body));
  ASSERT_FALSE(err.empty());
  EXPECT_NE(err.find(bc.message), std::string::npos) << err;
  // The error names the line that was edited.
  EXPECT_NE(err.find("m.gbm:" + std::to_string(line) + ":"), std::string::npos) << err;
}

TEST_P(ModelFileBad, IsRefusedWithLineAndReason) {
  expect_refused(model::format_model(test_models::curved_model(2, 4, 3)), GetParam());
}

class NaturalModelFileBad : public ::testing::TestWithParam<BadCase> {};

TEST_P(NaturalModelFileBad, IsRefusedWithLineAndReason) {
  expect_refused(
      model::format_model(test_models::natural_variant(test_models::curved_model(2, 4, 3), 3)),
      GetParam());
}

INSTANTIATE_TEST_SUITE_P(
    Cases, NaturalModelFileBad,
    ::testing::Values(BadCase{"mix filter 20 0.94999999999999996",
                              "mix filter 20 0.94999999999999996 1.5", "RESET must be 0..1"},
                      BadCase{"mix filter 20 0.94999999999999996",
                              "mix filter 20 0.94999999999999996 0.1 2", "mix filter SIGMA"},
                      BadCase{"map thumb_cmc ", "map thumb_cmc 1 ", "map JOINT BIAS"}),
    [](const ::testing::TestParamInfo<BadCase>& info) {
      return "case" + std::to_string(info.index);
    });

INSTANTIATE_TEST_SUITE_P(
    Cases, ModelFileBad,
    ::testing::Values(
        BadCase{"glovebridge-model 2", "glovebridge-model 9", "not supported"},
        BadCase{"method mixed", "method magic", "method must be mixed, baseline or natural"},
        BadCase{"calibration index ", "calibration pinky ", "not a finger"},
        BadCase{"dip ring ", "dip ring x", "not a number"},
        BadCase{"clamp off", "clamp maybe", "clamp must be on or off"},
        BadCase{"distance polyline", "distance ring", "distance must be polyline or points"},
        BadCase{"method mixed", "method", "expected 'method mixed|baseline|natural'"},
        BadCase{"motion m1 4", "motion m0 4", "given twice"},
        BadCase{"cubic thumb 0", "cubic thumb 7", "SLOT"},
        BadCase{"end\nmotion", "motion", "inside motion"},
        BadCase{"name curved", "wibble curved", "unknown keyword"}),
    [](const ::testing::TestParamInfo<BadCase>& info) {
      return "case" + std::to_string(info.index);
    });

// The once-per-finger (or joint) lines, each given again right after itself.
TEST(ModelFile, ASecondLineForTheSameFingerOrJointIsRefused) {
  const std::string body = reseal(
      model::format_model(test_models::natural_variant(test_models::curved_model(2, 4, 3), 3)));
  for (const std::string line :
       {"calibration ring ", "dip thumb ", "baseline little ", "map index_pip "}) {
    const auto pos = body.find("\n" + line) + 1;
    ASSERT_NE(pos, 0u) << line;
    std::string twice = body;
    twice.insert(pos, body.substr(pos, body.find('\n', pos) - pos + 1));
    const std::string keyword = line.substr(0, line.find(' '));
    const std::string name = line.substr(keyword.size() + 1, line.size() - keyword.size() - 2);
    EXPECT_NE(error_of(with_checksum(twice)).find(keyword + " for " + name + " given twice"),
              std::string::npos)
        << line << ": " << error_of(with_checksum(twice));
  }
}

TEST(ModelFile, MissingFingerIsRefused) {
  std::string body = reseal(model::format_model(test_models::curved_model(1, 3, 3)));
  const auto pos = body.find("baseline ring");
  body.erase(pos, body.find('\n', pos) - pos + 1);
  EXPECT_NE(error_of(with_checksum(body)).find("no baseline line for ring"), std::string::npos);
}

TEST(ModelFile, AtomicWriteLeavesOldFileOnFailureAndNewFileOnSuccess) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("gb_model_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "m.gbm").string();
  const auto good = test_models::curved_model(2, 4, 1);
  model::write_model_file(path, good);
  EXPECT_EQ(model::format_model(model::read_model_file(path)), model::format_model(good));
  // An invalid model is refused before anything is written: the file stays.
  auto bad = good;
  bad.motions.clear();
  EXPECT_THROW(model::write_model_file(path, bad), model::ModelFileError);
  EXPECT_EQ(model::format_model(model::read_model_file(path)), model::format_model(good));
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  // The shared atomic write (files::write_file_atomically) leaves no temporary
  // behind, and a folder that does not exist is a ModelFileError naming it.
  model::write_model_file(path, good);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1);
  try {
    model::write_model_file((dir / "nowhere" / "m.gbm").string(), good);
    ADD_FAILURE() << "wrote into a folder that does not exist";
  } catch (const model::ModelFileError& e) {
    EXPECT_NE(std::string(e.what()).find("nowhere"), std::string::npos) << e.what();
  }
  // Temporaries that killed writers left (RELIABILITY.md, kill -9 during
  // writes): the next write removes those older than ten minutes, keeps a
  // fresh one (a concurrent writer's) and anything not of this target's shape.
  const auto old_time = fs::file_time_type::clock::now() - std::chrono::hours(1);
  for (const char* f : {".m.gbm.AbC123", ".m.gbm.zzzzzz", ".m.gbm.fresh1", ".m.gbm.toolong1",
                        ".other.gbm.AbC123", "m.gbm.AbC123", ".m.gbm.old-01"}) {
    std::ofstream(dir / f) << "half a model";
    if (std::string(f) != ".m.gbm.fresh1") fs::last_write_time(dir / f, old_time);
  }
  model::write_model_file(path, good);
  EXPECT_FALSE(fs::exists(dir / ".m.gbm.AbC123"));
  EXPECT_FALSE(fs::exists(dir / ".m.gbm.zzzzzz"));
  EXPECT_TRUE(fs::exists(dir / ".m.gbm.fresh1"));
  EXPECT_TRUE(fs::exists(dir / ".m.gbm.toolong1"));
  EXPECT_TRUE(fs::exists(dir / ".other.gbm.AbC123"));
  EXPECT_TRUE(fs::exists(dir / "m.gbm.AbC123"));
  EXPECT_TRUE(fs::exists(dir / ".m.gbm.old-01"));  // not mkstemp's letters and digits
  // A symbolic link of the right shape is not removed, nor what it points to.
  std::ofstream(dir / "target.txt") << "keep";
  fs::last_write_time(dir / "target.txt", old_time);
  fs::create_symlink(dir / "target.txt", dir / ".m.gbm.Link01");
  model::write_model_file(path, good);
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir / ".m.gbm.Link01")));
  EXPECT_TRUE(fs::exists(dir / "target.txt"));
  fs::remove(dir / ".m.gbm.Link01");
  fs::remove(dir / "target.txt");
  fs::remove(dir / ".m.gbm.old-01");
  for (const char* f : {".m.gbm.fresh1", ".m.gbm.toolong1", ".other.gbm.AbC123", "m.gbm.AbC123"})
    fs::remove(dir / f);
  // A model read that fails leaves the caller's model as it was.
  model::ModelSpec in_use = good;
  std::ofstream(dir / "broken.gbm") << "glovebridge-model 1\nname x\n";
  try {
    in_use = model::read_model_file((dir / "broken.gbm").string());
  } catch (const model::ModelFileError&) {
  }
  EXPECT_EQ(model::format_model(in_use), model::format_model(good));
  fs::remove_all(dir);
}

// Issue 18: a FIFO at the model path froze the bridge, /dev/zero ate memory.
TEST(ModelFile, ReadRefusesNonRegularAndOversizedFilesWithoutBlocking) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("gb_model_nr_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string fifo = (dir / "m.gbm").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // No writer ever opens the FIFO: a blocking open would hang this test.
  EXPECT_THROW(
      {
        try {
          model::read_model_file(fifo);
        } catch (const model::ModelFileError& e) {
          EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos);
          throw;
        }
      },
      model::ModelFileError);
  EXPECT_THROW(model::read_model_file("/dev/zero"), model::ModelFileError);
  const std::string big = (dir / "big.gbm").string();
  {
    std::ofstream f(big);
    f << model::format_model(model::default_model());
    f << std::string(model::kMaxModelFileBytes, '#');
  }
  try {
    model::read_model_file(big);
    ADD_FAILURE() << "an oversized file was read";
  } catch (const model::ModelFileError& e) {
    EXPECT_NE(std::string(e.what()).find("a model file may have"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace glovebridge::model
