// Every column of a series a tool wrote is a column of the registry (lib/core/columns.yaml), in
// the registry's unit.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "anisogran/columns.hpp"
#include "core/series.hpp"

namespace anisogran::testing {

inline void expect_registry_columns(const Series& series, const std::string& what) {
  for (std::size_t c = 0; c < series.names.size(); ++c) {
    const Column* registered = column::find(series.names[c]);
    EXPECT_NE(registered, nullptr)
        << what << ": column " << series.names[c] << " is not in lib/core/columns.yaml";
    if (registered) {
      EXPECT_EQ(series.units[c], registered->unit) << what << ": unit of " << series.names[c];
    }
  }
}

}  // namespace anisogran::testing
