# deal.II-style tests: tests/<area>/<name>.{cc,prm} beside <name>.output, compared by numdiff.
add_subdirectory(dem)
add_subdirectory(run)
add_subdirectory(input)
add_subdirectory(restart)
add_subdirectory(material)
add_subdirectory(soft)
add_subdirectory(quasistatic)
add_subdirectory(analysis)
add_subdirectory(sweep)
add_subdirectory(tutorials)
add_subdirectory(fuzz)

# Every parameter file a user is given must parse.
file(GLOB _prm_files CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/prm/*.prm ${CMAKE_SOURCE_DIR}/tutorials/*/*.prm)
foreach(_prm ${_prm_files})
  file(RELATIVE_PATH _name ${CMAKE_SOURCE_DIR} ${_prm})
  add_test(NAME validate/${_name} COMMAND softpack --validate ${_prm} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
endforeach()
