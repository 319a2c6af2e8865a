#include <softpack/base/parallel.h>

#include <deal.II/base/multithread_info.h>
#include <deal.II/base/parallel.h>

namespace softpack::parallel
{
  void set_thread_limit(const unsigned int n)
  {
    dealii::MultithreadInfo::set_thread_limit(n == 0 ? dealii::numbers::invalid_unsigned_int : n);
  }

  unsigned int n_threads() { return dealii::MultithreadInfo::n_threads(); }

  std::size_t n_chunks(const std::size_t n_items, const std::size_t chunk_size)
  {
    return (n_items + chunk_size - 1) / chunk_size;
  }

  void for_each_chunk(const std::size_t n_items,
                      const std::size_t chunk_size,
                      const std::function<void(std::size_t, std::size_t, std::size_t)> &f)
  {
    const std::size_t n_c = n_chunks(n_items, chunk_size);
    auto              run = [&](const std::size_t c_begin, const std::size_t c_end) {
      for (std::size_t c = c_begin; c < c_end; ++c)
        f(c, c * chunk_size, std::min(n_items, (c + 1) * chunk_size));
    };
    if (n_c <= 1 || dealii::MultithreadInfo::n_threads() == 1)
      run(0, n_c);
    else
      dealii::parallel::apply_to_subranges(std::size_t(0), n_c, run, 1);
  }
} // namespace softpack::parallel
