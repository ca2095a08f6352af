// A deterministic parallel loop: items are split into fixed chunks handed out in order, and
// each item writes only its own outputs, so results never depend on the thread count.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace bvhsim::traversal {

inline unsigned resolve_threads(unsigned threads) {
    return threads ? threads : std::max(1u, std::thread::hardware_concurrency());
}

template <typename Body>
void parallel_for(size_t count, unsigned threads, size_t chunk, const Body& body) {
    threads = static_cast<unsigned>(
        std::min<size_t>(resolve_threads(threads), (count + chunk - 1) / chunk));
    if (threads <= 1) {
        for (size_t i = 0; i < count; ++i) body(i);
        return;
    }
    std::atomic<size_t> next{0};
    std::exception_ptr failure;
    std::mutex failure_mutex;
    auto worker = [&] {
        try {
            for (size_t begin; (begin = next.fetch_add(chunk)) < count;)
                for (size_t i = begin; i < std::min(count, begin + chunk); ++i) body(i);
        } catch (...) {
            std::lock_guard lock(failure_mutex);
            if (!failure) failure = std::current_exception();
        }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
    worker();
    for (auto& thread : pool) thread.join();
    if (failure) std::rethrow_exception(failure);
}

}  // namespace bvhsim::traversal
