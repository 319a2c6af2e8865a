#pragma once

#include <cstddef>
#include <functional>

namespace softpack
{
  /**
   * @brief Deterministic parallel loops: the range is cut into chunks of a fixed size, whatever
   * the number of threads, so a reduction summed chunk by chunk in chunk order gives the same
   * bits on 1 or 2 threads. Runs on deal.II's TBB thread pool.
   */
  namespace parallel
  {
    /** Limits the thread pool (0: all cores). */
    void set_thread_limit(unsigned int n_threads);
    unsigned int n_threads();

    std::size_t n_chunks(std::size_t n_items, std::size_t chunk_size);

    /** Calls f(chunk, begin, end) for every chunk, in parallel. */
    void for_each_chunk(std::size_t n_items,
                        std::size_t chunk_size,
                        const std::function<void(std::size_t, std::size_t, std::size_t)> &f);
  } // namespace parallel
} // namespace softpack
