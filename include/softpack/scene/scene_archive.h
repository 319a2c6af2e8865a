#pragma once

#include <array>
#include <string>

namespace softpack
{
  class StateArchive;
  struct DiscSystem;
  struct Domain;
  class PeriodicCell;

  /** Every array of the discs (state, forces, sizes and masses), under @p prefix. */
  void save(StateArchive &archive, const std::string &prefix, const DiscSystem &discs);
  /** Takes them back; throws InputError if the number of discs differs from the archive's. */
  void load(const StateArchive &archive, const std::string &prefix, DiscSystem &discs);

  /** The four walls, under @p prefix ("domain"). */
  void save(StateArchive &archive, const std::string &prefix, const Domain &domain);
  void load(const StateArchive &archive, const std::string &prefix, Domain &domain);

  /** A periodic cell (its edge vectors and origin) and the contact stress that drives it, under
   * @p prefix ("periodic_cell", "contact_stress"). */
  void save(StateArchive &archive, const std::string &prefix, const PeriodicCell &cell,
            const std::array<double, 3> &contact_stress);
  /** Takes them back; throws InputError if they are absent or damaged. */
  void load(const StateArchive &archive, const std::string &prefix, PeriodicCell &cell,
            std::array<double, 3> &contact_stress);
} // namespace softpack
