#pragma once

#include <string>

namespace softpack
{
  class StateArchive;
  struct DiscSystem;
  struct Domain;

  /** Every array of the discs (state, forces, sizes and masses), under @p prefix. */
  void save(StateArchive &archive, const std::string &prefix, const DiscSystem &discs);
  /** Takes them back; throws InputError if the number of discs differs from the archive's. */
  void load(const StateArchive &archive, const std::string &prefix, DiscSystem &discs);

  /** The four walls, under @p prefix ("domain"). */
  void save(StateArchive &archive, const std::string &prefix, const Domain &domain);
  void load(const StateArchive &archive, const std::string &prefix, Domain &domain);
} // namespace softpack
