#pragma once
// Reading a sweep file (TOML, docs/sweeps.md) into a SweepSpec. As with scene files, unknown keys are
// errors and every error throws InputError "file:line: key: what was expected (got ...)". The scenes of
// the cases are not loaded here (cases.hpp does that).
#include <string>

#include "core/sweep/sweep_spec.hpp"

namespace sievelab::sweep {

SweepSpec load_sweep(const std::string& path);

// The same from text: `name` stands for the file in messages; the base scene resolves against `base_dir`.
SweepSpec parse_sweep(const std::string& text, const std::string& name, const std::string& base_dir);

// A value in TOML syntax, as `sievelab run --set key=value` reads it back exactly (floats in the shortest
// form that round-trips).
std::string toml_float(double v);
std::string toml_string(const std::string& s);

}  // namespace sievelab::sweep
