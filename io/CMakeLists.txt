file(GLOB IO_SOURCES CONFIGURE_DEPENDS *.cpp)
add_library(drycell_io STATIC ${IO_SOURCES})
target_include_directories(drycell_io PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(drycell_io PUBLIC drycell_model tomlplusplus::tomlplusplus)
# Provenance (io/provenance.hpp): the revision and the flags this build compiles with.
string(TOUPPER "${CMAKE_BUILD_TYPE}" DRYCELL_BUILD_TYPE_UC)
set(DRYCELL_CXX_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${DRYCELL_BUILD_TYPE_UC}}")
if(DRYCELL_SANITIZE)
  string(APPEND DRYCELL_CXX_FLAGS " -fsanitize=address,undefined")
endif()
string(STRIP "${DRYCELL_CXX_FLAGS}" DRYCELL_CXX_FLAGS)
set(DRYCELL_BUILD_FLAGS "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} ${CMAKE_BUILD_TYPE}: ${DRYCELL_CXX_FLAGS}")
set_source_files_properties(provenance.cpp PROPERTIES COMPILE_DEFINITIONS
  "DRYCELL_BUILD_FLAGS=\"${DRYCELL_BUILD_FLAGS}\"")
# The git revision is written into every summary.json: read at build time,
# not configure time, so a build after a commit names that commit.
# The program's revision (the last commit of its code) and the checkout's
# (HEAD, validation/head_revision.cpp): cmake/git_revision.cmake.
set(DRYCELL_GIT_REV_HEADER ${CMAKE_BINARY_DIR}/generated/drycell_git_revision.hpp)
set(DRYCELL_HEAD_REV_HEADER ${CMAKE_BINARY_DIR}/generated/drycell_head_revision.hpp)
add_custom_target(drycell_git_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${DRYCELL_GIT_REV_HEADER}
          -DOUTPUT_HEAD=${DRYCELL_HEAD_REV_HEADER} -P ${CMAKE_SOURCE_DIR}/cmake/git_revision.cmake
  BYPRODUCTS ${DRYCELL_GIT_REV_HEADER} ${DRYCELL_HEAD_REV_HEADER}
  COMMENT "" VERBATIM)
add_dependencies(drycell_io drycell_git_revision)
target_include_directories(drycell_io PRIVATE ${CMAKE_BINARY_DIR}/generated)
