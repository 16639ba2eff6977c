#pragma once
// The Fourier-table model as a small self-describing JSON file (format name, version, both shapes, lambda, grid,
// the kept terms of each series), written atomically, and a cache of such files named by shape pair and lambda.
#include <string>

#include "core/superellipse/fourier_table.hpp"

namespace sievelab::superellipse {

inline constexpr const char* kTableFormat = "sievelab-superellipse-fourier-table";
inline constexpr int kTableFormatVersion = 1;

// Written atomically (core/io/atomic_write.hpp). Throws std::runtime_error on I/O failure.
void save_fourier_table(const FourierTableModel& model, const std::string& path);

// Reads and validates a table file; errors name the file and the offending key.
FourierTableModel load_fourier_table(const std::string& path);

// File name of the cached table of a shape pair at lambda, e.g. "se-table_i-eta1.5-a1-b0.4_j-..._lambda0.02_v1.json".
std::string table_cache_name(const ShapePair& shapes, double lambda, int n = 360);

// Loads the cached table from `directory` when it exists and matches, else builds it (database + DFT) and saves it.
FourierTableModel load_or_build_fourier_table(const std::string& directory, const ShapePair& shapes, double lambda,
                                              int n = 360);

}  // namespace sievelab::superellipse
