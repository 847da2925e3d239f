// `ssao compare CAND.exr REF.exr`: placeholder until the metrics land.
#include "commands.hpp"

namespace ssao::cli {
int compareCommand(const Args&) { throw UsageError("compare: not implemented yet"); }
}  // namespace ssao::cli
