// MPFR keeps caches per thread (the constants pi, log 2, ... it has computed
// to some precision). They are freed when the thread that made them ends, so
// that threads that come and go (a sweep's workers) do not leave them behind:
// every function of expr/ that calls MPFR calls this first.
//
// Thread safety: affects only the calling thread's caches.
#pragma once

#include <mpfr.h>

namespace yieldtrack::expr_detail {

inline void free_mpfr_caches_at_thread_exit() {
  struct Release {
    ~Release() { mpfr_free_cache2(MPFR_FREE_LOCAL_CACHE); }
  };
  thread_local Release release;
  (void)release;
}

}  // namespace yieldtrack::expr_detail
