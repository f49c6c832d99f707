// map_in_processes: f(0), ..., f(n - 1) computed by `workers` child
// processes (fork), for work that must use a library that is not
// thread-safe (GiNaC's reference counts and caches are not): each child
// works on its own copy of the process, so the cores are used without
// threads touching shared state. Child w takes the indices w, w + workers,
// ...; each result comes back over a pipe as the bytes f returned, and the
// results are ordered by index, so the output does not depend on the
// number of workers or on which finishes first.
// Errors: an exception of f becomes, in the caller, the same kind of error
// (UsageError, ModelError, NumericFailure; anything else InternalError)
// with its message; when several indices fail, the smallest one's error is
// thrown, the one a loop over the indices would have met first. A child
// that dies without reporting is an InternalError.
// With workers <= 1 (or n <= 1) f runs in this process, in index order.
// A child has only the calling thread: call before starting threads of your
// own, or make sure no other thread holds a lock f needs (glibc's malloc
// is reset in the child; GiNaC and CLN take no locks).
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace bristlebot {

std::vector<std::string> map_in_processes(std::size_t n, unsigned workers,
                                          const std::function<std::string(std::size_t)>& f,
                                          const std::function<void(std::size_t done)>& progress = {});

}  // namespace bristlebot
