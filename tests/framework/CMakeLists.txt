# softpack as a framework (doc/framework.md): the build tree installed into a fresh prefix
# (framework/install, the fixture), then a small external project and the tutorials step-6 and step-7, each a
# project of its own with find_package(softpack), configured, built and run against that install
# (step-8 too).
# Label `framework`: `ctest -L framework`. The three builds compile against deal.II (≈ 12–20 s each).
find_program(SOFTPACK_NUMDIFF numdiff REQUIRED)
set(_prefix ${CMAKE_CURRENT_BINARY_DIR}/prefix)
# The jammed N = 1000 packing of the study (κ = 0.05, μ = 0.01): analysed by the installed
# softpack, and, exported to CSV by it, the input of step-6.
set(_snapshot "${CMAKE_SOURCE_DIR}/doc/study/N1000/runs/soft_fraction=0.05/friction_coefficient=0.01/final.h5")

add_test(NAME framework/install
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install.sh ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}
          ${_prefix} ${CMAKE_INSTALL_BINDIR} ${CMAKE_INSTALL_LIBDIR} ${CMAKE_INSTALL_INCLUDEDIR} ${CMAKE_INSTALL_DATADIR}
          ${_snapshot}
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(framework/install PROPERTIES FIXTURES_SETUP softpack_install LABELS framework TIMEOUT 120)

file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/external_project ${CMAKE_CURRENT_BINARY_DIR}/step-6
                    ${CMAKE_CURRENT_BINARY_DIR}/step-7 ${CMAKE_CURRENT_BINARY_DIR}/step-8)
add_test(NAME framework/external_project
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/build_against_install.sh external_project
          ${CMAKE_CURRENT_SOURCE_DIR}/external_project ${_prefix} ${CMAKE_BUILD_TYPE}
          ${CMAKE_CURRENT_SOURCE_DIR}/external_project.output ${SOFTPACK_NUMDIFF}
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/external_project)
add_test(NAME framework/step-6
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/build_against_install.sh step-6
          ${CMAKE_SOURCE_DIR}/tutorials/step-6 ${_prefix} ${CMAKE_BUILD_TYPE}
          ${CMAKE_CURRENT_SOURCE_DIR}/step-6.output ${SOFTPACK_NUMDIFF} ${_prefix}/${CMAKE_INSTALL_BINDIR}/softpack
          ${_snapshot}
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/step-6)
# step-7: a Gent law of its own, registered by name, on the single grain against neo-Hookean;
# shortened (89 nodes, five load steps to P/E = 0.2, tests/framework/step-7.prm).
add_test(NAME framework/step-7
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/build_against_install.sh step-7
          ${CMAKE_SOURCE_DIR}/tutorials/step-7 ${_prefix} ${CMAKE_BUILD_TYPE}
          ${CMAKE_CURRENT_SOURCE_DIR}/step-7.output ${SOFTPACK_NUMDIFF} ${CMAKE_CURRENT_SOURCE_DIR}/step-7.prm
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/step-7)
# step-8: a loading protocol of its own (cyclic isotropic loading), registered by name and named in
# the prm; shortened (tests/framework/step-8.prm: 30 bodies, 12 soft, one cycle to sigma0/4 and back).
# Compared with numdiff -a 1e-6 -r 1e-8, deal_ii_pickup_tests' tolerances (as every test here): the
# run is bit-reproducible (fixed seed, force sums in a fixed order on any number of threads), so
# the figures it prints come out the same on every run of one build. They are printed at 4-6
# decimals (row counts exactly), so 1e-6 is below their last digit, or is it (the work per cycle,
# x 1e3 at 6 decimals): in effect the comparison is exact. No tolerance would carry the reference
# across compilers or libm versions anyway: the dynamics of a packing amplifies a changed last bit
# into another trajectory (not measured here; the same holds for run/mixture_small).
add_test(NAME framework/step-8
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/build_against_install.sh step-8
          ${CMAKE_SOURCE_DIR}/tutorials/step-8 ${_prefix} ${CMAKE_BUILD_TYPE}
          ${CMAKE_CURRENT_SOURCE_DIR}/step-8.output ${SOFTPACK_NUMDIFF} ${CMAKE_CURRENT_SOURCE_DIR}/step-8.prm
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/step-8)
set_tests_properties(framework/external_project framework/step-6 framework/step-7 framework/step-8 PROPERTIES
  FIXTURES_REQUIRED softpack_install LABELS framework TIMEOUT 300)
