// The cases of a sweep: one value per varied parameter for each case index.
//   grid             the product of the parameters' value lists, the last
//                    parameter varying fastest;
//   monte_carlo      each case draws every parameter independently: a
//                    distribution by its inverse CDF at u, a value list by
//                    the index floor(u n);
//   latin_hypercube  as monte_carlo, but u = (stratum + v) / samples with one
//                    stratum per case and parameter (a permutation from the seed).
// u and v come from a counter-based generator keyed by (seed, case,
// parameter), never from a shared stream: a case's values depend only on
// the spec and its index, whatever the threads or ranks.
//
// Thread safety: pure functions of their arguments; safe to call from any thread.
#pragma once

#include <cstdint>
#include <vector>

#include <yieldtrack/study/sweep_spec.h>

namespace yieldtrack::study {

// A uniform number in (0, 1) for (seed, case, parameter, draw): SplitMix64
// finalisers of the packed counter.
double counter_uniform(std::uint64_t seed, std::uint64_t case_index, std::uint64_t parameter,
                       std::uint64_t draw = 0);

// The Latin hypercube strata: strata[j][i] is case i's stratum for parameter j.
std::vector<std::vector<long>> latin_strata(const SweepSpec& spec);

// Case `index`'s values (one per spec.vary entry); `strata` from latin_strata
// for a latin hypercube, otherwise empty.
std::vector<Json> case_values(const SweepSpec& spec, long index,
                              const std::vector<std::vector<long>>& strata = {});

}  // namespace yieldtrack::study
