# foon::ompl: OMPL (Debian libompl-dev, 1.5) as an imported target. OMPL 1.5's
# package config gives variables only; libfoon's joint-space planner
# (src/motion/joint_space_planner.cpp) links this target, and foonConfig.cmake
# includes this file so that projects linking the static foon::foon get it too.
if(NOT TARGET foon::ompl)
  find_package(ompl 1.5 REQUIRED)
  # OMPL_LIBRARIES also lists Boost libraries the shared libompl already
  # links (whose -dev packages libompl-dev does not install): only libompl.
  list(GET OMPL_LIBRARIES 0 _foon_ompl_library)
  add_library(foon::ompl INTERFACE IMPORTED)
  set_target_properties(foon::ompl PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${_foon_ompl_library}")
endif()
