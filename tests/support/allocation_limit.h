// A test-wide limit on the size of one allocation: while an AllocationLimit
// lives, every operator new of at least `bytes` throws std::bad_alloc, as a
// real allocation failure does, on every thread (the device's frontend and
// workers too). For tests of what tessera does when memory runs out.
//
// An executable that uses it links allocation_limit.cpp, which replaces the
// global operator new and delete (allowed by the standard, one definition
// per program), so it gets its own test executable.
#pragma once

#include <cstddef>

namespace tessera::test {

class AllocationLimit {
public:
    explicit AllocationLimit(std::size_t bytes);
    ~AllocationLimit();
    AllocationLimit(const AllocationLimit&) = delete;
    AllocationLimit& operator=(const AllocationLimit&) = delete;
};

// Allocations refused so far (by any AllocationLimit).
std::size_t refused_allocations();

}  // namespace tessera::test
