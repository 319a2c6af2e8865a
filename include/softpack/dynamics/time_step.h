#pragma once

#include <vector>

namespace softpack
{
  struct ContactLaw;
  struct ParticleParameters;

  /**
   * @brief The critical time step of velocity Verlet on the stiffest disc contact.
   *
   * Two of the smallest discs (mass m) in contact: the normal mode has ω_n² = 2 k_n/m; the
   * tangential mode, where the contact point of each disc moves with translation and rotation
   * (effective mass m/3 for a disc), ω_t² = 6 k_t/m. With a normal dashpot of damping ratio ζ the
   * central-difference limit of the normal mode is (2/ω_n)(√(1+ζ²) − ζ), that of the
   * undamped tangential mode 2/ω_t; Δt_crit is the smaller. A disc caged by several contacts
   * has higher modes (up to about √z times), which the safety factor covers.
   */
  struct TimeStepEstimate
  {
    double omega_normal;
    double omega_tangential;
    double critical;
    double step;
  };

  TimeStepEstimate estimate_time_step(double smallest_mass,
                                      double normal_stiffness,
                                      double tangential_stiffness,
                                      double damping_ratio,
                                      double safety_factor);

  /**
   * The time step of a hard-disc packing under @p law: estimate_time_step on the lightest disc
   * it can hold, the smallest the Particles entries allow or a lighter one in @p mass (a packing
   * read from a snapshot). Shared by the threaded and the MPI hard-disc scenes.
   */
  TimeStepEstimate hard_disc_time_step(const ParticleParameters &particles,
                                       const std::vector<double> &mass,
                                       const ContactLaw          &law,
                                       double                     safety_factor);
} // namespace softpack
