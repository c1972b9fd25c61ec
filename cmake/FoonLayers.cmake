# The layers of libfoon, each an OBJECT library foon_layer_<name> compiled
# from src/<name>/*.cpp, that sees only its own and the lower layers' headers.
#
# All public headers live in one tree, include/foon/<layer>/ plus a few
# top-level include/foon/*.hpp, installed as it is. A plain -I include/ would
# expose every layer to every other, so a layer is compiled against an include
# root of its own in the build tree:
#
#   <build>/layer-include/<layer>/foon/<lower>  -> include/foon/<lower>   (symlink, every layer up to this one)
#   <build>/layer-include/<layer>/foon/X.hpp    -> include/foon/X.hpp     (the top-level headers of those layers)
#
# and against <build>/layer-src/<layer>/<layer> -> src/<layer> for its private
# headers (one layer's private headers are no other layer's business). An
# include of a higher layer's header then fails with "No such file or
# directory"; the ctest test layering.upward_include_fails checks that it does.
#
# The layers are in a strict order; each links (for its usage requirements)
# the one below it, so sees all lower layers. The libraries users link are
# made of the layers' objects: foon (foon::foon, every Bullet-free layer) and
# foon_bullet (foon::bullet, the sim layer) — see the top-level CMakeLists.txt.
#
# foon_add_layer(NAME [BELOW LOWER] [TOP_HEADERS h.hpp...] [LIBRARIES targets...])
#   BELOW        the layer directly below (its headers and all lower ones are visible)
#   TOP_HEADERS  top-level headers include/foon/*.hpp that belong to this layer
#   LIBRARIES    third-party targets the layer's sources use (PUBLIC usage requirements)
# Sets FOON_LAYERS (the layers in order) in the caller's scope.

set(FOON_LAYER_INCLUDE_ROOT ${PROJECT_BINARY_DIR}/layer-include)
set(FOON_LAYER_SOURCE_ROOT ${PROJECT_BINARY_DIR}/layer-src)

function(_foon_symlink target link)
  if(IS_SYMLINK "${link}" OR EXISTS "${link}")
    file(REMOVE "${link}")
  endif()
  file(CREATE_LINK "${target}" "${link}" SYMBOLIC)
endfunction()

function(foon_add_layer name)
  cmake_parse_arguments(L "" "BELOW" "TOP_HEADERS;LIBRARIES" ${ARGN})
  set(_target foon_layer_${name})
  set(_visible ${name})
  set(_top ${L_TOP_HEADERS})
  if(L_BELOW)
    if(NOT TARGET foon_layer_${L_BELOW})
      message(FATAL_ERROR "foon_add_layer(${name}): the layer below, ${L_BELOW}, is not defined yet")
    endif()
    list(APPEND _visible ${FOON_LAYER_${L_BELOW}_VISIBLE})
    list(APPEND _top ${FOON_LAYER_${L_BELOW}_TOP_HEADERS})
  endif()
  set(FOON_LAYER_${name}_VISIBLE ${_visible} PARENT_SCOPE)
  set(FOON_LAYER_${name}_TOP_HEADERS ${_top} PARENT_SCOPE)

  # The include root: only this layer's and the lower layers' headers.
  set(_root ${FOON_LAYER_INCLUDE_ROOT}/${name})
  file(REMOVE_RECURSE ${_root})
  file(MAKE_DIRECTORY ${_root}/foon)
  foreach(_layer IN LISTS _visible)
    if(IS_DIRECTORY ${PROJECT_SOURCE_DIR}/include/foon/${_layer})
      _foon_symlink(${PROJECT_SOURCE_DIR}/include/foon/${_layer} ${_root}/foon/${_layer})
    endif()
  endforeach()
  foreach(_header IN LISTS _top)
    if(NOT EXISTS ${PROJECT_SOURCE_DIR}/include/foon/${_header})
      message(FATAL_ERROR "foon_add_layer(${name}): include/foon/${_header} does not exist")
    endif()
    _foon_symlink(${PROJECT_SOURCE_DIR}/include/foon/${_header} ${_root}/foon/${_header})
  endforeach()
  # The private headers: src/<name>/ only.
  set(_src_root ${FOON_LAYER_SOURCE_ROOT}/${name})
  file(REMOVE_RECURSE ${_src_root})
  file(MAKE_DIRECTORY ${_src_root})
  _foon_symlink(${PROJECT_SOURCE_DIR}/src/${name} ${_src_root}/${name})

  file(GLOB _sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${name}/*.cpp)
  if(_sources)
    add_library(${_target} OBJECT ${_sources})
    set(_scope PUBLIC)
    set(_include_property INCLUDE_DIRECTORIES)
    target_include_directories(${_target} PRIVATE ${_src_root} ${PROJECT_BINARY_DIR}/generated)
    target_link_libraries(${_target} PRIVATE foon_warnings)
    set_property(GLOBAL APPEND PROPERTY FOON_LAYER_OBJECT_TARGETS ${_target})
  else()
    add_library(${_target} INTERFACE)
    set(_scope INTERFACE)
    set(_include_property INTERFACE_INCLUDE_DIRECTORIES)
  endif()
  target_include_directories(${_target} ${_scope} ${_root})
  target_compile_features(${_target} ${_scope} cxx_std_17)
  if(L_BELOW)
    target_link_libraries(${_target} ${_scope} foon_layer_${L_BELOW})
  endif()
  if(L_LIBRARIES)
    target_link_libraries(${_target} ${_scope} ${L_LIBRARIES})
  endif()
  # The include directories the layer is compiled with, for the layering test.
  file(GENERATE OUTPUT ${FOON_LAYER_INCLUDE_ROOT}/${name}.include-dirs
       CONTENT "$<JOIN:$<TARGET_PROPERTY:${_target},${_include_property}>,\n>\n")
  set(FOON_LAYERS ${FOON_LAYERS} ${name} PARENT_SCOPE)
endfunction()

# foon_layer_objects(OUT layers...): $<TARGET_OBJECTS:...> of those layers that
# have sources.
function(foon_layer_objects out)
  get_property(_object_targets GLOBAL PROPERTY FOON_LAYER_OBJECT_TARGETS)
  set(_objects)
  foreach(_layer IN LISTS ARGN)
    if(foon_layer_${_layer} IN_LIST _object_targets)
      list(APPEND _objects $<TARGET_OBJECTS:foon_layer_${_layer}>)
    endif()
  endforeach()
  set(${out} ${_objects} PARENT_SCOPE)
endfunction()

# foon_check_layer_headers(TOP_LAYER): every top-level header include/foon/*.hpp
# and every folder include/foon/<dir>/ belongs to a layer up to TOP_LAYER (a
# new one that belongs to none would be visible to no layer).
function(foon_check_layer_headers top)
  file(GLOB _entries RELATIVE ${PROJECT_SOURCE_DIR}/include/foon ${PROJECT_SOURCE_DIR}/include/foon/*)
  foreach(_entry IN LISTS _entries)
    if(IS_DIRECTORY ${PROJECT_SOURCE_DIR}/include/foon/${_entry})
      set(_known FOON_LAYER_${top}_VISIBLE)
    else()
      set(_known FOON_LAYER_${top}_TOP_HEADERS)
    endif()
    if(NOT _entry IN_LIST ${_known})
      message(FATAL_ERROR "include/foon/${_entry} belongs to no layer: add it to a foon_add_layer() "
                          "in CMakeLists.txt (TOP_HEADERS for a top-level header) or make it a layer")
    endif()
  endforeach()
endfunction()
