// The XDMF sidecar (docs/format.md) that every tool writes beside every state it writes, and the
// per-particle fields it shows: the XML names datasets that exist with the stated shape
// (check_xdmf.py), and the fields add up to what measure reports.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/hdf5_file.hpp"
#include "core/state_io.hpp"
#include "measures/packing.hpp"
#include "tools/tool_fixtures.hpp"

namespace anisogran::testing {
namespace {

namespace fs = std::filesystem;

using Sidecars = DensePackingTest;

TEST_F(Sidecars, EveryToolWritesTheSidecarOfItsStates) {
  // generate, compress (final state and snapshot), relax.
  const std::string gas = dir.file("gas.h5"), out = dir.file("c.h5"), snap = dir.file("s.h5"),
                    relaxed = dir.file("r.h5");
  make_gas(gas, 120);
  run_ok("compress", {"--in", gas, "--nu", "0.66", "--rate", "1000", "--snapshot", "0.6=" + snap,
                      "--out", out, "--quiet"});
  run_ok("relax", {"--in", out, "--out", relaxed, "--quiet", "--max-relax-steps", "2000"});
  for (const std::string& state : {gas, out, snap, relaxed, dense()}) {
    SCOPED_TRACE(state);
    const std::string sidecar = fs::path(state).replace_extension(".xdmf").string();
    ASSERT_TRUE(fs::exists(sidecar));
    EXPECT_EQ(check_xdmf(sidecar), 0);
    std::string reference = ">";  // the state named relative to the sidecar
    reference += fs::path(state).filename().string();
    reference += ":/particles/stress<";
    EXPECT_TRUE(contains(file_bytes(sidecar), reference)) << file_bytes(sidecar);
  }
}

// The stored per-particle stress adds up to measure's stress: sum_i V_i sigma_i = V sigma, and
// the contact counts to measure's M.
TEST_F(Sidecars, ParticleFieldsAddUpToTheMeasuredStress) {
  const auto m = measure_file(dense());
  const hdf5::FileReader reader(dense(), "packing-state", kStateFormatVersion,
                                kOldestStateFormatVersion);
  const auto stress = reader.float64_dataset("/particles/stress");
  const auto counts = reader.int64_dataset("/particles/contacts");
  const PackingState state = read_state(dense());
  const std::size_t n = state.particles.size();
  ASSERT_EQ(stress.shape, (std::vector<hsize_t>{n, 9}));
  Mat3 total = Mat3::Zero();
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 9; ++k)
      total(k / 3, k % 3) += sphere_volume(state.particles.radius[i]) * stress.values[9 * i + k];
  total /= state.box.volume();
  const double scale = std::abs(m.at(column::pressure));
  ASSERT_GT(scale, 0.0);
  EXPECT_NEAR(total(0, 0), m.at(column::stress_xx), 1e-12 * scale);
  EXPECT_NEAR(total(1, 1), m.at(column::stress_yy), 1e-12 * scale);
  EXPECT_NEAR(total(2, 2), m.at(column::stress_zz), 1e-12 * scale);
  EXPECT_NEAR(total(0, 1), m.at(column::stress_xy), 1e-12 * scale);
  EXPECT_NEAR(total(1, 2), m.at(column::stress_yz), 1e-12 * scale);
  EXPECT_NEAR(total(2, 0), m.at(column::stress_zx), 1e-12 * scale);
  std::int64_t sum = 0;
  for (const auto c : counts.values) sum += c;
  EXPECT_EQ(static_cast<double>(sum), m.at(column::contacts));
}

}  // namespace
}  // namespace anisogran::testing
