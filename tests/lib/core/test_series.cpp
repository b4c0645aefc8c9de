// Series: building a table, bit-exact HDF5 round trip, CSV text, and refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "core/hdf5_handles.hpp"
#include "core/provenance.hpp"
#include "core/series.hpp"
#include "core/state_io.hpp"
#include "support/test_support.hpp"

namespace anisogran {
namespace {

namespace fs = std::filesystem;

std::string error_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

void expect_contains(const std::string& message, const std::string& part) {
  EXPECT_NE(message.find(part), std::string::npos)
      << "message: " << message << "\nexpected to contain: " << part;
}

Provenance test_provenance(const std::vector<std::string>& inputs = {}) {
  const char* argv[] = {"shear", "--out", "series.h5"};
  return make_provenance("shear", 3, argv, inputs);
}

// Column order deliberately not alphabetical, values with full mantissas.
Series random_series(std::size_t rows) {
  Series series;
  series.add_column("strain_dev", "1");
  series.add_column("P*", "1");
  series.add_column(column::time, "s");
  std::mt19937_64 random(5);
  std::normal_distribution<double> value(0.0, 1.0);
  for (std::size_t r = 0; r < rows; ++r)
    series.append_row({value(random), value(random) * 1e-300, value(random) * 1e300});
  series.attributes["mode"] = "isotropic";
  series.attributes["nu"] = "0.706";
  return series;
}

TEST(Series, BuildsColumnsAndRows) {
  Series series;
  series.add_column("a", "m");
  series.add_column("b", "1");
  series.append_row({1.0, 2.0});
  series.append_row({3.0, 4.0});
  EXPECT_EQ(series.rows(), 2u);
  EXPECT_TRUE(series.has_column("b"));
  EXPECT_FALSE(series.has_column("c"));
  EXPECT_EQ(series.column("b"), (std::vector<double>{2.0, 4.0}));
  expect_contains(error_of([&] { series.column("c"); }),
                  "series has no column \"c\" (columns: a, b)");
}

TEST(Series, RejectsBadColumnsAndRows) {
  Series series;
  series.add_column("a", "m");
  expect_contains(error_of([&] { series.add_column("a", "m"); }), "already has a column \"a\"");
  expect_contains(error_of([&] { series.add_column("x/y", "m"); }), "contains '/'");
  expect_contains(error_of([&] { series.add_column("x,y", "m"); }), "contains ','");
  expect_contains(error_of([&] { series.add_column("", "m"); }), "is empty");
  expect_contains(error_of([&] { series.add_column("b", ""); }), "is empty");
  expect_contains(error_of([&] { series.append_row({1.0, 2.0}); }), "row has 2 values, expected 1");
  expect_contains(error_of([&] { series.append_row({NAN}); }),
                  "series column \"a\" row 0: value nan is not finite");
  series.append_row({1.0});
  expect_contains(error_of([&] { series.add_column("b", "m"); }), "already has 1 rows");
}

TEST(SeriesHdf5, RoundTripIsBitExactAndKeepsOrder) {
  testing::ScratchDir dir;
  const Series original = random_series(1000);
  const std::string path = dir.file("series.h5");
  write_series_hdf5(path, original, test_provenance());
  const Series back = read_series_hdf5(path);
  EXPECT_EQ(back.names, original.names);
  EXPECT_EQ(back.units, original.units);
  EXPECT_EQ(back.attributes, original.attributes);
  ASSERT_EQ(back.columns.size(), original.columns.size());
  for (std::size_t c = 0; c < back.columns.size(); ++c) {
    ASSERT_EQ(back.columns[c].size(), 1000u);
    EXPECT_EQ(
        std::memcmp(back.columns[c].data(), original.columns[c].data(), 1000 * sizeof(double)), 0);
  }
}

TEST(SeriesHdf5, EmptyTableRoundTrips) {
  testing::ScratchDir dir;
  Series series;
  series.add_column("x", "m");
  write_series_hdf5(dir.file("s.h5"), series, test_provenance());
  const Series back = read_series_hdf5(dir.file("s.h5"));
  EXPECT_EQ(back.names, series.names);
  EXPECT_EQ(back.rows(), 0u);
}

TEST(SeriesHdf5, RefusalsLeaveNothing) {
  testing::ScratchDir dir;
  const std::string path = dir.file("s.h5");
  Series bad = random_series(3);
  bad.columns[1][2] = NAN;
  expect_contains(error_of([&] { write_series_hdf5(path, bad, test_provenance()); }),
                  path + ": refusing to write the series: column \"P*\" row 2 is nan");
  bad = random_series(3);
  bad.columns[2].pop_back();
  expect_contains(error_of([&] { write_series_hdf5(path, bad, test_provenance()); }),
                  "column \"time\" has 2 values, column \"strain_dev\" 3");
  bad = random_series(3);
  bad.attributes["columns"] = "x";
  expect_contains(error_of([&] { write_series_hdf5(path, bad, test_provenance()); }),
                  "attribute name \"columns\" is reserved");
  expect_contains(error_of([&] { write_series_hdf5(path, Series{}, test_provenance()); }),
                  "it has no columns");
  expect_contains(error_of([&] { write_series_csv(path, bad); }), "is reserved");
  EXPECT_TRUE(fs::is_empty(dir.path()));
}

TEST(SeriesHdf5, RefusesToOverwriteAnInput) {
  testing::ScratchDir dir;
  const std::string input = dir.file("in.h5");
  std::ofstream(input) << "input";
  expect_contains(
      error_of([&] { write_series_hdf5(input, random_series(2), test_provenance({input})); }),
      "refusing to write: it is the input file");
}

// Deletes one object or attribute from a valid file; the reader names it.
TEST(SeriesHdf5, ReaderNamesWhatIsMissingOrWrong) {
  testing::ScratchDir dir;
  const std::string path = dir.file("series.h5");
  const auto damaged = [&](const std::function<void(hid_t)>& change) {
    write_series_hdf5(path, random_series(4), test_provenance());
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    {
      hdf5::Handle file = hdf5::file_handle(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT));
      change(file.get());
    }
    const std::string message = error_of([&] { read_series_hdf5(path); });
    fs::remove(path);
    return message;
  };
  expect_contains(damaged([](hid_t f) { H5Adelete_by_name(f, "/series", "columns", H5P_DEFAULT); }),
                  path + ": attribute 'columns' of /series: missing");
  expect_contains(damaged([](hid_t f) { H5Ldelete(f, "/series/P*", H5P_DEFAULT); }),
                  path + ": dataset /series/P*: missing");
  expect_contains(
      damaged([](hid_t f) { H5Adelete_by_name(f, "/series/time", "unit", H5P_DEFAULT); }),
      path + ": attribute 'unit' of /series/time: missing");
  expect_contains(damaged([](hid_t f) { H5Adelete(f, "tool"); }),
                  path + ": attribute 'tool' of /: missing");
  expect_contains(
      damaged([](hid_t f) {
        H5Ldelete(f, "/series/time", H5P_DEFAULT);
        const hsize_t rows = 3;
        const double values[3] = {1, 2, 3};
        hdf5::Handle space = hdf5::dataspace_handle(H5Screate_simple(1, &rows, nullptr));
        hdf5::Handle d = hdf5::dataset_handle(H5Dcreate2(
            f, "/series/time", H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
        H5Dwrite(d.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values);
      }),
      path + ": dataset /series/time: has 3 rows, expected 4 like /series/strain_dev");
}

TEST(SeriesHdf5, PackingStateIsNotASeries) {
  testing::ScratchDir dir;
  PackingState state;
  state.particles.resize(1);
  state.particles.id = {0};
  state.particles.radius = {1e-3};
  state.particles.mass = {1e-6};
  state.particles.position = {Vec3(1e-3, 1e-3, 1e-3)};
  state.particles.velocity = {Vec3::Zero()};
  state.box.lengths = Vec3(1e-2, 1e-2, 1e-2);
  state.scene_yaml = "name: x\n";
  state.provenance = test_provenance();
  write_state(dir.file("state.h5"), state);
  expect_contains(error_of([&] { read_series_hdf5(dir.file("state.h5")); }),
                  "attribute 'format' of /: expected \"series\", found \"packing-state\"");
}

TEST(SeriesCsv, HeaderAndRowsReadBackExactly) {
  testing::ScratchDir dir;
  const Series series = random_series(20);
  const std::string path = dir.file("series.csv");
  write_series_csv(path, series);
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "strain_dev [1],P* [1],time [s]");
  for (std::size_t r = 0; r < series.rows(); ++r) {
    ASSERT_TRUE(std::getline(in, line));
    std::stringstream fields(line);
    std::string field;
    for (std::size_t c = 0; c < 3; ++c) {
      ASSERT_TRUE(std::getline(fields, field, ','));
      EXPECT_EQ(std::strtod(field.c_str(), nullptr), series.columns[c][r]) << field;
    }
  }
  EXPECT_FALSE(std::getline(in, line));
  EXPECT_EQ(std::vector<fs::path>(fs::directory_iterator(dir.path()), {}).size(), 1u);
}

TEST(SeriesCsv, FormatsWithSeventeenDigits) {
  testing::ScratchDir dir;
  Series series;
  series.add_column("x", "m");
  series.add_column("y", "m/s");
  series.append_row({0.1, -2.0});
  write_series_csv(dir.file("s.csv"), series);
  std::ifstream in(dir.file("s.csv"));
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "x [m],y [m/s]\n0.10000000000000001,-2\n");
}

}  // namespace
}  // namespace anisogran
