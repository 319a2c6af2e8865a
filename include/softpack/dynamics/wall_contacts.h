#pragma once

namespace softpack
{
  struct ContactLaw;
  struct ContactNetwork;
  struct DiscSystem;
  struct Domain;

  /**
   * Appends the disc–wall contacts of a walled box to @p net: i the disc, j the wall (Domain's
   * wall ids), the force the disc puts on the wall, f = max(0, k_n δ − c v_n) with
   * c = 2 ζ √(k_n m) as in the step, at the middle of the overlap. Contacts with f = 0 (opening
   * faster than the spring pushes) carry no load and are left out. Shared by the threaded and the
   * MPI hard-disc solvers, so that their networks agree.
   */
  void append_wall_contacts(ContactNetwork &net, const DiscSystem &discs, const Domain &domain, const ContactLaw &law);
} // namespace softpack
