# The fluid library (issue 4, in progress): the grid's decomposition over MPI ranks, cell fields
# with ghost layers, and the hypre pressure solver. The fluid executable arrives with the step.
file(GLOB_RECURSE UROSIM_FLUID_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER UROSIM_FLUID_SOURCES EXCLUDE REGEX ".*/fluid/main\\.cpp$")
add_library(urosim_fluid_lib STATIC ${UROSIM_FLUID_SOURCES})
target_link_libraries(urosim_fluid_lib PUBLIC urosim_common urosim::hypre)
