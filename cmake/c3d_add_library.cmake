# One helper makes every module's library target the same way: a static library
# c3d_<name> with the alias c3d::<name>, public headers under <module>/include,
# and the project's warnings.
function(c3d_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES" ${ARGN})
  add_library(c3d_${name} STATIC ${ARG_SOURCES})
  add_library(c3d::${name} ALIAS c3d_${name})
  target_include_directories(c3d_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                         PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_options(c3d_${name} PRIVATE -Wall -Wextra -Wpedantic
    -Wno-missing-field-initializers)  # designated initializers rely on member defaults
endfunction()

function(c3d_add_executable name)
  add_executable(${name} ${ARGN})
  target_compile_options(${name} PRIVATE -Wall -Wextra -Wpedantic
    -Wno-missing-field-initializers)  # designated initializers rely on member defaults
endfunction()
