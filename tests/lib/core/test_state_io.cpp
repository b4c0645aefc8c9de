// Packing-state files: bit-exact round trip, and one specific message for every
// way a file can be incomplete, mistyped, out of range or unreadable.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>

#include "core/atomic_file.hpp"
#include "core/hdf5_file.hpp"
#include "core/hdf5_handles.hpp"
#include "core/provenance.hpp"
#include "core/state_io.hpp"
#include "support/test_support.hpp"

namespace anisogran {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kParticles = 20;

PackingState random_state(std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> radius(0.5e-3, 1.5e-3);
  std::normal_distribution<double> velocity(0.0, 0.1);
  PackingState state;
  state.box.lengths = Vec3(7.0e-3, 9.5e-3, 12.25e-3);
  state.box.strain = Vec3(0.011, -0.02, 1.0 / 3.0);
  state.particles.resize(kParticles);
  for (std::size_t i = 0; i < kParticles; ++i) {
    state.particles.id[i] = static_cast<std::int64_t>(1000 + 7 * i);
    state.particles.radius[i] = radius(random);
    state.particles.mass[i] = 2000.0 * 4.0 / 3.0 * M_PI * std::pow(state.particles.radius[i], 3);
    for (int a = 0; a < 3; ++a) {
      std::uniform_real_distribution<double> inside(0.0, state.box.lengths[a]);
      state.particles.position[i][a] = inside(random);
      state.particles.velocity[i][a] = velocity(random);
    }
  }
  state.scene_yaml = "name: paper\ncontact: {normal: {law: linear_spring_dashpot}}\n";
  state.step = 123456789012;
  state.time = 0.1 + 1e-17;
  const char* argv[] = {"test_state_io", "--out", "x.h5"};
  state.provenance = make_provenance("test_state_io", 3, argv, {});
  return state;
}

std::string read_error(const std::string& path) {
  try {
    read_state(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

std::string write_error(const std::string& path, const PackingState& state,
                        const ParticleFields& fields = {}) {
  try {
    write_state(path, state, fields);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

// A message starts with the file's name and contains the expected part.
void expect_message(const std::string& message, const std::string& path, const std::string& part) {
  EXPECT_EQ(message.rfind(path, 0), 0u) << message;
  EXPECT_NE(message.find(part), std::string::npos)
      << "message: " << message << "\nexpected to contain: " << part;
}

std::vector<std::string> folder_contents(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder))
    names.push_back(entry.path().filename().string());
  return names;
}

// Opens a valid file for editing with the HDF5 C API (as a damaged file would be made).
void edit(const std::string& path, const std::function<void(hid_t)>& change) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  hdf5::Handle file = hdf5::file_handle(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT));
  ASSERT_TRUE(file.valid());
  change(file.get());
}

void replace_dataset(hid_t file, const char* name, hid_t type, std::vector<hsize_t> shape,
                     const void* data, hid_t memory_type) {
  ASSERT_GE(H5Ldelete(file, name, H5P_DEFAULT), 0);
  hdf5::Handle space = hdf5::dataspace_handle(
      H5Screate_simple(static_cast<int>(shape.size()), shape.data(), nullptr));
  hdf5::Handle dataset = hdf5::dataset_handle(
      H5Dcreate2(file, name, type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  ASSERT_TRUE(dataset.valid());
  ASSERT_GE(H5Dwrite(dataset.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), 0);
}

void overwrite_doubles(hid_t file, const char* name, const std::vector<double>& values) {
  hdf5::Handle dataset = hdf5::dataset_handle(H5Dopen2(file, name, H5P_DEFAULT));
  ASSERT_GE(
      H5Dwrite(dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), 0);
}

std::vector<double> flat(const std::vector<Vec3>& vectors) {
  std::vector<double> values;
  for (const Vec3& v : vectors) values.insert(values.end(), v.data(), v.data() + 3);
  return values;
}

class StateFile : public ::testing::Test {
 protected:
  void SetUp() override {
    state = random_state(42);
    write_state(path, state);
  }
  testing::ScratchDir dir;
  std::string path = dir.file("state.h5");
  PackingState state;
};

TEST_F(StateFile, RoundTripIsBitExact) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const PackingState original = random_state(seed);
    const std::string file = dir.file("round_trip_" + std::to_string(seed) + ".h5");
    write_state(file, original);
    const PackingState back = read_state(file);
    const auto same_bits = [](const void* a, const void* b, std::size_t bytes) {
      return std::memcmp(a, b, bytes) == 0;
    };
    ASSERT_EQ(back.particles.size(), kParticles);
    EXPECT_EQ(back.particles.id, original.particles.id);
    EXPECT_TRUE(same_bits(back.particles.radius.data(), original.particles.radius.data(),
                          kParticles * sizeof(double)));
    EXPECT_TRUE(same_bits(back.particles.mass.data(), original.particles.mass.data(),
                          kParticles * sizeof(double)));
    const auto positions = flat(back.particles.position);
    const auto velocities = flat(back.particles.velocity);
    EXPECT_TRUE(same_bits(positions.data(), flat(original.particles.position).data(),
                          positions.size() * sizeof(double)));
    EXPECT_TRUE(same_bits(velocities.data(), flat(original.particles.velocity).data(),
                          velocities.size() * sizeof(double)));
    EXPECT_TRUE(same_bits(back.box.lengths.data(), original.box.lengths.data(), 24));
    EXPECT_TRUE(same_bits(back.box.strain.data(), original.box.strain.data(), 24));
    EXPECT_TRUE(same_bits(&back.time, &original.time, sizeof(double)));
    EXPECT_EQ(back.step, original.step);
    EXPECT_EQ(back.scene_yaml, original.scene_yaml);
    EXPECT_EQ(back.provenance.tool, original.provenance.tool);
    EXPECT_EQ(back.provenance.tool_version, original.provenance.tool_version);
    EXPECT_EQ(back.provenance.command_line, original.provenance.command_line);
    EXPECT_EQ(back.provenance.created, original.provenance.created);
    EXPECT_EQ(back.provenance.parent_sha256, original.provenance.parent_sha256);
  }
}

// A frictional state (format version 2): angular velocities and the contact history read back
// bit for bit; a frictionless one is still written as version 1, with neither.
TEST_F(StateFile, FrictionalStateRoundTripsAsVersionTwo) {
  PackingState original = random_state(4);
  std::mt19937_64 random(5);
  std::normal_distribution<double> spin(0.0, 100.0), stretch(0.0, 1e-6);
  for (std::size_t i = 0; i < kParticles; ++i)
    original.particles.angular_velocity.push_back(Vec3(spin(random), spin(random), spin(random)));
  for (std::size_t i = 0; i + 1 < kParticles; i += 3) {
    original.contact_history.ids.push_back(
        {original.particles.id[i], original.particles.id[i + 1]});
    original.contact_history.tangential_displacement.push_back(
        Vec3(stretch(random), stretch(random), stretch(random)));
  }
  const std::string file = dir.file("frictional.h5");
  write_state(file, original);
  {
    const hdf5::FileReader reader(file, "packing-state", kStateFormatVersion,
                                  kOldestStateFormatVersion);
    EXPECT_EQ(reader.version(), 2);
  }
  const PackingState back = read_state(file);
  ASSERT_EQ(back.particles.angular_velocity.size(), kParticles);
  EXPECT_EQ(std::memcmp(flat(back.particles.angular_velocity).data(),
                        flat(original.particles.angular_velocity).data(),
                        3 * kParticles * sizeof(double)),
            0);
  EXPECT_EQ(back.contact_history.ids, original.contact_history.ids);
  ASSERT_EQ(back.contact_history.size(), original.contact_history.size());
  EXPECT_EQ(std::memcmp(flat(back.contact_history.tangential_displacement).data(),
                        flat(original.contact_history.tangential_displacement).data(),
                        3 * original.contact_history.size() * sizeof(double)),
            0);

  const hdf5::FileReader frictionless(path, "packing-state", kStateFormatVersion,
                                      kOldestStateFormatVersion);
  EXPECT_EQ(frictionless.version(), 1);
  EXPECT_FALSE(frictionless.exists("/particles/angular_velocity"));
  EXPECT_FALSE(frictionless.exists("/contact_history"));
  EXPECT_TRUE(read_state(path).particles.angular_velocity.empty());
}

// Both or neither: a file with a contact history but no angular velocities is damaged, not
// frictionless, and is refused on read (measure, shear and every reader), naming the group.
TEST_F(StateFile, ContactHistoryWithoutAngularVelocityIsRefused) {
  PackingState frictional = state;
  frictional.particles.angular_velocity.assign(frictional.particles.size(), Vec3::Zero());
  frictional.contact_history.ids = {{frictional.particles.id[0], frictional.particles.id[1]}};
  frictional.contact_history.tangential_displacement = {Vec3(1e-7, 0, 0)};
  const std::string file = dir.file("frictional.h5");
  write_state(file, frictional);
  edit(file,
       [](hid_t h5) { ASSERT_GE(H5Ldelete(h5, "/particles/angular_velocity", H5P_DEFAULT), 0); });
  expect_message(read_error(file), file,
                 "group /contact_history: a contact history without /particles/angular_velocity");
}

TEST_F(StateFile, ContactHistoryOfUnknownOrUnsortedPairsIsRefused) {
  PackingState frictional = state;
  frictional.particles.angular_velocity.assign(frictional.particles.size(), Vec3::Zero());
  frictional.contact_history.ids = {{frictional.particles.id[1], frictional.particles.id[0]}};
  frictional.contact_history.tangential_displacement = {Vec3::Zero()};
  const std::string out = dir.file("history.h5");
  expect_message(write_error(out, frictional), out, "expected first id < second id");
  frictional.contact_history.ids = {{-5, frictional.particles.id[0]}};
  expect_message(write_error(out, frictional), out, "expected ids of particles of the state");
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(StateFile, ParentHashesRoundTrip) {
  const std::string input = dir.file("input with spaces;=.h5");
  fs::copy_file(path, input);
  PackingState child = state;
  const char* argv[] = {"relax"};
  child.provenance = make_provenance("relax", 1, argv, {input, path});
  const std::string out = dir.file("child.h5");
  write_state(out, child);
  const PackingState back = read_state(out);
  ASSERT_EQ(back.provenance.parent_sha256.size(), 2u);
  EXPECT_EQ(back.provenance.parent_sha256.at(input), sha256_file(path));
  EXPECT_EQ(back.provenance.parent_sha256.at(path), sha256_file(path));
}

TEST_F(StateFile, RunRecordRoundTripsWithTheWriterWallTime) {
  PackingState child = state;
  child.provenance.run_record = {{"relax_steps", 12000.0}, {"relax_kinetic_ratio", 3.5e-9}};
  const std::string out = dir.file("recorded.h5");
  const double before = seconds_since_start();
  write_state(out, child);
  const double after = seconds_since_start();
  const auto record = read_state(out).provenance.run_record;
  ASSERT_EQ(record.size(), 3u);
  EXPECT_EQ(record.at("relax_steps"), 12000.0);
  EXPECT_EQ(record.at("relax_kinetic_ratio"), 3.5e-9);
  // wall_time_s is taken at the write: between the two clock readings around it
  EXPECT_GE(record.at("wall_time_s"), before);
  EXPECT_LE(record.at("wall_time_s"), after);
}

TEST_F(StateFile, EveryMissingDatasetIsNamed) {
  for (const char* name :
       {"/scene", "/box/lengths", "/box/strain", "/particles/id", "/particles/radius",
        "/particles/mass", "/particles/position", "/particles/velocity"}) {
    SCOPED_TRACE(name);
    const std::string copy = dir.file("copy.h5");
    fs::copy_file(path, copy, fs::copy_options::overwrite_existing);
    edit(copy, [&](hid_t file) { ASSERT_GE(H5Ldelete(file, name, H5P_DEFAULT), 0); });
    expect_message(read_error(copy), copy, std::string("dataset ") + name + ": missing");
  }
  edit(path, [](hid_t file) { ASSERT_GE(H5Ldelete(file, "/provenance", H5P_DEFAULT), 0); });
  expect_message(read_error(path), path, "group /provenance/parent_sha256: missing");
}

TEST_F(StateFile, EveryMissingRootAttributeIsNamed) {
  for (const char* name : {"format", "format_version", "step", "time", "tool", "tool_version",
                           "command_line", "created"}) {
    SCOPED_TRACE(name);
    const std::string copy = dir.file("copy.h5");
    fs::copy_file(path, copy, fs::copy_options::overwrite_existing);
    edit(copy, [&](hid_t file) { ASSERT_GE(H5Adelete(file, name), 0); });
    expect_message(read_error(copy), copy, std::string("attribute '") + name + "' of /: missing");
  }
}

TEST_F(StateFile, RadiusStoredAsInt32IsRejected) {
  const std::vector<std::int32_t> radius(kParticles, 1);
  edit(path, [&](hid_t file) {
    replace_dataset(file, "/particles/radius", H5T_STD_I32LE, {kParticles}, radius.data(),
                    H5T_NATIVE_INT32);
  });
  expect_message(read_error(path), path,
                 "dataset /particles/radius: expected float64, found int32");
}

TEST_F(StateFile, IdStoredAsFloatIsRejected) {
  const std::vector<double> id(kParticles, 1.0);
  edit(path, [&](hid_t file) {
    replace_dataset(file, "/particles/id", H5T_IEEE_F64LE, {kParticles}, id.data(),
                    H5T_NATIVE_DOUBLE);
  });
  expect_message(read_error(path), path, "dataset /particles/id: expected int64, found float64");
}

TEST_F(StateFile, PositionWithTwoColumnsIsRejected) {
  const std::vector<double> position(2 * kParticles, 1e-3);
  edit(path, [&](hid_t file) {
    replace_dataset(file, "/particles/position", H5T_IEEE_F64LE, {kParticles, 2}, position.data(),
                    H5T_NATIVE_DOUBLE);
  });
  expect_message(read_error(path), path,
                 "dataset /particles/position: expected shape [N,3] (N = 20 from "
                 "/particles/radius) = [20,3], found [20,2]");
}

TEST_F(StateFile, MassOfWrongLengthIsRejected) {
  const std::vector<double> mass(kParticles - 1, 1e-6);
  edit(path, [&](hid_t file) {
    replace_dataset(file, "/particles/mass", H5T_IEEE_F64LE, {kParticles - 1}, mass.data(),
                    H5T_NATIVE_DOUBLE);
  });
  expect_message(read_error(path), path,
                 "dataset /particles/mass: expected shape [N] (N = 20 from /particles/radius) = "
                 "[20], found [19]");
}

TEST_F(StateFile, RadiusOfRankTwoIsRejected) {
  const std::vector<double> radius(kParticles, 1e-3);
  edit(path, [&](hid_t file) {
    replace_dataset(file, "/particles/radius", H5T_IEEE_F64LE, {kParticles, 1}, radius.data(),
                    H5T_NATIVE_DOUBLE);
  });
  expect_message(read_error(path), path,
                 "dataset /particles/radius: expected shape [N], found [20,1]");
}

TEST_F(StateFile, BoxWithTwoLengthsIsRejected) {
  const std::vector<double> lengths = {1.0, 1.0};
  edit(path, [&](hid_t file) {
    replace_dataset(file, "/box/lengths", H5T_IEEE_F64LE, {2}, lengths.data(), H5T_NATIVE_DOUBLE);
  });
  expect_message(read_error(path), path, "dataset /box/lengths: expected shape [3], found [2]");
}

TEST_F(StateFile, SceneThatIsNotTextIsRejected) {
  const double number = 1.0;
  edit(path, [&](hid_t file) {
    replace_dataset(file, "/scene", H5T_IEEE_F64LE, {1}, &number, H5T_NATIVE_DOUBLE);
  });
  expect_message(read_error(path), path, "dataset /scene: expected a string, found float64");
}

void replace_root_attribute(hid_t file, const char* name, hid_t type, const void* value,
                            hid_t memory_type) {
  ASSERT_GE(H5Adelete(file, name), 0);
  hdf5::Handle space = hdf5::dataspace_handle(H5Screate(H5S_SCALAR));
  hdf5::Handle attribute =
      hdf5::attribute_handle(H5Acreate2(file, name, type, space.get(), H5P_DEFAULT, H5P_DEFAULT));
  ASSERT_GE(H5Awrite(attribute.get(), memory_type, value), 0);
}

void replace_root_string(hid_t file, const char* name, const char* value) {
  hdf5::Handle type = hdf5::datatype_handle(H5Tcopy(H5T_C_S1));
  H5Tset_size(type.get(), std::strlen(value) + 1);
  replace_root_attribute(file, name, type.get(), value, type.get());
}

TEST_F(StateFile, OtherFormatIsRejected) {
  edit(path, [](hid_t file) { replace_root_string(file, "format", "series"); });
  expect_message(read_error(path), path,
                 "attribute 'format' of /: expected \"packing-state\", found \"series\"");
}

TEST_F(StateFile, NewerFormatVersionIsRejected) {
  const std::int64_t version = 3;
  edit(path, [&](hid_t file) {
    replace_root_attribute(file, "format_version", H5T_STD_I64LE, &version, H5T_NATIVE_INT64);
  });
  expect_message(read_error(path), path,
                 "attribute 'format_version' of /: 3 is newer than this build reads (2)");
}

TEST_F(StateFile, StepAsTextIsRejected) {
  edit(path, [](hid_t file) { replace_root_string(file, "step", "12"); });
  expect_message(read_error(path), path,
                 "attribute 'step' of /: expected an integer, found a string");
}

TEST_F(StateFile, NonFiniteTimeIsRejected) {
  const double time = NAN;
  edit(path, [&](hid_t file) {
    replace_root_attribute(file, "time", H5T_IEEE_F64LE, &time, H5T_NATIVE_DOUBLE);
  });
  expect_message(read_error(path), path, "attribute 'time' of /: expected a finite time >= 0 s");
}

TEST_F(StateFile, NanRadiusIsRejected) {
  state.particles.radius[3] = NAN;
  edit(path,
       [&](hid_t file) { overwrite_doubles(file, "/particles/radius", state.particles.radius); });
  expect_message(read_error(path), path,
                 "dataset /particles/radius: particle 3 (id 1021): radius = nan: expected a "
                 "finite radius > 0 m");
}

TEST_F(StateFile, NegativeRadiusIsRejected) {
  state.particles.radius[4] = -1e-3;
  edit(path,
       [&](hid_t file) { overwrite_doubles(file, "/particles/radius", state.particles.radius); });
  expect_message(read_error(path), path,
                 "dataset /particles/radius: particle 4 (id 1028): radius = -0.001");
}

TEST_F(StateFile, ZeroMassIsRejected) {
  state.particles.mass[0] = 0.0;
  edit(path, [&](hid_t file) { overwrite_doubles(file, "/particles/mass", state.particles.mass); });
  expect_message(read_error(path), path,
                 "dataset /particles/mass: particle 0 (id 1000): mass = 0: expected a finite "
                 "mass > 0 kg");
}

TEST_F(StateFile, PositionOnTheUpperFaceIsRejected) {
  state.particles.position[5].y() = state.box.lengths.y();
  edit(path, [&](hid_t file) {
    overwrite_doubles(file, "/particles/position", flat(state.particles.position));
  });
  expect_message(read_error(path), path,
                 "dataset /particles/position: particle 5 (id 1035): y = 0.0095: expected a "
                 "finite position in [0, 0.0095) m");
}

TEST_F(StateFile, InfiniteVelocityIsRejected) {
  state.particles.velocity[2].z() = INFINITY;
  edit(path, [&](hid_t file) {
    overwrite_doubles(file, "/particles/velocity", flat(state.particles.velocity));
  });
  expect_message(read_error(path), path,
                 "dataset /particles/velocity: particle 2 (id 1014): z = inf");
}

TEST_F(StateFile, DuplicateIdsAreRejected) {
  std::vector<std::int64_t> ids = state.particles.id;
  ids[7] = ids[2];
  edit(path, [&](hid_t file) {
    replace_dataset(file, "/particles/id", H5T_STD_I64LE, {kParticles}, ids.data(),
                    H5T_NATIVE_INT64);
  });
  expect_message(read_error(path), path,
                 "dataset /particles/id: id 1014 appears twice (particles 2 and 7)");
}

TEST_F(StateFile, BoxNotLargerThanTwiceTheLargestDiameterIsRejected) {
  double largest = 0.0;
  for (double r : state.particles.radius) largest = std::max(largest, r);
  // Exactly 2 d_max: the minimum image is already ambiguous.
  const std::vector<double> lengths = {4.0 * largest, 1.0, 1.0};
  edit(path, [&](hid_t file) { overwrite_doubles(file, "/box/lengths", lengths); });
  expect_message(read_error(path), path, "dataset /box/lengths: L_x = ");
  expect_message(read_error(path), path, "is not larger than twice the largest diameter");
}

TEST_F(StateFile, NanStrainIsRejected) {
  edit(path, [](hid_t file) { overwrite_doubles(file, "/box/strain", {0.0, NAN, 0.0}); });
  expect_message(read_error(path), path, "dataset /box/strain: y component = nan");
}

TEST_F(StateFile, ParentHashThatIsNotHexIsRejected) {
  edit(path, [](hid_t file) {
    hdf5::Handle group =
        hdf5::group_handle(H5Gopen2(file, "/provenance/parent_sha256", H5P_DEFAULT));
    hdf5::Handle type = hdf5::datatype_handle(H5Tcopy(H5T_C_S1));
    H5Tset_size(type.get(), 4);
    hdf5::Handle space = hdf5::dataspace_handle(H5Screate(H5S_SCALAR));
    hdf5::Handle attribute = hdf5::attribute_handle(
        H5Acreate2(group.get(), "in.h5", type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT));
    ASSERT_GE(H5Awrite(attribute.get(), type.get(), "xyz"), 0);
  });
  expect_message(read_error(path), path,
                 "attribute 'in.h5' of /provenance/parent_sha256: expected 64 lower-case hex "
                 "digits (SHA-256), found \"xyz\"");
}

TEST_F(StateFile, TruncatedFileIsRejected) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string truncated = dir.file("truncated.h5");
  std::ofstream(truncated, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  expect_message(read_error(truncated), truncated,
                 "cannot open the HDF5 file: truncated or damaged");
}

TEST(StateRead, TextFileIsNotHdf5) {
  testing::ScratchDir dir;
  const std::string path = dir.file("state.h5");
  std::ofstream(path) << "name: paper\n";
  expect_message(read_error(path), path, "not an HDF5 file");
}

TEST(StateRead, MissingAndEmptyFiles) {
  testing::ScratchDir dir;
  expect_message(read_error(dir.file("absent.h5")), dir.file("absent.h5"), ": no such file");
  std::ofstream(dir.file("empty.h5")).close();
  expect_message(read_error(dir.file("empty.h5")), dir.file("empty.h5"), "file is empty");
  expect_message(read_error(dir.path().string()), dir.path().string(), "is a folder");
}

// ---- writing

class StateWrite : public ::testing::Test {
 protected:
  // The message names the output and the dataset, and the folder stays empty.
  void expect_refused(const PackingState& bad, const std::string& part) {
    const std::string out = dir.file("out.h5");
    expect_message(write_error(out, bad), out, part);
    EXPECT_TRUE(folder_contents(dir.path()).empty());
  }
  testing::ScratchDir dir;
  PackingState state = random_state(7);
};

TEST_F(StateWrite, NonFiniteValuesAreRefusedAndLeaveNothing) {
  PackingState bad = state;
  bad.particles.radius[1] = NAN;
  expect_refused(bad, "refusing to write: dataset /particles/radius: particle 1");
  bad = state;
  bad.particles.mass[1] = INFINITY;
  expect_refused(bad, "refusing to write: dataset /particles/mass: particle 1");
  bad = state;
  bad.particles.velocity[0].x() = NAN;
  expect_refused(bad, "refusing to write: dataset /particles/velocity: particle 0");
  bad = state;
  bad.particles.position[0].x() = NAN;
  expect_refused(bad, "refusing to write: dataset /particles/position: particle 0");
  bad = state;
  bad.box.strain.z() = NAN;
  expect_refused(bad, "refusing to write: dataset /box/strain");
  bad = state;
  bad.time = NAN;
  expect_refused(bad, "refusing to write: attribute 'time' of /");
  bad = state;
  bad.provenance.run_record["volume_drift"] = NAN;
  expect_refused(bad, "refusing to write: run record volume_drift is nan");
}

TEST_F(StateWrite, InconsistentStatesAreRefusedAndLeaveNothing) {
  PackingState bad = state;
  bad.box.lengths.z() = 4e-3;
  expect_refused(bad, "refusing to write: dataset /box/lengths: L_z = 0.004 m is not larger");
  bad = state;
  bad.particles.id[3] = bad.particles.id[0];
  expect_refused(bad, "refusing to write: dataset /particles/id: id 1000 appears twice");
  bad = state;
  bad.particles.mass.pop_back();
  expect_refused(bad, "refusing to write: particle arrays differ in length");
  bad = state;
  bad.scene_yaml.clear();
  expect_refused(bad, "refusing to write: the state has no scene");
  bad = state;
  bad.provenance = Provenance{};
  expect_refused(bad, "provenance has no tool or creation time");
}

// The per-particle fields for viewers: written beside the state (with the vertex list of the
// XDMF sidecar), ignored by the reader, refused when not one finite entry per particle.
TEST_F(StateWrite, ParticleFieldsAreWrittenBesideTheState) {
  ParticleFields fields;
  for (std::size_t i = 0; i < kParticles; ++i) {
    fields.contacts.push_back(static_cast<std::int64_t>(i % 5));
    Mat3 s;
    s << 1, 2, 3, 2, 5, 6, 3, 6, 9 + static_cast<double>(i);
    fields.stress.push_back(s);
  }
  const std::string out = dir.file("out.h5");
  write_state(out, state, fields);
  const hdf5::FileReader reader(out, "packing-state", kStateFormatVersion,
                                kOldestStateFormatVersion);
  const auto contacts = reader.int64_dataset("/particles/contacts");
  EXPECT_EQ(contacts.values, fields.contacts);
  const auto stress = reader.float64_dataset("/particles/stress");
  ASSERT_EQ(stress.shape, (std::vector<hsize_t>{kParticles, 9}));
  EXPECT_EQ(stress.values[9 * 3 + 8], 12.0);  // row-major: zz of particle 3
  EXPECT_EQ(stress.values[9 * 3 + 1], 2.0);   // xy
  const auto vertex = reader.int64_dataset("/particles/vertex");
  ASSERT_EQ(vertex.values.size(), kParticles);
  EXPECT_EQ(vertex.values.back(), static_cast<std::int64_t>(kParticles - 1));
  EXPECT_EQ(read_state(out).particles.position, state.particles.position);
  fs::remove(out);

  ParticleFields bad = fields;
  bad.stress[4](1, 2) = NAN;
  expect_message(write_error(out, state, bad), out,
                 "refusing to write: dataset /particles/stress: particle 4: non-finite");
  bad = fields;
  bad.contacts.pop_back();
  expect_message(write_error(out, state, bad), out,
                 "refusing to write: dataset /particles/contacts: 19 entries, expected one per "
                 "particle (20)");
  EXPECT_TRUE(folder_contents(dir.path()).empty());
}

TEST_F(StateWrite, PositionsOutsideTheBoxAreWrapped) {
  state.particles.position[0] = Vec3(-1e-3, state.box.lengths.y() + 2e-3, 5e-3);
  write_state(dir.file("out.h5"), state);
  const PackingState back = read_state(dir.file("out.h5"));
  EXPECT_DOUBLE_EQ(back.particles.position[0].x(), state.box.lengths.x() - 1e-3);
  EXPECT_DOUBLE_EQ(back.particles.position[0].y(), 2e-3);
  EXPECT_EQ(back.particles.position[0].z(), 5e-3);
  EXPECT_EQ(back.particles.position[1], state.particles.position[1]);
}

TEST_F(StateWrite, OverwritesAnExistingOutputCompletely) {
  const std::string out = dir.file("out.h5");
  write_state(out, random_state(1));
  write_state(out, state);
  EXPECT_EQ(read_state(out).particles.radius, state.particles.radius);
  EXPECT_EQ(folder_contents(dir.path()), std::vector<std::string>{"out.h5"});
}

TEST_F(StateWrite, RefusesToOverwriteAnInput) {
  const std::string input = dir.file("in.h5");
  write_state(input, state);
  const std::string hash_before = sha256_file(input);
  fs::create_directory(dir.path() / "sub");
  fs::create_symlink(input, dir.path() / "link.h5");
  const char* argv[] = {"relax", "--in", input.c_str()};
  state.provenance = make_provenance("relax", 3, argv, {input});
  for (const std::string& out : {input, dir.file("sub/../in.h5"), dir.file("link.h5")}) {
    SCOPED_TRACE(out);
    expect_message(write_error(out, state), out,
                   "refusing to write: it is the input file '" + input + "'");
  }
  EXPECT_EQ(sha256_file(input), hash_before);
  EXPECT_EQ(folder_contents(dir.path()).size(), 3u);  // in.h5, link.h5, sub: no temporary
}

TEST_F(StateWrite, MissingFolderIsAnError) {
  expect_message(write_error(dir.file("no/such/out.h5"), state), dir.file("no/such/out.h5"),
                 "does not exist");
}

// A failure inside HDF5 in the middle of writing (an attribute that cannot be
// named) still leaves no file and no temporary behind.
TEST_F(StateWrite, FailureWhileWritingLeavesNothing) {
  state.provenance.parent_sha256[""] = std::string(64, '0');
  expect_refused(state, "attribute '' of /provenance/parent_sha256: cannot be written");
}

TEST(AtomicFile, FailingWriterLeavesTargetUntouched) {
  testing::ScratchDir dir;
  const std::string target = dir.file("target.txt");
  std::ofstream(target) << "old";
  EXPECT_THROW(write_file_atomically(target,
                                     [](const std::string& temporary) {
                                       std::ofstream(temporary) << "half";
                                       throw Error("disk on fire");
                                     }),
               Error);
  EXPECT_EQ(folder_contents(dir.path()), std::vector<std::string>{"target.txt"});
  std::ifstream in(target);
  std::string text;
  in >> text;
  EXPECT_EQ(text, "old");
}

}  // namespace
}  // namespace anisogran
