// Synthetic compress, probe and shear files for the fit and predict tool tests.
#pragma once

#include <string>
#include <vector>

#include "core/series.hpp"
#include "lib/model/synthetic_data.hpp"
#include "support/test_support.hpp"

namespace anisogran::testing {

struct ModelToolInputs {
  std::string compression;
  std::vector<std::string> moduli, shear;

  // Writes the files into dir; edit(kind, index, series) may spoil one before writing.
  template <typename Edit>
  ModelToolInputs(const ScratchDir& dir, Edit edit) {
    const SyntheticTruth truth;
    SyntheticData data(7, 0.005);
    const auto write = [&](const std::string& name, const std::string& kind, std::size_t index,
                           Series series) {
      edit(kind, index, series);
      const std::string path = dir.file(name);
      write_series_hdf5(path, series,
                        Provenance{"test", "0", "test", "2024-01-01T00:00:00Z", {}, {}});
      return path;
    };
    compression = write("compression.h5", "compression", 0, data.compression(truth));
    for (std::size_t i = 0; i < truth.volume_fractions.size(); ++i) {
      const double nu = truth.volume_fractions[i];
      moduli.push_back(
          write("moduli_" + std::to_string(i) + ".h5", "moduli", i, data.moduli(truth, nu)));
      shear.push_back(
          write("shear_" + std::to_string(i) + ".h5", "shear", i, data.shear(truth, nu)));
    }
  }
  explicit ModelToolInputs(const ScratchDir& dir)
      : ModelToolInputs(dir, [](const std::string&, std::size_t, Series&) {}) {}

  std::vector<std::string> fit_arguments(const std::string& out) const {
    std::vector<std::string> args{"--compression", compression, "--out", out,
                                  "--quiet",       "--moduli"};
    args.insert(args.end(), moduli.begin(), moduli.end());
    args.push_back("--shear");
    args.insert(args.end(), shear.begin(), shear.end());
    return args;
  }
};

inline void set_unit(Series& s, const std::string& column, const std::string& unit) {
  for (std::size_t i = 0; i < s.names.size(); ++i)
    if (s.names[i] == column) s.units[i] = unit;
}

}  // namespace anisogran::testing
