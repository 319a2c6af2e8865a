#pragma once

// A checksum of an HDF5 file's bytes, kept in a 512-byte HDF5 user block ahead of them (HDF5 and
// h5py skip the block and read the file as ever). It is checked before HDF5 parses anything, so a
// damaged or cut file is refused with a message instead of reaching libhdf5, which can crash on a
// damaged structure (found by tests/fuzz/inputs). Private to source/io: checkpoints and snapshots.

#include <cstddef>
#include <cstdint>
#include <string>

namespace softpack::file_checksum
{
  /** The user block's size: HDF5 wants a power of two ≥ 512. */
  constexpr std::size_t block_size = 512;

  /** FNV-1a, 64 bit: cheap, and enough to tell a damaged file (it is no defence against forgery). */
  class Fnv1a
  {
  public:
    void add(const void *data, const std::size_t n)
    {
      const auto *b = static_cast<const unsigned char *>(data);
      for (std::size_t k = 0; k < n; ++k)
        h = (h ^ b[k]) * 1099511628211ull;
    }
    void          add(const std::string &text) { add(text.data(), text.size()); }
    std::uint64_t value() const { return h; }

  private:
    std::uint64_t h = 14695981039346656037ull;
  };

  /**
   * Writes the user block of the closed file @p path (created with a block_size user block):
   * @p magic, the checksum of every byte after the block in hex, a newline. False if it cannot.
   */
  bool write_block(const std::string &path, const std::string &magic);

  /**
   * Throws InputError "'PATH' is not a whole softpack KIND: WHY (the file is damaged or cut short)"
   * if @p path's bytes do not match the checksum in its user block. A file that starts with HDF5's
   * signature has no block (written before the block existed) and passes unchecked.
   */
  void check_block(const std::string &path, const std::string &magic, const std::string &kind);
} // namespace softpack::file_checksum
