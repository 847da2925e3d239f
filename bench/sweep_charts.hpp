#pragma once
// The charts of a sweep, drawn by gnuplot (the scripts in bench/gnuplot) as PNG and SVG into
// `dir`: pareto, passes, scaling. The data files they plot (*.dat) are written beside them.
#include <filesystem>

#include "sweep_result.hpp"

namespace ssao::bench {

// Throws ssao::Error when gnuplot is missing or fails.
void writeCharts(const SweepResult& result, const std::filesystem::path& dir);

}  // namespace ssao::bench
