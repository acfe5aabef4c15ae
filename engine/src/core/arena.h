// Frame arena: bump allocation from large blocks that are kept and reused
// from frame to frame, so the frame loop allocates nothing once warmed up
// (llvmpipe's data blocks, OpenSWR's arenas).
//
// Not thread-safe: each thread (or each chunk of work) uses its own Arena.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <vector>

namespace tessera::detail {

class Arena {
public:
    static constexpr std::size_t kDefaultBlockBytes = std::size_t(1) << 20;
    static constexpr std::size_t kAlign = 64;  // cache line; also enough for AVX-512 loads

    explicit Arena(std::size_t block_bytes = kDefaultBlockBytes) : block_bytes_(block_bytes) {}
    Arena(const Arena&) = delete;
    Arena& operator=(const Arena&) = delete;
    Arena(Arena&&) noexcept = default;
    Arena& operator=(Arena&&) noexcept = default;

    // Returns kAlign-aligned, uninitialized memory valid until reset().
    void* allocate(std::size_t bytes) {
        bytes = (bytes + kAlign - 1) & ~(kAlign - 1);
        if (current_ < blocks_.size() && offset_ + bytes <= blocks_[current_].size) {
            void* p = blocks_[current_].data + offset_;
            offset_ += bytes;
            return p;
        }
        return allocate_slow(bytes);
    }

    template <class T>
    T* allocate_array(std::size_t count) {
        return static_cast<T*>(allocate(count * sizeof(T)));
    }

    // Forgets every allocation; keeps the blocks for the next frame.
    void reset() {
        current_ = 0;
        offset_ = 0;
    }

private:
    struct Deleter {
        void operator()(std::uint8_t* p) const { ::operator delete[](p, std::align_val_t(kAlign)); }
    };
    struct Block {
        std::unique_ptr<std::uint8_t[], Deleter> storage;
        std::uint8_t* data;
        std::size_t size;
    };

    void* allocate_slow(std::size_t bytes) {
        // Move to the next kept block that is big enough, or add one.
        while (++current_ < blocks_.size()) {
            if (blocks_[current_].size >= bytes) {
                offset_ = bytes;
                return blocks_[current_].data;
            }
        }
        std::size_t size = bytes > block_bytes_ ? bytes : block_bytes_;
        auto* raw = static_cast<std::uint8_t*>(::operator new[](size, std::align_val_t(kAlign)));
        blocks_.push_back(Block{std::unique_ptr<std::uint8_t[], Deleter>(raw), raw, size});
        current_ = blocks_.size() - 1;
        offset_ = bytes;
        return raw;
    }

    std::size_t block_bytes_;
    std::vector<Block> blocks_;
    std::size_t current_ = 0;
    std::size_t offset_ = 0;
};

}  // namespace tessera::detail
