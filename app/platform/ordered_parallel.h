// app/platform/ordered_parallel.h: prepare items on worker threads, consume them in order on the
// caller's.
#pragma once

#include <algorithm>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "schema/assert.h"

namespace prosodb::platform {

// Runs prepare(i) for i = 0 .. count-1 on up to `threads` worker threads and consume(i, value)
// on the calling thread in index order, so that the consumer (a corpus, which is not
// thread-safe) sees the same sequence as a plain loop. At most `window` (>= 1) prepared values
// wait at a time, which bounds the memory. The first exception in index order, whether from
// prepare or consume, stops the workers and is rethrown once they have finished; what was
// consumed before it stays consumed. threads <= 1 prepares on the calling thread.
template <typename T, typename Prepare, typename Consume>
void orderedParallel(std::size_t count,
                     std::size_t threads,
                     std::size_t window,
                     const Prepare& prepare,
                     const Consume& consume) {
    PROSODB_ASSERT(window >= 1, "orderedParallel keeps at least one prepared value waiting");
    if (threads <= 1 || count <= 1) {
        for (std::size_t i = 0; i < count; ++i) consume(i, prepare(i));
        return;
    }
    struct Slot {
        std::optional<T> value;
        std::exception_ptr error;
        bool ready = false;
    };
    std::vector<Slot> slots(window);
    std::mutex mutex;
    std::condition_variable changed;
    std::size_t next = 0, consumed = 0;
    bool stop = false;

    auto work = [&] {
        std::unique_lock lock(mutex);
        for (;;) {
            changed.wait(lock, [&] { return stop || next >= count || next < consumed + window; });
            if (stop || next >= count) return;
            const std::size_t i = next++;
            lock.unlock();
            std::optional<T> value;
            std::exception_ptr error;
            try {
                value.emplace(prepare(i));
            } catch (...) {
                error = std::current_exception();
            }
            lock.lock();
            Slot& slot = slots[i % window];
            slot.value = std::move(value);
            slot.error = error;
            slot.ready = true;
            changed.notify_all();
        }
    };
    std::vector<std::thread> pool;
    const auto finish = [&] {
        {
            std::lock_guard lock(mutex);
            stop = true;
        }
        changed.notify_all();
        for (std::thread& t : pool) t.join();
        pool.clear();
    };
    for (std::size_t t = 0; t < std::min(threads, count); ++t) pool.emplace_back(work);
    try {
        for (std::size_t i = 0; i < count; ++i) {
            std::optional<T> value;
            {
                std::unique_lock lock(mutex);
                Slot& slot = slots[i % window];
                changed.wait(lock, [&] { return slot.ready; });
                if (slot.error) std::rethrow_exception(slot.error);
                value = std::move(slot.value);
                slot = Slot{};
                ++consumed;
            }
            changed.notify_all();
            consume(i, std::move(*value));
        }
    } catch (...) {
        finish();
        throw;
    }
    finish();
}

// The worker threads an import uses: the machine's cores (at least 1).
inline std::size_t importThreads() {
    return std::max(1u, std::thread::hardware_concurrency());
}

}  // namespace prosodb::platform
