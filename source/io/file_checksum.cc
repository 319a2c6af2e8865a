#include <softpack/base/input_error.h>

#include "file_checksum.h"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <vector>

namespace softpack::file_checksum
{
  namespace
  {
    // The file read in pieces, so that a large file is not held in memory a second time.
    bool checksum_after_block(const std::string &path, std::uint64_t &value, std::string &head)
    {
      std::ifstream in(path, std::ios::binary);
      head.assign(block_size, '\0');
      if (!in.read(head.data(), static_cast<std::streamsize>(block_size)))
        return false;
      Fnv1a             sum;
      std::vector<char> piece(1 << 20);
      std::size_t       after = 0;
      while (in.read(piece.data(), static_cast<std::streamsize>(piece.size())) || in.gcount() > 0)
        {
          sum.add(piece.data(), static_cast<std::size_t>(in.gcount()));
          after += static_cast<std::size_t>(in.gcount());
        }
      value = sum.value();
      return after > 0;
    }

    std::string hex(const std::uint64_t v)
    {
      char s[17];
      std::snprintf(s, sizeof s, "%016llx", static_cast<unsigned long long>(v));
      return s;
    }
  } // namespace

  bool write_block(const std::string &path, const std::string &magic)
  {
    std::uint64_t value = 0;
    std::string   head;
    if (!checksum_after_block(path, value, head))
      return false;
    std::string block = magic + hex(value) + "\n";
    block.resize(block_size, '\0');
    std::fstream out(path, std::ios::binary | std::ios::in | std::ios::out);
    out.write(block.data(), static_cast<std::streamsize>(block.size()));
    return static_cast<bool>(out.flush());
  }

  void check_block(const std::string &path, const std::string &magic, const std::string &kind)
  {
    static const char signature[] = "\x89HDF\r\n\x1a\n";
    const auto        refuse      = [&](const std::string &why) {
      throw InputError("'" + path + "' is not a whole softpack " + kind + ": " + why +
                       " (the file is damaged or cut short)");
    };
    std::uint64_t value = 0;
    std::string   head;
    const bool    whole = checksum_after_block(path, value, head);
    if (head.size() >= 8 && std::memcmp(head.data(), signature, 8) == 0)
      return;
    if (!whole || head.compare(0, magic.size(), magic) != 0)
      refuse("its first bytes are neither HDF5's nor softpack's");
    if (head.compare(magic.size(), 17, hex(value) + "\n") != 0)
      refuse("its bytes do not match the checksum it was written with");
  }
} // namespace softpack::file_checksum
