#pragma once
// Runs a test body once per instruction set of the batched kernels this processor has.

#include <gtest/gtest.h>

#include <string>

#include "quatviz/core/batch.hpp"

namespace qv::test {

/// Calls f once per instruction set this processor has (baseline without FMA, AVX2 and AVX-512
/// with it), so every compiled path is held to the same bounds; restores the active one.
template <class F>
void for_each_batch_isa(F&& f) {
  const BatchIsa saved = batch_isa();
  for (BatchIsa isa : {BatchIsa::kBaseline, BatchIsa::kAvx2, BatchIsa::kAvx512}) {
    if (int(isa) > int(best_batch_isa())) continue;
    set_batch_isa(isa);
    SCOPED_TRACE(std::string(to_string(isa)));
    f();
  }
  set_batch_isa(saved);
}

}  // namespace qv::test
